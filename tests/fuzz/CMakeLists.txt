# Fuzz targets for the loaders of user files (docs/reliability.md). Each fuzz_<target>.cpp is one
# LLVMFuzzerTestOneInput; every build links it with replay_main.cpp into replay_<target>, and ctest replays the
# checked-in seed corpus corpus/<target>/ through it (fuzz_replay_<target>). With DUALEYE_FUZZ (clang, in the
# sanitizer build: scripts/fuzz.sh) it is also linked with libFuzzer into fuzz_<target>.
set(DUALEYE_FUZZ_TARGETS calibration marker config dock_config frame_source)

add_library(dualeye_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(dualeye_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dualeye_fuzz_support PUBLIC dualeye_host)

# Inputs too large to keep in the repository, written at configure time into the build's corpus-generated/:
# a document nested 100000 levels deep ('[', '{"a":', '<a>'), the depth reported to crash the YAML, JSON and XML
# parsers. The replay tests replay them beside corpus/ (scripts/fuzz.sh leaves them out: too slow to mutate).
set(generated ${CMAKE_CURRENT_BINARY_DIR}/corpus-generated)
string(REPEAT "[" 100000 open_seq)
string(REPEAT "{\"a\":" 100000 open_json)
string(REPEAT "<a>" 100000 open_xml)
file(WRITE ${generated}/calibration/nested-100000-yaml-seq.yml "${open_seq}\n")
file(WRITE ${generated}/calibration/nested-100000-json-object.json "${open_json}\n")
file(WRITE ${generated}/calibration/nested-100000-xml.xml "<?xml version=\"1.0\"?>\n<opencv_storage>${open_xml}\n")
foreach(target IN ITEMS marker config dock_config)
  file(WRITE ${generated}/${target}/nested-100000-yaml-seq.yml "${open_seq}\n")
endforeach()
file(MAKE_DIRECTORY ${generated}/frame_source)

# The reproducers found from outside (tests/data/repro, kept once for this and the bad-input matrix) seed the
# corpus of the loader their name says.
set(repro_prefix_calibration calib)
set(repro_prefix_marker marker)
set(repro_prefix_config config)
set(repro_prefix_dock_config config)
set(repro_prefix_frame_source frame)

math(EXPR replay_timeout "120 * ${DUALEYE_TEST_TIMEOUT_FACTOR}")
foreach(target IN LISTS DUALEYE_FUZZ_TARGETS)
  add_executable(replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE dualeye_fuzz_support)
  file(GLOB repro CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/repro/${repro_prefix_${target}}-*)
  add_test(NAME fuzz_replay_${target}
           COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${generated}/${target} ${repro})
  set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT ${replay_timeout} LABELS fuzz)
  if(DUALEYE_TEST_ENVIRONMENT)
    set_tests_properties(fuzz_replay_${target} PROPERTIES ENVIRONMENT "${DUALEYE_TEST_ENVIRONMENT}")
  endif()

  if(DUALEYE_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE dualeye_fuzz_support)
  endif()
endforeach()
