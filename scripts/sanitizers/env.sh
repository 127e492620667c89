# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the sanitizers' run-time options. cmake/DualeyeSanitize.cmake
# sets the same ones on every ctest test of a sanitizer build, so a plain `ctest --test-dir build-sanitize` agrees.
sanitizers_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$sanitizers_dir/lsan.supp:print_suppressions=0"
# Not exported here, as it would reach the compiler too: ctest preloads Mesa's lavapipe for every test of a sanitizer
# build (cmake/DualeyeSanitize.cmake). To run a sanitized binary that uses Vulkan by hand, add
# LD_PRELOAD=$DUALEYE_SANITIZER_PRELOAD, or it reports a leak from an "<unknown module>" (docs/reliability.md).
DUALEYE_SANITIZER_PRELOAD=$(ls /usr/lib/*/libvulkan_lvp.so 2>/dev/null | head -1)
