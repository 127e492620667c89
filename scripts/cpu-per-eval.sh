#!/usr/bin/env bash
# CPU time per fitness evaluation of a backend's own code, from perf samples: a measure that other jobs on the
# machine's cores barely move (they take wall time, not the samples of this process), where evaluations/s under
# load can halve from one run to the next. docs/performance.md ("The fitness shader on lavapipe") uses it.
#   vulkan: the samples in lavapipe's JIT-compiled code (the shader; the driver's own C is left out)
#   simd: the samples in the simd kernels (dualeye::simd::*)
# `dualeye bench` runs the population ROWS times, each a warm-up call and one timed call (--min-time 0.001), so
# 2 x ROWS x POPULATION evaluations; perf samples at 1 kHz, so a sample is a millisecond.
#
# Usage: scripts/cpu-per-eval.sh DUALEYE BACKEND [POPULATION] [ROWS]   (defaults 16384, 6)
set -euo pipefail
if [[ $# -lt 2 || $# -gt 4 ]]; then
  echo "usage: scripts/cpu-per-eval.sh DUALEYE vulkan|simd [POPULATION] [ROWS]" >&2
  exit 2
fi
dualeye=$1 backend=$2 population=${3:-16384} rows=${4:-6}
case "$backend" in
  vulkan) pattern='\[JIT\]' sort=dso ;;
  simd) pattern='dualeye::simd::' sort=sym ;;
  *) echo "cpu-per-eval: backend '$backend' is not vulkan or simd" >&2; exit 2 ;;
esac
data=$(mktemp)
trap 'rm -f "$data"' EXIT
populations=$(printf "$population %.0s" $(seq "$rows"))
# shellcheck disable=SC2086  # one argument per population
perf record -q -F 1000 -o "$data" "$dualeye" bench --backends "$backend" --populations $populations \
  --min-time 0.001 >/dev/null 2>&1
samples=$(perf report -i "$data" --sort "$sort" -n --stdio 2>/dev/null |
  awk -v p="$pattern" '$0 ~ p {s += $2} END {print s + 0}')
awk -v s="$samples" -v n="$((2 * rows * population))" -v b="$backend" \
  'BEGIN {printf "%s: %.2f us of CPU per evaluation (%d samples over %d evaluations)\n", b, s * 1000 / n, s, n}'
