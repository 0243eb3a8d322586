#!/usr/bin/env bash
# Benchmark of the localizer (issue 4) on the real drives of ../shared/datasets:
#  - for intel and freiburg-campus, a map from the -map drive's ground truth (mapper
#    --trajectory) and the mapper's own map of the -map drive;
#  - the -loc drive localized in each, scored by evaluate against its ground truth with
#    no alignment (position RMSE, p95, max; heading RMSE) for the localizer, dead
#    reckoning from the same start, and map matching without the UKF;
#  - per-scan latency (median / p99, wall clock and CPU time) with the localizer pinned
#    to one core (taskset -c 0), peak memory (/usr/bin/time -v);
#  - recovery: starts 5 m and 30 degrees off the first ground-truth pose (eight
#    directions), and a start in an unmapped stretch (the ground-truth map with every
#    point within a radius of the start removed; the localizer starts from GPS there).
# Prints markdown tables on stdout; the work files stay in WORK_DIR.
#
#   tools/scripts/bench_localizer.sh [BUILD_DIR [WORK_DIR]]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BIN="${1:-$ROOT/build}/bin"
WORK="${2:-$(mktemp -d /tmp/umbra_bench_localizer.XXXXXX)}"
DATA="${UMBRA_DATASETS:-$ROOT/../shared/datasets}"
mkdir -p "$WORK"
for tool in mapper localizer evaluate bench_localizer; do
  [ -x "$BIN/$tool" ] || { echo "bench_localizer.sh: $BIN/$tool is missing (build it first)" >&2; exit 2; }
done
command -v jq >/dev/null || { echo "bench_localizer.sh: needs jq" >&2; exit 2; }
[ -d "$DATA" ] || { echo "bench_localizer.sh: no datasets at $DATA" >&2; exit 2; }

PIN=(taskset -c 0)
command -v taskset >/dev/null || PIN=()

origin_csv() { tr -s ' \t' ',' < "$DATA/$1.origin" | sed 's/,$//'; }

# One evaluate score: JSON of estimate LABEL, field path (e.g. .absolute.position_m.rmse).
score() { jq -r --arg l "$2" ".estimates[] | select(.label == \$l) | $3" "$1"; }
fmt() { awk -v v="$1" -v d="$2" 'BEGIN { printf "%.*f", d, v }'; }

build_maps() {
  local n=$1
  "$BIN/mapper" --log "$DATA/$n-map.log.gz" --out "$WORK/$n-gt.map" --trajectory "$DATA/$n-map.gt.tum" \
    --trajectory-origin "$(origin_csv "$n")" --no-picture --quiet 2>"$WORK/$n-gt.mapper.err"
  "$BIN/mapper" --log "$DATA/$n-map.log.gz" --out "$WORK/$n-own.map" --poses "$WORK/$n-own-frames.csv" --no-picture \
    --quiet 2>"$WORK/$n-own.mapper.err"
  "$BIN/evaluate" "$DATA/$n-map.gt.tum" "$DATA/$n.origin" --compare map="$WORK/$n-own-frames.csv" --json \
    >"$WORK/$n-own-frames.json"
}

localize() {  # dataset map-kind
  local n=$1 m=$2 base="$WORK/$1-$2"
  /usr/bin/time -v "${PIN[@]}" "$BIN/localizer" --map "$WORK/$n-$m.map" --log "$DATA/$n-loc.log.gz" \
    --poses "$base.csv" --compare-dead-reckoning "$base-dr.csv" --compare-map-matching "$base-mm.csv" \
    2>"$base.err"
  "$BIN/evaluate" "$DATA/$n-loc.gt.tum" "$DATA/$n.origin" --compare localizer="$base.csv" \
    --compare dead_reckoning="$base-dr.csv" --compare map_matching="$base-mm.csv" --json >"$base.json"
}

accuracy_rows() {  # dataset map-kind
  local n=$1 m=$2 base="$WORK/$1-$2"
  local share
  share=$(sed -n 's/.*matched \([0-9.]*\) %, odometry \([0-9.]*\) %, lost \([0-9.]*\) %.*/\1 \/ \2 \/ \3/p' "$base.err")
  for est in localizer map_matching dead_reckoning; do
    printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n" "$n-loc" "$m" "$est" \
      "$(fmt "$(score "$base.json" $est .absolute.position_m.rmse)" 3)" \
      "$(fmt "$(score "$base.json" $est .absolute.position_m.p95)" 3)" \
      "$(fmt "$(score "$base.json" $est .absolute.position_m.max)" 3)" \
      "$(fmt "$(score "$base.json" $est .absolute.heading_deg.rmse)" 2)" \
      "$([ $est = localizer ] && echo "$share" || echo "")"
  done
}

speed_row() {
  local n=$1 m=$2 base="$WORK/$1-$2" line
  line=$(grep "latency" "$base.err")
  local wall_med wall_p99 wall_max cpu_med cpu_p99 cpu_max rss load
  read -r wall_med wall_p99 wall_max cpu_med cpu_p99 cpu_max < <(sed -E \
    's/.*median ([0-9.]+) ms, p99 ([0-9.]+) ms, max ([0-9.]+) ms per scan .*median ([0-9.]+), p99 ([0-9.]+), max ([0-9.]+) ms.*/\1 \2 \3 \4 \5 \6/' <<<"$line")
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\)/\1/p' "$base.err")
  load=$(sed -n 's/.*loaded in \([0-9.]*\) s.*/\1/p' "$base.err")
  printf "| %s | %s | %s / %s / %s | %s / %s / %s | %s | %s | %s |\n" "$n-loc" "$m" "$wall_med" "$wall_p99" "$wall_max" \
    "$cpu_med" "$cpu_p99" "$cpu_max" "$(sed -n 's/.*real time *\([0-9.]*x\).*/\1/p' "$base.err")" "$load" \
    "$(awk -v k="$rss" 'BEGIN { printf "%.1f", k / 1024 }')"
}

