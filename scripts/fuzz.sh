#!/usr/bin/env bash
# Fuzzes the loaders of user files (tests/fuzz/, docs/reliability.md): builds the libFuzzer targets in
# build-sanitize/ (ASan + UBSan, as scripts/sanitize.sh) and runs each for SECONDS (default 600) from a scratch
# copy of its seed corpus tests/fuzz/corpus/<target>/, so the repository's corpus is not touched.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]   targets: calibration marker config dock_config frame_source (default all)
#
# What a target finds (crash-*, leak-*, timeout-*, oom-*) is saved in fuzz-out/<target>/, with its log; copy a
# file into tests/fuzz/corpus/<target>/ to have ctest replay it from then on (replay_<target> FILE reproduces it).
# KEEP_CORPUS=1 merges the inputs that found new coverage into tests/fuzz/corpus/<target>/ (libFuzzer -merge=1).
# FUZZ_FLAGS adds libFuzzer flags (e.g. FUZZ_FLAGS="-jobs=2 -workers=2"). JOBS: build parallelism; SKIP_BUILD=1
# runs the targets as built (while another build of build-sanitize/ is under way, say).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
all_targets=(calibration marker config dock_config frame_source)
seconds=${1:-600}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (${all_targets[*]})" >&2; exit 2; }
done

set -e
bash scripts/install-deps.sh sanitize
source scripts/sanitizers/env.sh
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  source scripts/sanitizers/configure.sh
  cmake --build build-sanitize -j"${JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}" "${targets[@]/#/replay_}"
fi
set +e

# libFuzzer reports leaks itself, once per input; an ASan error halts it, which is what we want.
# The reproducers from outside (tests/data/repro) seed the loader their name says.
declare -A repro_prefix=([calibration]=calib [marker]=marker [config]=config [dock_config]=config [frame_source]=frame)
status=0
summary=()
for t in "${targets[@]}"; do
  out=$root/fuzz-out/$t
  mkdir -p "$out"
  scratch=$(mktemp -d "${TMPDIR:-/tmp}/dualeye-fuzz-$t.XXXXXX")
  cp -r "tests/fuzz/corpus/$t/." "$scratch/"
  find tests/data/repro -name "${repro_prefix[$t]}-*" -exec cp {} "$scratch/" \;
  # -max_len: twice the largest seed, at least 4 KiB (a PNG frame, a calibration, a config all fit).
  largest=$(find "$scratch" -type f -printf '%s\n' | sort -n | tail -1)
  max_len=$(( 2 * ${largest:-0} > 4096 ? 2 * ${largest:-0} : 4096 ))
  stamp=$out/.started
  touch "$stamp"
  echo "== fuzz_$t: ${seconds} s, corpus $(find "$scratch" -type f | wc -l) files, -max_len=$max_len, findings in $out/"
  # shellcheck disable=SC2086
  build-sanitize/tests/fuzz/fuzz_"$t" "$scratch" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=4096 -artifact_prefix="$out/" -print_final_stats=1 ${FUZZ_FLAGS:-} >"$out/log.txt" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/log.txt" | tail -1 | awk '{print $2}')
  found=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \
          -o -name 'slow-unit-*' \) -newer "$stamp" | sort)
  if [ "${KEEP_CORPUS:-0}" = 1 ]; then
    build-sanitize/tests/fuzz/fuzz_"$t" -merge=1 -max_len="$max_len" -timeout=10 -rss_limit_mb=4096 \
      "tests/fuzz/corpus/$t" "$scratch" >>"$out/log.txt" 2>&1
  fi
  rm -rf "$scratch"
  line="fuzz_$t: exit $rc, ${execs:-?} executions in ${seconds} s"
  if [ -n "$found" ]; then
    status=1
    line+=", findings:"$'\n'"$(sed 's/^/    /' <<<"$found")"
    grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|SUMMARY' "$out/log.txt" | sed 's/^/    /'
  elif [ $rc -ne 0 ]; then
    status=1
    line+=" (see $out/log.txt)"
  fi
  echo "$line"
  summary+=("$line")
done
echo "== summary"
printf '%s\n' "${summary[@]}"
exit $status
