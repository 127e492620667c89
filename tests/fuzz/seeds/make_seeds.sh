#!/usr/bin/env bash
# Regenerates the valid seeds of tests/fuzz/corpus/ (docs/reliability.md). The reproducers found outside the
# project are not copied: they stay in tests/data/repro, which the replay tests and scripts/fuzz.sh add by name.
# Needs a built dualeye (default build/dualeye) and OpenCV's headers.
# Usage: tests/fuzz/seeds/make_seeds.sh [DUALEYE_BINARY]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
corpus=$root/tests/fuzz/corpus
binary=${1:-$root/build/dualeye}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir -p "$corpus"/{calibration,marker,config,dock_config,frame_source}
"$binary" render --out "$work/render" --frames 1 >/dev/null 2>&1

# Calibration: the YAML render writes, the same in XML and JSON as FileStorage writes them, and the YAML split
# into intrinsics and extrinsics (fuzz_calibration.cpp joins two files at a line "%%%%").
cp "$work/render/calib.yml" "$corpus/calibration/opencv.yml"
awk '/^R:/ {print "%%%%"; print "%YAML:1.0"; print "---"} {print}' "$work/render/calib.yml" \
  > "$corpus/calibration/opencv-split-intrinsics-extrinsics.yml"
g++ -std=c++17 -O1 -I/usr/include/opencv4 "$here/opencv_seeds.cpp" -o "$work/opencv_seeds" \
  -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
"$work/opencv_seeds" "$work/render/calib.yml" "$work/render/left/0000.png" "$corpus"
# The ROS camera_info pair of the same rig (tests/data/ros), joined as two files.
{ cat "$root/tests/data/ros/left.yaml"; echo "%%%%"; cat "$root/tests/data/ros/right.yaml"; } \
  > "$corpus/calibration/ros-camera-info-pair.yml"

# Marker: the one render writes.
cp "$work/render/marker.yml" "$corpus/marker/rgb-three-sphere.yml"

# Config: every key of docs/config.md at its default; the dock one also with each control law but plugin.
python3 "$here/every_key_config.py" "$root/docs/config.md" > "$corpus/config/every-key.yml"
cp "$corpus/config/every-key.yml" "$corpus/dock_config/every-key.yml"
for law in p p-onoff sta; do
  sed "s/^  law: pid$/  law: $law/" "$corpus/config/every-key.yml" > "$corpus/dock_config/every-key-law-$law.yml"
done
printf 'preset: papers\nvehicle: papers-rov\ncontrol: {law: p}\ndocking: {servo: {x_mm: 700}, not_before_s: 5}\n' \
  > "$corpus/dock_config/papers.yml"

ls -l "$corpus"/*
