#!/usr/bin/env bash
# ctest SweepRecipeGnuParallel: runs the GNU parallel recipe of docs/sweeps.md exactly as written
# there (the sh block after its "tested:" marker) on a small grid of short runs, then checks that
# the merged file equals the unsharded sweep line by line (every key but shard and wall_time_s).
# Exit 77 (ctest: skipped) when GNU parallel is not installed. Usage: SCRIPT OWCOMM SOURCE_DIR
set -euo pipefail
if ! command -v parallel >/dev/null 2>&1; then
  echo "SKIPPED: GNU parallel is not installed (Debian package 'parallel', scripts/install-deps.sh)"
  exit 77
fi
owcomm=$(realpath "$1")
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# the recipe, as docs/sweeps.md prints it
recipe=$(awk '/<!-- tested: SweepRecipeGnuParallel -->/ { marked = 1; next }
              marked && /^```sh$/ { inside = 1; next }
              inside && /^```$/ { exit }
              inside { print }' "$root/docs/sweeps.md")
if [ -z "$recipe" ]; then
  echo "FAILED: no sh block after '<!-- tested: SweepRecipeGnuParallel -->' in docs/sweeps.md"
  exit 1
fi

# its inputs: 6 points of 0.3 s each
printf 'name: recipe\nduration_s: 0.3\nsettle_s: 0.1\n' > "$work/recipe.yaml"
export OWCOMM=$owcomm SCENARIO=$work/recipe.yaml GRID='seed=1..6' OUT=$work/sweep
(cd "$work" && bash -euo pipefail -c "$recipe")

# the same sweep unsharded, and the comparison
"$owcomm" sweep "$SCENARIO" --grid "$GRID" --jobs 2 --out "$work/all.jsonl" 2>/dev/null
python3 - "$OUT/sweep.jsonl" "$work/all.jsonl" <<'PY'
import json, sys
def lines(path):
    with open(path) as f:
        out = [json.loads(l) for l in f]
    for l in out:
        l.pop("shard"); l.pop("wall_time_s", None)
    return out
merged, unsharded = lines(sys.argv[1]), lines(sys.argv[2])
if len(merged) != 6 or merged != unsharded:
    print("FAILED: the merged shards differ from the unsharded sweep")
    print("merged:   ", merged)
    print("unsharded:", unsharded)
    sys.exit(1)
print(f"ok: {len(merged)} points, merged shards == unsharded sweep")
PY