kidnapped_rows() {  # dataset: eight starts 5 m / +-30 deg off, in the ground-truth map
  local n=$1 k
  for k in 0 1 2 3 4 5 6 7; do
    local dx dy dh start
    read -r dx dy dh < <(awk -v k="$k" 'BEGIN { a = 3.14159265358979 / 4 * k; printf "%.6f %.6f %d\n", 5 * cos(a), 5 * sin(a), (k % 2 ? -30 : 30) }')
    start=$("$BIN/bench_localizer" start "$DATA/$n-loc.gt.tum" "$DATA/$n.origin" --offset "$dx,$dy,$dh")
    "$BIN/localizer" --map "$WORK/$n-gt.map" --log "$DATA/$n-loc.log.gz" --initial-pose "$start" \
      --poses "$WORK/$n-kid$k.csv" --quiet
    local r
    r=$("$BIN/bench_localizer" recovery "$DATA/$n-loc.gt.tum" "$DATA/$n.origin" "$WORK/$n-kid$k.csv")
    printf "| %s | kidnapped %s m, %s m, %s deg | %s | %s | %s | %s |\n" "$n-loc" "$(fmt "$dx" 1)" "$(fmt "$dy" 1)" "$dh" \
      "$(awk '{print $4}' <<<"$r")" "$(awk '{print $6}' <<<"$r")" "$(awk '{print $8}' <<<"$r")" "$(awk '{print $10}' <<<"$r")"
  done
}

unmapped_row() {  # dataset radius: hole around the start in the ground-truth map, GPS start
  local n=$1 radius=$2 x y
  read -r x y < <(grep -v '^#' "$DATA/$n-loc.gt.tum" | head -1 | awk '{print $2, $3}')
  "$BIN/bench_localizer" crop --map "$WORK/$n-gt.map" --out "$WORK/$n-hole.map" --centre "$x,$y" --radius "$radius" \
    2>"$WORK/$n-hole.crop.err"
  "$BIN/localizer" --map "$WORK/$n-hole.map" --log "$DATA/$n-loc.log.gz" --poses "$WORK/$n-hole.csv" 2>"$WORK/$n-hole.err"
  local r
  r=$("$BIN/bench_localizer" recovery "$DATA/$n-loc.gt.tum" "$DATA/$n.origin" "$WORK/$n-hole.csv")
  printf "| %s | unmapped: no map within %s m of the start, GPS start | %s (%s m driven) | %s | %s | %s |\n" "$n-loc" \
    "$radius" "$(awk '{print $4}' <<<"$r")" "$(awk '{print $12}' <<<"$r")" "$(awk '{print $6}' <<<"$r")" \
    "$(awk '{print $8}' <<<"$r")" "$(awk '{print $10}' <<<"$r")"
}

for n in intel freiburg-campus; do
  build_maps "$n"
  for m in gt own; do localize "$n" "$m"; done
done

echo "## The mapper's own maps (frame poses against the -map ground truth, no alignment)"
echo
echo "| map | frames | RMSE [m] | p95 [m] | max [m] | heading RMSE [deg] |"
echo "| --- | --- | --- | --- | --- | --- |"
for n in intel freiburg-campus; do
  j="$WORK/$n-own-frames.json"
  printf "| %s | %s | %s | %s | %s | %s |\n" "$n-map (own)" "$(score "$j" map .poses)" \
    "$(fmt "$(score "$j" map .absolute.position_m.rmse)" 3)" "$(fmt "$(score "$j" map .absolute.position_m.p95)" 3)" \
    "$(fmt "$(score "$j" map .absolute.position_m.max)" 3)" "$(fmt "$(score "$j" map .absolute.heading_deg.rmse)" 2)"
done
echo
echo "## Accuracy (no alignment, against the -loc ground truth)"
echo
echo "| drive | map | estimate | RMSE [m] | p95 [m] | max [m] | heading RMSE [deg] | matched / odometry / lost [%] |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for n in intel freiburg-campus; do for m in gt own; do accuracy_rows "$n" "$m"; done; done
echo
echo "## Speed (localizer pinned to core 0; latency = per-scan work)"
echo
echo "| drive | map | latency wall median / p99 / max [ms] | CPU median / p99 / max [ms] | real-time factor | map load [s] | peak RSS [MB] |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for n in intel freiburg-campus; do for m in gt own; do speed_row "$n" "$m"; done; done
echo
echo "## Recovery (ground-truth maps)"
echo
echo "| drive | start | first matched scan | error then [m] | max error of a matched scan [m] | scans matched while > 0.3 m off |"
echo "| --- | --- | --- | --- | --- | --- |"
for n in intel freiburg-campus; do kidnapped_rows "$n"; done
unmapped_row intel 10
unmapped_row freiburg-campus 25
echo
echo "Work files: $WORK"
