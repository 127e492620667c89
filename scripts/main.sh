#!/usr/bin/env bash
# The main job on its embedded default: render the built-in pool scene, track it, print accuracy vs the truth.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
out=out/pool
build/dualeye render --scenario pool --out "$out"
build/dualeye track --calib "$out/calib.yml" --marker "$out/marker.yml" \
  --left "$out/left/%04d.png" --right "$out/right/%04d.png" --out "$out/poses.csv" --overlay "$out/overlay.avi"
build/dualeye compare --truth "$out/truth.csv" --poses "$out/poses.csv"
echo "poses: $out/poses.csv   overlay: $out/overlay.avi"
