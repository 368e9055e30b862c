#!/usr/bin/env bash
# Fails on any function over 80 lines: clang-tidy's readability-function-size (threshold in
# .clang-tidy, readability-function-size.LineThreshold) over the non-test sources of estimator/,
# sim/, scenarios/, renders/, apps/ and python/ and the project headers they include, in parallel.
# clang-tidy counts the lines from the body's `{` to its `}` (the line of `}` minus the line of
# `{`): the signature does not count. Prints each function over the threshold as
#   FILE:LINE: FUNCTION (N lines)
# and exits 1 if there is any, 0 if there is none, 2 if clang-tidy could not check a file.
#
#   scripts/check-function-size.sh [BUILD_DIR]   (default $OWCOMM_BUILD_DIR, else build/; it
#                                                 needs compile_commands.json, which CMake writes)
# $OWCOMM_JOBS parallel clang-tidy runs (default nproc); $CHECK_FUNCTION_SIZE_SOURCES, a regular
# expression on absolute paths, narrows the sources (e.g. '/sim/src/harness\.cpp$'). About 5 CPU
# minutes for the 59 sources (parsing them, mostly Eigen's headers, is the cost).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-${OWCOMM_BUILD_DIR:-$here/build}}"
jobs="${OWCOMM_JOBS:-$(nproc)}"
me="check-function-size"

if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "$me: no $build_dir/compile_commands.json (configure with CMake first)" >&2
  exit 2
fi
for tool in clang-tidy run-clang-tidy; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "$me: $tool not found (Debian package clang-tidy; scripts/install-deps.sh installs it)" >&2
    exit 2
  fi
done

# the project's folders, as a regular expression on absolute paths (the root's special characters
# escaped): the translation units are their sources, the headers reported are theirs
root_re="$(printf '%s' "$here" | sed 's/[][\.*^$+?(){}|/]/\\&/g')"
folders_re="^$root_re/(estimator|sim|scenarios|renders|apps|python)/"
sources_re="${CHECK_FUNCTION_SIZE_SOURCES:-$folders_re.*\.cpp$}"

out="$(mktemp)"
err="$(mktemp)"
trap 'rm -f "$out" "$err"' EXIT
# only this check, whatever else .clang-tidy enables; the threshold comes from .clang-tidy
status=0
run-clang-tidy -quiet -p "$build_dir" -j "$jobs" -checks='-*,readability-function-size' \
  -header-filter="$folders_re" "$sources_re" >"$out" 2>"$err" || status=$?
# run-clang-tidy 14 always asks for colour: the escapes go
sed -i 's/\x1b\[[0-9;]*m//g' "$out" "$err"
if [ "$status" -ne 0 ] || grep -q ': error: ' "$out"; then
  echo "$me: clang-tidy failed (exit status $status):" >&2
  grep -h ': error: ' "$out" "$err" | sort -u | head -20 >&2 || true
  tail -5 "$err" >&2
  exit 2
fi

# a warning names the function, the note at the same place its size: joined on the place, each
# once (a header's function is reported by every file that includes it)
report="$(awk -v root="$here/" '
  function place(line) { sub(/: (warning|note): .*/, "", line); return line }
  / warning: function .* exceeds recommended size\/complexity thresholds/ {
    name = $0
    sub(/.* warning: function /, "", name)
    sub(/ exceeds recommended size\/complexity thresholds.*/, "", name)
    gsub(/^'\''|'\''$/, "", name)
    names[place($0)] = name
  }
  / note: [0-9]+ lines including whitespace and comments/ {
    n = $0
    sub(/.* note: /, "", n)
    sub(/ lines including.*/, "", n)
    lines[place($0)] = n
  }
  END {
    for (p in lines) {
      if (!(p in names)) continue
      k = split(p, part, ":")
      file = substr(p, 1, length(p) - length(part[k]) - length(part[k - 1]) - 2)
      if (index(file, root) == 1) file = substr(file, length(root) + 1)
      printf "%s:%s: %s (%s lines)\n", file, part[k - 1], names[p], lines[p]
    }
  }' "$out" | sort -t: -k1,1 -k2,2n)"

if [ -z "$report" ]; then
  echo "$me: no function over the threshold"
  exit 0
fi
echo "$report"
echo "$me: $(printf '%s\n' "$report" | wc -l) functions over the threshold (readability-function-size.LineThreshold in .clang-tidy): split them into named stages" >&2
exit 1
