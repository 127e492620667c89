#!/usr/bin/env bash
# Hardware-in-the-loop docking: `dualeye hil` plays the vehicle (the simulator in real time, cameras out as RTP,
# commands in over UDP) and `dualeye servo` docks it through the live streams, one seed after the other (each
# run takes its scenario's real time). Prints one line per seed and the table for docs/servo.md.
# Usage: scripts/hil-sweep.sh OUT_DIR SCENARIO FIRST_SEED RUNS [PORT_BASE]
#   e.g. scripts/hil-sweep.sh out/hil pool-docking 1 10
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: hil-sweep.sh OUT_DIR SCENARIO FIRST_SEED RUNS [PORT_BASE]}
scenario=${2:?scenario}
first=${3:?first seed}
runs=${4:?runs}
base=${5:-27600}
bin=build/dualeye
mkdir -p "$out"
table="$out/$scenario.txt"
: > "$table"
for ((seed = first; seed < first + runs; ++seed)); do
  run="$out/$scenario-$seed"
  rm -rf "$run" && mkdir -p "$run"
  ports=(--left-port "$base" --right-port $((base + 1)) --command-port $((base + 2)))
  "$bin" hil --scenario "$scenario" --seed "$seed" "${ports[@]}" --setup "$run/setup" --out "$run/hil" \
    > "$run/hil.log" 2>&1 &
  hil=$!
  # hil writes the setup files once it listens and streams.
  for _ in $(seq 100); do [ -f "$run/setup/right.pipeline" ] && break; sleep 0.1; done
  "$bin" servo --calib "$run/setup/calib.yml" --marker "$run/setup/marker.yml" --config "$run/setup/config.yml" \
    --left "$(cat "$run/setup/left.pipeline")" --right "$(cat "$run/setup/right.pipeline")" --seed "$seed" \
    --out "$run/servo" > "$run/servo.log" 2>&1 &
  servo=$!
  wait "$hil" || true
  kill -TERM "$servo" 2>/dev/null || true
  wait "$servo" || true
  python3 - "$run" "$seed" >> "$table" <<'PY'
import json, sys
run, seed = sys.argv[1], sys.argv[2]
h = json.load(open(f"{run}/hil/summary.json"))
s = json.load(open(f"{run}/servo/summary.json"))
lat = s["latency_ms"]
print(f"seed {seed}: docked {str(h['docked']).lower()} at {h['time_to_dock_s']:.1f} s, final error "
      f"{h['final_error_mm']:.1f} mm; servo {s['frames']} frames, {s['pairs_dropped']} dropped, latency median "
      f"{lat['median']:.1f} / p95 {lat['p95']:.1f} / max {lat['max']:.1f} ms, {s['overruns']} over-runs; "
      f"hil {h['late_frames']} late frames")
PY
  tail -1 "$table"
done
docked=$(grep -c "docked true" "$table" || true)
echo "$scenario: $docked of $runs docked (seeds $first..$((first + runs - 1)))" | tee -a "$table"
