# Sanitizer and fuzzing builds (docs/reliability.md; scripts/sanitize.sh and scripts/fuzz.sh make them).
#
#   -DDUALEYE_SANITIZE=address,undefined   passed to -fsanitize= when compiling and linking everything (the
#                                          engine, host, tests, test plug-ins); frame pointers kept for stacks;
#                                          UBSan does not recover, so a finding fails the test that made it.
#                                          ctest runs every test with the sanitizers' options (below) and
#                                          DUALEYE_TEST_TIMEOUT_FACTOR times the usual timeouts.
#   -DDUALEYE_FUZZ=ON                      (clang, with DUALEYE_SANITIZE) the libFuzzer targets of tests/fuzz;
#                                          all code is compiled with coverage (-fsanitize=fuzzer-no-link) so one
#                                          build dir serves the sanitizer suite and the fuzzers.
set(DUALEYE_SANITIZE "" CACHE STRING "Sanitizers for -fsanitize= (e.g. address,undefined); empty: none")
option(DUALEYE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang and DUALEYE_SANITIZE)" OFF)

set(DUALEYE_TEST_ENVIRONMENT "")
if(NOT DUALEYE_SANITIZE)
  set(DUALEYE_TEST_TIMEOUT_FACTOR 1)
else()
  add_compile_options(-fsanitize=${DUALEYE_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${DUALEYE_SANITIZE})
  if(DUALEYE_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=all)
    add_link_options(-fno-sanitize-recover=all)
  endif()
  # The sanitized suite runs some 2-10x slower; the timeouts grow with it rather than dropping a test. (No
  # plain variable of this name is set first: it would hide the cache entry.)
  set(DUALEYE_TEST_TIMEOUT_FACTOR 4 CACHE STRING "Test timeouts are multiplied by this in a sanitizer build")
  # The same options scripts/sanitize.sh exports, so a plain `ctest --test-dir build-sanitize` behaves alike.
  set(DUALEYE_LSAN_SUPPRESSIONS ${PROJECT_SOURCE_DIR}/scripts/sanitizers/lsan.supp)
  # The Vulkan loader unloads Mesa's lavapipe at vkDestroyInstance, and a block lavapipe still points to from its
  # globals then shows as a leak from an "<unknown module>" that no suppression can name. Preloaded, the driver
  # stays mapped: LSan scans its globals, and its frames keep their names (lsan.supp).
  find_file(DUALEYE_LAVAPIPE libvulkan_lvp.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib64 /usr/lib
            NO_DEFAULT_PATH)
  set(DUALEYE_TEST_ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
      "LSAN_OPTIONS=suppressions=${DUALEYE_LSAN_SUPPRESSIONS}:print_suppressions=0")
  if(DUALEYE_LAVAPIPE)
    list(APPEND DUALEYE_TEST_ENVIRONMENT "LD_PRELOAD=${DUALEYE_LAVAPIPE}")
  endif()
endif()

if(DUALEYE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUALEYE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT DUALEYE_SANITIZE)
    message(FATAL_ERROR "DUALEYE_FUZZ needs a sanitizer build: -DDUALEYE_SANITIZE=address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
