#!/usr/bin/env bash
# The main job on the embedded default: simulate the paper's street world (Yang et al.
# 2011, section 5.1), build its map, localize the later drive in it, score everything
# against the simulator's exact truth, and say where the pictures are.
#   tools/scripts/demo.sh [OUT_DIR]   (default build/demo)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/bin
out=${1:-build/demo}
mkdir -p "$out"
sensor=config/sensors/simulated-lms291.yaml

echo "== simulate: config/worlds/street.yaml -> $out"
$bin/simulate --world config/worlds/street.yaml --out "$out" --seed 1 2>&1 | sed 's/^/   /'

echo "== mapper: $out/street-map.log.gz -> $out/street.map"
$bin/mapper --log "$out/street-map.log.gz" --config "$sensor" --out "$out/street.map" \
  --poses "$out/street-map-frames.csv" --dead-reckoning "$out/street-map-dead-reckoning.csv" \
  --picture "$out/street-map.png" --quiet 2>&1 | sed 's/^/   /'

echo "== map frames vs truth (no alignment)"
$bin/evaluate "$out/street-map.gt.tum" "$out/street.origin" --label mapper "$out/street-map-frames.csv" \
  --compare "dead reckoning=$out/street-map-dead-reckoning.csv" --plot "$out/street-map-eval.png" | sed 's/^/   /'

if [ -x $bin/localizer ]; then
  echo "== localizer: $out/street-loc.log.gz in $out/street.map"
  $bin/localizer --map "$out/street.map" --log "$out/street-loc.log.gz" --config "$sensor" \
    --poses "$out/street-loc-poses.csv" --compare-dead-reckoning "$out/street-loc-dead-reckoning.csv" \
    --compare-map-matching "$out/street-loc-map-matching.csv" --quiet 2>&1 | sed 's/^/   /'
  echo "== localization vs truth (no alignment)"
  $bin/evaluate "$out/street-loc.gt.tum" "$out/street.origin" --label localizer "$out/street-loc-poses.csv" \
    --compare "map matching only=$out/street-loc-map-matching.csv" \
    --compare "dead reckoning=$out/street-loc-dead-reckoning.csv" --plot "$out/street-loc-eval.png" | sed 's/^/   /'
fi

echo "== pictures"
for f in "$out"/*.png; do echo "   $f"; done
