#!/usr/bin/env bash
# The whole test suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer: install clang,
# build with clang into build-sanitize/ (-DDUALEYE_SANITIZE=address,undefined, -DDUALEYE_FUZZ=ON so the same build
# serves scripts/fuzz.sh), run every ctest test. Any finding fails its test: UBSan does not recover, ASan halts.
# Extra arguments go to ctest (e.g. -R test_docking). docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bash scripts/install-deps.sh sanitize
source scripts/sanitizers/env.sh

jobs=${JOBS:-$(nproc)}
source scripts/sanitizers/configure.sh
cmake --build build-sanitize -j"$jobs"

start=$(date +%s)
status=0
ctest --test-dir build-sanitize --output-on-failure -j"$jobs" "$@" || status=$?
echo "sanitizer suite: $(( $(date +%s) - start )) s wall, ctest exit $status (logs: $root/build-sanitize/Testing/Temporary/LastTest.log)"
exit $status
