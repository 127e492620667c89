cmake_minimum_required(VERSION 3.25)
project(dualeye VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
include(DualeyeOpenCV)
find_package(Threads REQUIRED)
find_package(hwy REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)

# Each folder is one layer; sources are picked up per folder so a new file lands in the layer it sits in.
# engine: pure computation (Eigen only). host: files, video, OpenCV, the simulator, the closed docking loop.
# cli: the binary.
file(GLOB_RECURSE DUALEYE_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(dualeye_engine STATIC ${DUALEYE_ENGINE_SOURCES})
target_include_directories(dualeye_engine PUBLIC include ${CMAKE_CURRENT_SOURCE_DIR})
# dl: controller and driver plug-ins are loaded at run time (dualeye/controller_plugin.h). Highway and Vulkan
# stay behind engine/ headers: nothing in include/dualeye names their types.
target_link_libraries(dualeye_engine PUBLIC Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS}
                                     PRIVATE hwy::hwy Vulkan::Vulkan)
# The SIMD backend must round exactly as the scalar reference does, so no pass may fuse a multiply and an add
# behind either's back (GCC fuses vector intrinsics too under its default -ffp-contract=fast).
target_compile_options(dualeye_engine PRIVATE -ffp-contract=off)

# Compute shaders: shaders/*.comp to SPIR-V at build time, embedded as uint32_t arrays in generated headers
# (<build>/generated/shaders/<name>.spv.h, array <name>_spv), so the binary carries its kernels.
file(GLOB DUALEYE_SHADERS CONFIGURE_DEPENDS shaders/*.comp)
file(GLOB DUALEYE_SHADER_INCLUDES CONFIGURE_DEPENDS shaders/*.glsl)
set(DUALEYE_SHADER_HEADERS)
foreach(shader IN LISTS DUALEYE_SHADERS)
  get_filename_component(shader_name ${shader} NAME_WE)
  set(header ${CMAKE_BINARY_DIR}/generated/shaders/${shader_name}.spv.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated/shaders
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.1 -I${CMAKE_CURRENT_SOURCE_DIR}/shaders
            --vn ${shader_name}_spv -o ${header} ${shader}
    DEPENDS ${shader} ${DUALEYE_SHADER_INCLUDES}
    COMMENT "glslang: ${shader_name}.comp"
    VERBATIM)
  list(APPEND DUALEYE_SHADER_HEADERS ${header})
endforeach()
add_custom_target(dualeye_shaders DEPENDS ${DUALEYE_SHADER_HEADERS})
add_dependencies(dualeye_engine dualeye_shaders)
target_include_directories(dualeye_engine PRIVATE ${CMAKE_BINARY_DIR}/generated)

file(GLOB_RECURSE DUALEYE_HOST_SOURCES CONFIGURE_DEPENDS host/io/*.cpp host/sim/*.cpp host/dock/*.cpp
                                                      host/perf/*.cpp host/analysis/*.cpp)
add_library(dualeye_host STATIC ${DUALEYE_HOST_SOURCES})
target_link_libraries(dualeye_host PUBLIC dualeye_engine dualeye_opencv yaml-cpp)

file(GLOB DUALEYE_CLI_SOURCES CONFIGURE_DEPENDS host/cli/*.cpp)
add_executable(dualeye ${DUALEYE_CLI_SOURCES})
target_link_libraries(dualeye PRIVATE dualeye_host CLI11::CLI11)
set_target_properties(dualeye PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(DUALEYE_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(DUALEYE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

option(DUALEYE_BUILD_TESTS "Build the GoogleTest suite" ON)
if(DUALEYE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
