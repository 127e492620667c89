# host: files, video, OpenCV, the simulator, the closed docking loop; cli: the binary.
file(GLOB_RECURSE DUALEYE_HOST_SOURCES CONFIGURE_DEPENDS io/*.cpp sim/*.cpp dock/*.cpp perf/*.cpp analysis/*.cpp)
add_library(dualeye_host STATIC ${DUALEYE_HOST_SOURCES})
target_link_libraries(dualeye_host PUBLIC dualeye_internal dualeye_opencv yaml-cpp Threads::Threads)

file(GLOB DUALEYE_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(dualeye ${DUALEYE_CLI_SOURCES})
target_link_libraries(dualeye PRIVATE dualeye_host CLI11::CLI11)
set_target_properties(dualeye PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
