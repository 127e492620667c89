#!/usr/bin/env bash
# Cold-start acquisition per search configuration, scene and GA seed (docs/tracking.md's table): renders each
# scene once, tracks its first FRAMES frames, prints the frame `compare` reports as acquired (-1: never).
# Usage: scripts/acquisition-sweep.sh [OUT_DIR] [FRAMES]   (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/acquisition}
frames=${2:-20}
bin=build/dualeye
scenes=(pool turbid wide-lens big-marker dim)
# name|preset|ga keys over the preset (docs/config.md, "Presets")
configs=(
  "papers|papers|"
  "1 island + pivots|defaults|islands: 1, leader_generations: 0, polish_rounds: 0"
  "6 islands, no pivots|defaults|leader_generations: 0, polish_rounds: 0, pivot_rate: 0"
  "6 islands + pivots|defaults|leader_generations: 0, polish_rounds: 0"
  "defaults without polish|defaults|polish_rounds: 0"
  "defaults|defaults|"
)
for scene in "${scenes[@]}"; do
  [ -f "$out/$scene/truth.csv" ] || "$bin" render --scenario "$scene" --frames "$frames" --out "$out/$scene" 2>/dev/null
done
for entry in "${configs[@]}"; do
  IFS='|' read -r name preset ga <<<"$entry"
  line="$name:"
  for scene in "${scenes[@]}"; do
    cells=()
    for seed in 1 2 3 4; do
      d="$out/$scene"
      printf 'preset: %s\nga: {seed: %s%s}\n' "$preset" "$seed" "${ga:+, $ga}" >"$d/sweep.yml"
      "$bin" track --calib "$d/calib.yml" --marker "$d/marker.yml" --config "$d/sweep.yml" \
        --left "$d/left/%04d.png" --right "$d/right/%04d.png" --out "$d/sweep.csv" 2>/dev/null
      acquired=$("$bin" compare --truth "$d/truth.csv" --poses "$d/sweep.csv" | awk '/^acquired: frame/ {print $3}')
      cells+=("${acquired:--1}")
    done
    line+=" $scene $(IFS=,; echo "${cells[*]}")"
  done
  echo "$line"
done
