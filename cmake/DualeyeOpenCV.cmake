# Debian ships OpenCV's CMake package config only with the meta package libopencv-dev, which pulls in every
# module. We install just the component -dev packages we use, so we locate their headers and libraries here.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(DUALEYE_OPENCV_MODULES core imgproc imgcodecs videoio calib3d)
add_library(dualeye_opencv INTERFACE)
target_include_directories(dualeye_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIR})
foreach(module IN LISTS DUALEYE_OPENCV_MODULES)
  find_library(OpenCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(dualeye_opencv INTERFACE ${OpenCV_${module}_LIBRARY})
endforeach()
# core alone, for the loaders in the installed library (host/files: cv::FileStorage writes calibrations).
add_library(dualeye_opencv_core INTERFACE)
target_include_directories(dualeye_opencv_core SYSTEM INTERFACE ${OpenCV_INCLUDE_DIR})
target_link_libraries(dualeye_opencv_core INTERFACE ${OpenCV_core_LIBRARY})
