find_package(GTest REQUIRED)
include(GoogleTest)

# Timeouts are DUALEYE_TEST_TIMEOUT_FACTOR (cmake/DualeyeSanitize.cmake: 1, more in a sanitizer build) times these.
math(EXPR DUALEYE_TEST_TIMEOUT "600 * ${DUALEYE_TEST_TIMEOUT_FACTOR}")
math(EXPR DUALEYE_DISCOVERY_TIMEOUT "60 * ${DUALEYE_TEST_TIMEOUT_FACTOR}")
set(DUALEYE_DISCOVERED_TEST_LISTS "")

# What every test stands on (support/test_support.hpp: scratch directories, running the CLI), compiled once: as a
# source of each of the 84 executables it took 326 s of a clean build's 1,833 s of compiling (.ninja_log).
add_library(dualeye_test_support STATIC support/test_support.cpp)
target_include_directories(dualeye_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualeye_test_support PUBLIC GTest::gtest)
target_compile_definitions(dualeye_test_support PRIVATE DUALEYE_BINARY="$<TARGET_FILE:dualeye>")

# Programs run beside a test (support/background_process.hpp), compiled once for every test that wants one; it
# stands on test_support's ScratchDir.
add_library(dualeye_test_process STATIC support/background_process.cpp)
target_link_libraries(dualeye_test_process PUBLIC dualeye_test_support)

# One executable per test file, so a failing area is visible by name in ctest's summary.
set(DUALEYE_SHARED_FIXTURE_TESTS test_adaptation test_cli_bad_inputs test_cli_fullsearch test_cli_gasweep test_cli_servo
                                  test_cli_track test_refine test_render_effects test_renderer)
# Real-time runs (a simulated vehicle streaming at 30 fps to servo's live loop): each executable is one ctest
# test that runs alone, so the machine's other tests do not take the cores the 33 ms frames need.
set(DUALEYE_REAL_TIME_TESTS test_cli_servo_hil)
file(GLOB DUALEYE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS DUALEYE_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dualeye_host dualeye_test_process dualeye_test_support GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests that run the CLI (test_cli_*) find the binary here.
  target_compile_definitions(${name} PRIVATE DUALEYE_BINARY="$<TARGET_FILE:dualeye>")
  # The POV-Ray corpus' image cache (host/sim/povray.hpp): in the build tree, so a rerun of the suite renders nothing.
  target_compile_definitions(${name} PRIVATE DUALEYE_POVRAY_CACHE="${PROJECT_BINARY_DIR}/povray-cache")
  # A test file's own code is assertions and set-up; what it measures is compiled with the build's flags in the
  # libraries. -O1 in place of Release's -O3 takes about a quarter off a test file's compiling.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  # GoogleTest, Eigen and OpenCV's core, parsed once for all the test files instead of once for each (about 2.5 s
  # of a file's compiling). The first test's executable compiles them, since every test must be compiled as they
  # were: a library's would be built with -fPIC, which GCC silently ignores in an executable's -fPIE compile
  # (-Winvalid-pch says so). Only these three: a test's own includes still say what it uses.
  if(NOT DEFINED DUALEYE_TEST_PCH_OWNER)
    set(DUALEYE_TEST_PCH_OWNER ${name})
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Geometry> <opencv2/core.hpp>)
  else()
    target_precompile_headers(${name} REUSE_FROM ${DUALEYE_TEST_PCH_OWNER})
  endif()
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Winvalid-pch>)
  if(name MATCHES "^test_cli_")
    add_dependencies(${name} dualeye)
  endif()
  # ctest runs each discovered test in its own process, so a suite fixture that renders a sequence once
  # (SetUpTestSuite) would render it again for every test: such executables run as one ctest test.
  if(name IN_LIST DUALEYE_SHARED_FIXTURE_TESTS OR name IN_LIST DUALEYE_REAL_TIME_TESTS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${DUALEYE_TEST_TIMEOUT})
    if(name IN_LIST DUALEYE_REAL_TIME_TESTS)
      set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
    endif()
    if(DUALEYE_TEST_ENVIRONMENT)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "${DUALEYE_TEST_ENVIRONMENT}")
    endif()
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${DUALEYE_DISCOVERY_TIMEOUT} TEST_LIST ${name}_TESTS
                         PROPERTIES TIMEOUT ${DUALEYE_TEST_TIMEOUT})
    list(APPEND DUALEYE_DISCOVERED_TEST_LISTS ${name}_TESTS)
  endif()
endforeach()

# The sanitizers' options on every discovered test: ctest includes this after the discovered tests' files, whose
# TEST_LIST variables name them (a list-valued ENVIRONMENT does not survive gtest_discover_tests' PROPERTIES).
if(DUALEYE_TEST_ENVIRONMENT)
  set(environment_script ${CMAKE_CURRENT_BINARY_DIR}/dualeye_test_environment.cmake)
  file(WRITE ${environment_script} "set(environment [==[${DUALEYE_TEST_ENVIRONMENT}]==])\n")
  foreach(list IN LISTS DUALEYE_DISCOVERED_TEST_LISTS)
    file(APPEND ${environment_script}
         "if(${list})\n  set_tests_properties(\${${list}} PROPERTIES ENVIRONMENT \"\${environment}\")\nendif()\n")
  endforeach()
