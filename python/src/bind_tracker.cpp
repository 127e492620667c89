// Tracker and TrackResult (dualeye/tracker.hpp). Frames are numpy arrays viewed in place as the engine's
// ImageViewBGR: no copy, whatever the row stride, so a slice of a larger image (a side-by-side frame's half, a
// crop) costs nothing.
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dualeye/tracker.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace dualeye::python {
namespace {

// `image` must be uint8 (height, width, 3) with each row's pixels packed: strides (s >= 3 width, 3, 1);
// ValueError naming the argument otherwise. The view is valid while `image` is alive and unchanged in shape.
ImageViewBGR view_of(const py::array& image, const char* name) {
  const bool packed_rows = image.ndim() == 3 && image.shape(2) == 3 && image.strides(2) == 1 &&
                           image.strides(1) == 3 && image.strides(0) >= 3 * image.shape(1);
  if (!image.dtype().is(py::dtype::of<std::uint8_t>()) || !packed_rows) {
    std::string shape, strides;
    for (py::ssize_t d = 0; d < image.ndim(); ++d) {
      if (d) shape += ", ", strides += ", ";
      shape += std::to_string(image.shape(d));
      strides += std::to_string(image.strides(d));
    }
    throw py::value_error(std::string(name) +
                          ": must be a uint8 numpy array (height, width, 3), BGR, rows top to bottom and each row's "
                          "pixels contiguous (a slice of rows and columns is fine); got dtype " +
                          py::str(image.dtype()).cast<std::string>() + ", shape (" + shape + "), strides (" + strides +
                          ")");
  }
  return {static_cast<const std::uint8_t*>(image.data()), static_cast<int>(image.shape(1)),
          static_cast<int>(image.shape(0)), static_cast<std::ptrdiff_t>(image.strides(0))};
}

void bind_result(py::module_& m) {
  py::class_<StageTimes>(m, "StageTimes", "wall time of each stage of Tracker.track, ms")
      .def_readonly("segment_ms", &StageTimes::segment_ms, "both images to per-class row prefix sums")
      .def_readonly("evolve_ms", &StageTimes::evolve_ms, "the GA's generations on this frame")
      .def_readonly("refine_ms", &StageTimes::refine_ms, "refinement, occlusion hold, the elites' spread")
      .def_readonly("adapt_filter_ms", &StageTimes::adapt_filter_ms, "lighting adaptation and temporal filter")
      .def_readonly("frame_ms", &StageTimes::frame_ms, "the whole call");
  py::class_<PoseUncertainty>(m, "PoseUncertainty", R"doc(
How well the pose is pinned down, from the spread of the GA's elites; not a calibrated covariance.)doc")
      .def_readonly("sigma_mm", &PoseUncertainty::sigma_mm,
                    "standard deviation of the elites' positions along x, y, z of the left camera frame, numpy "
                    "(3,), mm")
      .def_readonly("sigma_deg", &PoseUncertainty::sigma_deg,
                    "RMS rotation angle of the elites from the pose, degrees");
  py::class_<TrackResult>(m, "TrackResult", "one frame's pose and how it was found")
      .def_readonly("T_cam_marker", &TrackResult::T_cam_marker,
                    "the reported pose: marker frame into the left camera frame, mm (refined when refine.enabled)")
      .def_readonly("T_cam_marker_gene", &TrackResult::T_cam_marker_gene,
                    "the GA's best gene before refinement (left camera frame, mm): the pose `fitness` scores")
      .def_readonly("T_H_marker", &TrackResult::T_H_marker, "T_cam_marker in the vehicle frame H, mm")
      .def_readonly("T_cam_marker_filtered", &TrackResult::T_cam_marker_filtered,
                    "T_cam_marker through the temporal filter when filter.enabled, else T_cam_marker")
      .def_readonly("fitness", &TrackResult::fitness, "image fitness of the best gene: 1 a perfect match, 0 nothing")
      .def_readonly("detected", &TrackResult::detected,
                    "fitness >= fitness.detect_threshold; (n - 1)/n of it while the rotation is held")
      .def_readonly("generations", &TrackResult::generations, "generations evolved this frame")
      .def_readonly("evaluations", &TrackResult::evaluations, "image-fitness evaluations this frame")
      .def_readonly("times", &TrackResult::times, "StageTimes, ms")
      .def_readonly("uncertainty", &TrackResult::uncertainty, "PoseUncertainty of T_cam_marker (left camera frame)")
      .def_readonly("hidden_sphere", &TrackResult::hidden_sphere, "index of a sphere seen in neither image, else -1")
      .def_readonly("rotation_held", &TrackResult::rotation_held,
                    "the rotation about the visible spheres' axis is the last full view's (occlusion)");
}

}  // namespace

void bind_tracker(py::module_& m) {
  bind_result(m);
  py::class_<Tracker>(m, "Tracker", R"doc(
The per-frame tracker: Tracker(rig, marker, config=TrackerConfig()). ValueError naming the parameter when the
rig, marker or config is unusable. One tracker is used by one thread at a time.)doc")
      .def(py::init<const StereoRig&, const Marker&, const TrackerConfig&>(), py::arg("rig"), py::arg("marker"),
           py::arg("config") = TrackerConfig())
      .def(
          "track",
          [](Tracker& tracker, const py::array& left, const py::array& right, std::optional<double> time_s) {
            const ImageViewBGR left_view = view_of(left, "left"), right_view = view_of(right, "right");
            const py::gil_scoped_release unlocked;  // the arrays stay referenced by the call's arguments
            return tracker.track(left_view, right_view, time_s);
          },
          py::arg("left"), py::arg("right"), py::arg("time_s") = py::none(), R"doc(
One stereo frame -> TrackResult. left, right: numpy uint8 (height, width, 3), BGR as cv2 reads them, of the
rig's image sizes; used in place, not copied (any row stride: a slice of a side-by-side frame is fine); other
dtypes, shapes or column strides raise ValueError naming the argument (np.ascontiguousarray converts one).
time_s: the frame's time in seconds (a capture's CAP_PROP_POS_MSEC / 1000), pacing the temporal filter; None:
frames 1/30 s apart. The GIL is released while it runs.)doc")
      .def("reset", &Tracker::reset, "forget the population, filter and adapted classes: the next frame starts cold")
      .def_property_readonly("backend_name", &Tracker::backend_name, "the fitness backend in use (e.g. simd, vulkan)")
      .def_property_readonly("rig", &Tracker::rig, py::return_value_policy::copy, "a copy of the rig")
      .def_property_readonly("marker", &Tracker::marker, py::return_value_policy::copy)
      .def_property_readonly("config", &Tracker::config, py::return_value_policy::copy,
                             "a copy of the config in force");
}

}  // namespace dualeye::python
