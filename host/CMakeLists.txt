# host: everything around the engine that touches files, video, OpenCV or a simulated world, one static library
# per folder; each links only what it stands on:
#
#   dualeye_files     what a user hands the tracker: calibration, marker, config (YAML, FileStorage), the
#                     loaders include/dualeye/files.hpp makes public                        -> engine internals
#   dualeye_io        video, image sequences, writers, plots, the CLI's progress            -> files
#   dualeye_led       paper 004's monocular LED-marker pipeline and its two estimators      -> files, io
#   dualeye_sim       the simulator (scenes, renderer, vehicle): produces data, saves none     -> engine internals
#   dualeye_dock      the closed docking loop and its outputs                                  -> sim, io, led
#   dualeye_perf      the bench frame and `dualeye bench`'s headline set                       -> sim, io
#   dualeye_hil       the simulator as a live vehicle: UDP commands in, RTP camera streams out -> dock, io, net
#   dualeye_analysis  fullsearch, gasweep, the LED pipeline scored on rendered sequences       -> sim, io, led
#   dualeye_baseline  the blob-triangulation baseline the tracker is measured against          -> engine internals
#   dualeye_net       UDP endpoints and sockets                                                -> the C++ library alone
#   dualeye_mavlink   MAVLink 2 for ArduSub: CRC, messages, frames, the dock pose and its stream  -> net, Eigen, core
#   dualeye_live      live stereo capture, pairing by time, recording and replay               -> io
#   dualeye_servo     the live loop on the vehicle: deadline, fail-safes, outputs, replay plan -> dock, live, mavlink
#   dualeye           the binary (host/cli)               -> io, led, sim, dock, hil, perf, analysis, servo
#
# dualeye_host is all of them but the binary, for the test and bench programs.
function(dualeye_host_library target folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${target} STATIC ${sources})
  target_link_libraries(${target} PUBLIC ${ARGN})
endfunction()

# GStreamer itself, beside OpenCV's use of it: io checks a pipeline description with GStreamer's parser first.
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0)
dualeye_host_library(dualeye_files files dualeye_internal dualeye_opencv_core yaml-cpp)
dualeye_host_library(dualeye_io io dualeye_files dualeye_opencv PkgConfig::GSTREAMER)
dualeye_host_library(dualeye_led led dualeye_files dualeye_io dualeye_opencv)
dualeye_host_library(dualeye_sim sim dualeye_internal dualeye_opencv)
dualeye_host_library(dualeye_dock dock dualeye_sim dualeye_io dualeye_led Threads::Threads)
dualeye_host_library(dualeye_hil hil dualeye_dock dualeye_io dualeye_net)
dualeye_host_library(dualeye_perf perf dualeye_sim dualeye_io Threads::Threads)
dualeye_host_library(dualeye_analysis analysis dualeye_sim dualeye_io dualeye_led)
dualeye_host_library(dualeye_baseline baseline dualeye_internal dualeye_opencv)
# net and mavlink stand outside the engine and OpenCV, so the MAVLink driver plug-in (plugins/mavlink_driver)
# links them into its shared library. mavlink takes only to_rpy_deg from the
# engine's core; the plug-in's objects do not reach it.
dualeye_host_library(dualeye_net net)
target_include_directories(dualeye_net PUBLIC ${PROJECT_SOURCE_DIR})
dualeye_host_library(dualeye_mavlink mavlink dualeye_net dualeye_core Eigen3::Eigen)
dualeye_host_library(dualeye_live live dualeye_io Threads::Threads)
dualeye_host_library(dualeye_servo servo dualeye_dock dualeye_live dualeye_mavlink)

add_library(dualeye_host INTERFACE)
target_link_libraries(dualeye_host INTERFACE dualeye_files dualeye_io dualeye_led dualeye_sim dualeye_dock dualeye_hil
                                             dualeye_perf dualeye_analysis dualeye_baseline dualeye_net dualeye_mavlink
                                             dualeye_live dualeye_servo)

file(GLOB DUALEYE_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(dualeye ${DUALEYE_CLI_SOURCES})
target_link_libraries(dualeye PRIVATE dualeye_io dualeye_led dualeye_sim dualeye_dock dualeye_hil dualeye_perf
                                      dualeye_analysis dualeye_servo CLI11::CLI11)
set_target_properties(dualeye PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Every command's file includes CLI11 (commands.hpp), a header-only library of about 6 s to compile, and most reach
# Eigen through the public headers: both parsed once for the 15 files.
target_precompile_headers(dualeye PRIVATE <CLI/CLI.hpp> <Eigen/Geometry>)