endif()

# ---- Plug-ins for test_plugin, test_dock and test_cli_dock_plugins: small C shared libraries loaded at run time
# (dualeye/controller_plugin.h), so the ABI is exercised from C exactly as a vehicle integrator would build against it.
if(TARGET test_plugin AND TARGET test_dock AND TARGET test_cli_dock_plugins AND TARGET test_cli_servo)
  enable_language(C)
  set(DUALEYE_TEST_PLUGINS example_controller example_driver bad_abi_controller not_a_plugin)
  foreach(plugin IN LISTS DUALEYE_TEST_PLUGINS)
    add_library(plugin_${plugin} MODULE plugins/${plugin}.c)
    target_include_directories(plugin_${plugin} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    set_target_properties(plugin_${plugin} PROPERTIES OUTPUT_NAME ${plugin} PREFIX "" C_STANDARD 11
                                                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  endforeach()
  # The same driver built against ABI version 1, which must keep loading.
  add_library(plugin_example_driver_v1 MODULE plugins/example_driver.c)
  target_include_directories(plugin_example_driver_v1 PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(plugin_example_driver_v1 PRIVATE EXAMPLE_DRIVER_ABI=1)
  set_target_properties(plugin_example_driver_v1 PROPERTIES OUTPUT_NAME example_driver_v1 PREFIX "" C_STANDARD 11
                                                           C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  list(APPEND DUALEYE_TEST_PLUGINS example_driver_v1)
  foreach(consumer IN ITEMS test_plugin test_dock test_cli_dock_plugins test_cli_servo)
    foreach(plugin IN LISTS DUALEYE_TEST_PLUGINS)
      add_dependencies(${consumer} plugin_${plugin})
    endforeach()
    target_compile_definitions(${consumer} PRIVATE
      DUALEYE_EXAMPLE_CONTROLLER="$<TARGET_FILE:plugin_example_controller>"
      DUALEYE_EXAMPLE_DRIVER="$<TARGET_FILE:plugin_example_driver>"
      DUALEYE_EXAMPLE_DRIVER_V1="$<TARGET_FILE:plugin_example_driver_v1>"
      DUALEYE_BAD_ABI_CONTROLLER="$<TARGET_FILE:plugin_bad_abi_controller>"
      DUALEYE_NOT_A_PLUGIN="$<TARGET_FILE:plugin_not_a_plugin>")
  endforeach()
endif()

# ---- The MAVLink driver plug-in dualeye ships (plugins/mavlink_driver), loaded from its real shared library by
# test_mavlink_stream and by `dualeye servo` in test_cli_servo.
foreach(consumer IN ITEMS test_mavlink_stream test_cli_servo)
  add_dependencies(${consumer} dualeye_mavlink_driver)
  target_compile_definitions(${consumer} PRIVATE DUALEYE_MAVLINK_DRIVER="$<TARGET_FILE:dualeye_mavlink_driver>")
endforeach()

# test_hil runs `dualeye hil` and loads the UDP driver it names, as `dualeye servo` does in test_cli_servo_hil.
if(TARGET test_hil)
  add_dependencies(test_hil dualeye dualeye_udp_driver)
  target_compile_definitions(test_hil PRIVATE DUALEYE_UDP_DRIVER="$<TARGET_FILE:dualeye_udp_driver>")
endif()
if(TARGET test_cli_servo_hil)
  add_dependencies(test_cli_servo_hil dualeye_udp_driver)
endif()

# The throughput profile (scripts/profile.py; docs/performance.md, "The CI profile"): a short `dualeye bench` and
# the wide search's frame, its JSON in Testing/profile/ beside ctest's own logs. Failing only on a ratio within
# the run, so only in an optimised build without sanitizers, where a ratio says something about the code.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT DUALEYE_SANITIZE AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  add_test(NAME ci_profile COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/profile.py
                                   $<TARGET_FILE:dualeye> ${PROJECT_BINARY_DIR}/Testing/profile)
  math(EXPR profile_timeout "120 * ${DUALEYE_TEST_TIMEOUT_FACTOR}")
  # Alone, so the ratios it checks are not those of whatever else ctest runs on the same cores.
  set_tests_properties(ci_profile PROPERTIES TIMEOUT ${profile_timeout} RUN_SERIAL TRUE)
endif()

# Fuzz targets' replay executables (every build) and, with DUALEYE_FUZZ, the libFuzzer targets.
add_subdirectory(fuzz)

# Last, so it runs after every gtest_discover_tests include file.
if(DUALEYE_TEST_ENVIRONMENT)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${environment_script})
endif()
