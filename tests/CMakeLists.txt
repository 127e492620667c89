find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so a failing area is visible by name in ctest's summary.
file(GLOB DUALEYE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS DUALEYE_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} support/test_support.cpp)
  target_link_libraries(${name} PRIVATE dualeye_host GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests that run the CLI (test_cli_*) find the binary here.
  target_compile_definitions(${name} PRIVATE DUALEYE_BINARY="$<TARGET_FILE:dualeye>")
  if(name MATCHES "^test_cli_")
    add_dependencies(${name} dualeye)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
