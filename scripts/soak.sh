#!/usr/bin/env bash
# Soak: one long run (default scenarios/soak_1h.yaml: 1 h simulated, a push every 5 s) with every
# output written, under /usr/bin/time -v. Prints the peak RSS, the wall time, whether the robot
# fell, and the estimate's horizontal DCM RMS per minute, in W (summary.json's
# dcm_est_rmse_per_minute_m) and relative to the loaded feet (dcm_feet_est_rmse_per_minute_m):
# mean, first, last and largest minute, the least-squares slope over the minutes (the drift, mm
# per minute), and the minutes without a finite value (a NaN in the estimate makes its minute
# null). Not part of ctest or owcomm check
# (the hour takes minutes of wall time and ~5 GB of disk); README, "Soak", has the figures.
#
#   scripts/soak.sh [SCENARIO] [OUT_DIR] [owcomm run options...]
#   OWCOMM=build/apps/owcomm/owcomm scripts/soak.sh scenarios/soak_1h.yaml /tmp/soak --no-trajectory
set -euo pipefail
owcomm=${OWCOMM:-build/apps/owcomm/owcomm}
scenario=${1:-scenarios/soak_1h.yaml}
out=${2:-runs/soak}
shift $(( $# > 2 ? 2 : $# ))
log=$(mktemp)
trap 'rm -f "$log"' EXIT

code=0
/usr/bin/time -v "$owcomm" run "$scenario" --out "$out" --json "$@" > "$log.json" 2> "$log" || code=$?
summary="$out/summary.json"
[[ -f "$summary" ]] || { echo "soak: no $summary (exit $code)"; grep -v "^\s" "$log" | head -5; exit 1; }

rss_kb=$(sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$log")
wall=$(sed -n 's/^\s*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$log")
echo "soak: $scenario -> $out (exit $code)"
echo "peak RSS: $((rss_kb / 1024)) MB ($rss_kb kB); wall time $wall"
jq -r '"simulated: \(.duration_s) s, \(.pushes | length) pushes, fell: \(.metrics.fell), " +
       "DCM est RMS \(.metrics.dcm_est_rmse_m * 1000 | . * 1000 | round / 1000) mm, " +
       "max \(.metrics.dcm_est_max_m * 1000 | . * 100 | round / 100) mm"' "$summary"
# per_minute KEY WHAT: one line on summary.json's per-minute series KEY (mm); the slope is the
# least-squares line through the finite minutes (minute index k, RMS y)
per_minute() {
  jq -r --arg key "$1" --arg what "$2" '
    def mm: . * 1000 | . * 1000 | round / 1000;
    .[$key] as $m | [range(0; $m | length) | select($m[.] != null) | [., $m[.]]] as $p |
    ($p | length) as $n | ($p | map(.[0]) | add / $n) as $kx | ($p | map(.[1]) | add / $n) as $ky |
    ($p | map((.[0] - $kx) * (.[1] - $ky)) | add) as $sxy | ($p | map((.[0] - $kx) * (.[0] - $kx)) | add) as $sxx |
    "per-minute DCM est RMS, \($what) (mm): \($m | length) minutes, mean \($ky | mm), " +
    "first \($m[0] | mm), last \($m[-1] | mm), max \($p | map(.[1]) | max | mm), " +
    "slope \(if $sxx > 0 then $sxy / $sxx | mm else null end) per minute, " +
    "non-finite minutes \(($m | length) - $n)"' "$summary"
}
per_minute dcm_est_rmse_per_minute_m "in W"
per_minute dcm_feet_est_rmse_per_minute_m "relative to the feet"
rm -f "$log.json"
exit "$code"
