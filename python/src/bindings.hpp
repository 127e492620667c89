// The Python module _dualeye, one binder per area; each adds its classes and functions to the module.
#pragma once

#include <pybind11/pybind11.h>

namespace dualeye::python {

void bind_pose(pybind11::module_& m);     // Transform
void bind_types(pybind11::module_& m);    // CameraIntrinsics, StereoRig, Marker, TrackerConfig
void bind_files(pybind11::module_& m);    // the loaders (include/dualeye/files.hpp) and read_image
void bind_tracker(pybind11::module_& m);  // Tracker, TrackResult
void bind_dock(pybind11::module_& m);     // run_dock, DockResult

}  // namespace dualeye::python
