# The engine: pure computation, Eigen its only public dependency. One static library per layer; each links
# only the layers below it, so this file is the engine's dependency graph:
#
#   dualeye_core     geometry, segmentation, model, stats, parallel (the worker pool), fitness (FitnessBackend, the
#                    scalar reference), ga (the CPU GAs behind PoseSearch), refine, adaptation, filter
#   dualeye_simd     fitness/simd: the Highway backend                                     -> core
#   dualeye_vulkan   vulkan + shaders/: the GPU backend and the device-resident evolution  -> core
#   dualeye_tracker  tracker: the per-frame pipeline and the choices made when it is built (make_backend with
#                    its Vulkan fall-back, make_pose_search with the wide search that runs on the device)
#                                                                                  -> core; simd, vulkan privately
#   dualeye_control  control: laws, allocation, linearisation, plug-in controllers and drivers   -> core
#   dualeye_docking  docking: DockingStrategy                                                    -> control
#   dualeye_engine   the public library: tracker, control, docking; its consumers see include/ only
#   dualeye_internal the engine with its internal headers (engine/...), for host/, tests/ and bench/ alone

# The SIMD backend must round exactly as the scalar reference does, so no pass may fuse a multiply and an add
# behind either's back (GCC fuses vector intrinsics too under its default -ffp-contract=fast). Every layer keeps
# it, so the engine computes as it is written wherever its arithmetic runs.
add_compile_options(-ffp-contract=off)

# A layer sees include/ publicly and the repository root (engine/... internal headers) privately.
function(dualeye_engine_layer target)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<BUILD_INTERFACE:${DUALEYE_GENERATED_INCLUDE}>
                                       PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

# Sources are picked up per folder, so a new file lands in the layer its folder belongs to.
set(DUALEYE_CORE_FOLDERS geometry segmentation model stats parallel fitness ga refine adaptation filter)
set(DUALEYE_CORE_GLOBS)
foreach(folder IN LISTS DUALEYE_CORE_FOLDERS)
  list(APPEND DUALEYE_CORE_GLOBS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
endforeach()
file(GLOB DUALEYE_CORE_SOURCES CONFIGURE_DEPENDS ${DUALEYE_CORE_GLOBS})
dualeye_engine_layer(dualeye_core ${DUALEYE_CORE_SOURCES})
# Highway: segmentation classifies a row of pixels with run-time dispatched kernels (classify_row.cpp).
target_link_libraries(dualeye_core PUBLIC Eigen3::Eigen PRIVATE hwy::hwy Threads::Threads)

file(GLOB DUALEYE_SIMD_SOURCES CONFIGURE_DEPENDS fitness/simd/*.cpp)
dualeye_engine_layer(dualeye_simd ${DUALEYE_SIMD_SOURCES})
target_link_libraries(dualeye_simd PUBLIC dualeye_core PRIVATE hwy::hwy Threads::Threads)

# engine/vulkan's headers name Vulkan types (context.hpp), so whoever includes them needs the headers; the
# loader stays private. Nothing in include/dualeye names them, and dualeye_engine links this layer only
# through dualeye_tracker's private link.
file(GLOB DUALEYE_VULKAN_SOURCES CONFIGURE_DEPENDS vulkan/*.cpp)
dualeye_engine_layer(dualeye_vulkan ${DUALEYE_VULKAN_SOURCES})
target_link_libraries(dualeye_vulkan PUBLIC dualeye_core Vulkan::Headers PRIVATE Vulkan::Vulkan dualeye_shaders)

file(GLOB DUALEYE_TRACKER_SOURCES CONFIGURE_DEPENDS tracker/*.cpp)
dualeye_engine_layer(dualeye_tracker ${DUALEYE_TRACKER_SOURCES})
target_link_libraries(dualeye_tracker PUBLIC dualeye_core PRIVATE dualeye_simd dualeye_vulkan)

# dl: controller and driver plug-ins are loaded at run time (dualeye/controller_plugin.h).
file(GLOB DUALEYE_CONTROL_SOURCES CONFIGURE_DEPENDS control/*.cpp)
dualeye_engine_layer(dualeye_control ${DUALEYE_CONTROL_SOURCES})
target_link_libraries(dualeye_control PUBLIC dualeye_core PRIVATE ${CMAKE_DL_LIBS})

file(GLOB DUALEYE_DOCKING_SOURCES CONFIGURE_DEPENDS docking/*.cpp)
dualeye_engine_layer(dualeye_docking ${DUALEYE_DOCKING_SOURCES})
target_link_libraries(dualeye_docking PUBLIC dualeye_control)

add_library(dualeye_engine INTERFACE)
target_link_libraries(dualeye_engine INTERFACE dualeye_tracker dualeye_control dualeye_docking)

add_library(dualeye_internal INTERFACE)
target_include_directories(dualeye_internal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dualeye_internal INTERFACE dualeye_engine dualeye_simd dualeye_vulkan)
