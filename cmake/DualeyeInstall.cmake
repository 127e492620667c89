# What `cmake --install` puts under a prefix, and the CMake and pkg-config packages a user's project finds it by:
#
#   lib/libdualeye.so.0.2.0      the public library: the engine, the tracker's backends and the file loaders
#                                (include/dualeye/files.hpp) in one shared object; its only public dependency
#                                is Eigen, the rest (Highway, Vulkan, yaml-cpp, OpenCV core) stays inside
#   include/dualeye/             the public headers, version.hpp among them
#   lib/cmake/dualeye/           dualeyeConfig.cmake: dualeye::dualeye and dualeye::plugin_headers
#   lib/pkgconfig/dualeye.pc
#   bin/dualeye                  the binary; lib/dualeye/ the plug-ins dualeye ships (MAVLink, UDP drivers)
#   share/doc/dualeye/           README, LICENSE, CHANGELOG and docs/
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# One shared object from the layers' own objects: the static layers stay what host/, tests/ and bench/ link,
# and nothing is compiled twice.
set(DUALEYE_LIBRARY_LAYERS dualeye_core dualeye_simd dualeye_vulkan dualeye_tracker dualeye_control dualeye_docking
                           dualeye_files)
set(layer_objects)
foreach(layer IN LISTS DUALEYE_LIBRARY_LAYERS)
  list(APPEND layer_objects $<TARGET_OBJECTS:${layer}>)
endforeach()
add_library(dualeye_library SHARED ${layer_objects})
add_dependencies(dualeye_library ${DUALEYE_LIBRARY_LAYERS})
target_link_libraries(dualeye_library
  PUBLIC Eigen3::Eigen
  PRIVATE hwy::hwy Vulkan::Vulkan yaml-cpp dualeye_opencv_core Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(dualeye_library PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<BUILD_INTERFACE:${DUALEYE_GENERATED_INCLUDE}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(dualeye_library INTERFACE cxx_std_20)
# Before 1.0 a minor version may change the ABI, so the soname carries major.minor.
set_target_properties(dualeye_library PROPERTIES OUTPUT_NAME dualeye EXPORT_NAME dualeye
                                                 VERSION ${PROJECT_VERSION}
                                                 SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                                                 LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_library(dualeye::dualeye ALIAS dualeye_library)

# A controller or driver plug-in needs the C header alone (include/dualeye/controller_plugin.h), not the library.
add_library(dualeye_plugin_headers INTERFACE)
target_include_directories(dualeye_plugin_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(dualeye_plugin_headers PROPERTIES EXPORT_NAME plugin_headers)
add_library(dualeye::plugin_headers ALIAS dualeye_plugin_headers)

install(TARGETS dualeye_library dualeye_plugin_headers EXPORT dualeyeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library NAMELINK_COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/dualeye ${DUALEYE_GENERATED_INCLUDE}/dualeye
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)

set(DUALEYE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dualeye)
install(EXPORT dualeyeTargets NAMESPACE dualeye:: DESTINATION ${DUALEYE_CMAKE_DIR} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dualeyeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/dualeyeConfig.cmake
                              INSTALL_DESTINATION ${DUALEYE_CMAKE_DIR})
# 0.2.x answers find_package(dualeye 0.2): before 1.0 a new minor version is a new interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/dualeyeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/dualeyeConfig.cmake
              ${PROJECT_BINARY_DIR}/package/dualeyeConfigVersion.cmake
        DESTINATION ${DUALEYE_CMAKE_DIR} COMPONENT development)

file(RELATIVE_PATH DUALEYE_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" DUALEYE_PC_TO_PREFIX "${DUALEYE_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/dualeye.pc.in ${PROJECT_BINARY_DIR}/package/dualeye.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/dualeye.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT development)

install(TARGETS dualeye RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
install(TARGETS dualeye_mavlink_driver dualeye_udp_driver LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dualeye
        COMPONENT tools)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT documentation)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT documentation)
