// The tracker's inputs: the stereo rig, the marker and the tracker config (dualeye/camera.hpp, marker.hpp,
// config.hpp). The rig and config are read/write; a marker comes from load_marker and is read-only here, its
// lists returned as tuples so that an edit in place cannot be silently lost on a copy.
#include <array>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "dualeye/camera.hpp"
#include "dualeye/config.hpp"
#include "dualeye/marker.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace dualeye::python {
namespace {

template <typename T>
py::tuple tuple_of(const std::vector<T>& items) {
  py::tuple tuple(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) tuple[i] = py::cast(items[i]);
  return tuple;
}

// A (lo, hi) range of the search box, mm.
using Range = std::array<double, 2>;
template <Range SearchBox::*member>
void def_range(py::class_<SearchBox>& box, const char* name, const char* doc) {
  box.def_property(
      name, [](const SearchBox& b) { return py::make_tuple((b.*member)[0], (b.*member)[1]); },
      [](SearchBox& b, const Range& range) { b.*member = range; }, doc);
}

void bind_rig(py::module_& m) {
  py::class_<CameraIntrinsics>(m, "CameraIntrinsics", "a calibrated pinhole camera with OpenCV's distortion model")
      .def(py::init<>())
      .def_readwrite("width_px", &CameraIntrinsics::width_px, "image width, px (0: not in the calibration)")
      .def_readwrite("height_px", &CameraIntrinsics::height_px, "image height, px")
      .def_readwrite("fx_px", &CameraIntrinsics::fx_px, "focal length along x, px")
      .def_readwrite("fy_px", &CameraIntrinsics::fy_px, "focal length along y, px")
      .def_readwrite("cx_px", &CameraIntrinsics::cx_px, "principal point x, px")
      .def_readwrite("cy_px", &CameraIntrinsics::cy_px, "principal point y, px")
      .def_property(
          "distortion", [](const CameraIntrinsics& c) { return tuple_of(c.distortion); },
          [](CameraIntrinsics& c, const std::vector<double>& d) { c.distortion = d; },
          "OpenCV order k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tau_x tau_y]]]]: 0, 4, 5, 8, 12 or 14 values");

  py::class_<StereoRig>(m, "StereoRig", "two cameras fixed on the vehicle; the left camera is the frame `cam`")
      .def(py::init<>())
      .def_readwrite("left", &StereoRig::left, "the left camera (the reference frame cam)")
      .def_readwrite("right", &StereoRig::right, "the right camera")
      .def_readwrite("T_right_left", &StereoRig::T_right_left,
                     "left camera frame into the right one (OpenCV stereoCalibrate's R, T; mm)")
      .def_readwrite("T_H_cam", &StereoRig::T_H_cam,
                     "left camera frame into the vehicle frame H (x forward, y starboard, z down; mm)");
}

void bind_marker(py::module_& m) {
  py::class_<HueClass>(m, "HueClass", "the pixels of one sphere colour, in OpenCV's HSV definition")
      .def_readonly("name", &HueClass::name)
      .def_readonly("hue_lo_deg", &HueClass::hue_lo_deg, "degrees 0..360; lo > hi wraps through 0 (red)")
      .def_readonly("hue_hi_deg", &HueClass::hue_hi_deg, "degrees 0..360")
      .def_readonly("sat_min", &HueClass::sat_min, "0..1")
      .def_readonly("val_min", &HueClass::val_min, "0..1");
  py::class_<Sphere>(m, "Sphere", "one coloured sphere of the marker")
      .def_readonly("color", &Sphere::color, "the name of its HueClass")
      .def_readonly("diameter_mm", &Sphere::diameter_mm, "mm")
      .def_readonly("center_marker_mm", &Sphere::center_marker_mm, "its centre in the marker frame, numpy (3,), mm");
  py::class_<Marker>(m, "Marker", "the passive marker: coloured spheres at known positions (load_marker)")
      .def_readonly("name", &Marker::name)
      .def_property_readonly("spheres", [](const Marker& marker) { return tuple_of(marker.spheres); })
      .def_property_readonly("classes", [](const Marker& marker) { return tuple_of(marker.classes); },
                             "every hue class a sphere names");
}

void bind_config(py::module_& m) {
  py::class_<SearchBox> box(m, "SearchBox", "the search volume of the pose, in the left camera frame cam");
  box.def(py::init<>());
  def_range<&SearchBox::x_mm>(box, "x_mm", "(lo, hi) of the marker's x, mm");
  def_range<&SearchBox::y_mm>(box, "y_mm", "(lo, hi) of the marker's y, mm");
  def_range<&SearchBox::z_mm>(box, "z_mm", "(lo, hi) of the marker's z (distance along the optical axis), mm");
  box.def_readwrite("e_max", &SearchBox::e_max, "bound of each quaternion vector component, (0, 1/sqrt(3)]");

  py::class_<GaParams>(m, "GaParams", "the RM-GA (docs/config.md, ga.*)")
      .def(py::init<>())
      .def_readwrite("search", &GaParams::search, "islands | wide")
      .def_readwrite("population", &GaParams::population, "genes per island")
      .def_readwrite("generations_per_frame", &GaParams::generations_per_frame, "0: auto (fits frame_budget_ms)")
      .def_readwrite("selection_rate", &GaParams::selection_rate, "elite fraction, (0, 1)")
      .def_readwrite("mutation_rate", &GaParams::mutation_rate, "per bit")
      .def_readwrite("bits", &GaParams::bits, "bits per gene field")
      .def_readwrite("seed", &GaParams::seed, "the GA's random seed: the same seed, the same poses")
      .def_readwrite("frame_budget_ms", &GaParams::frame_budget_ms, "evolution time per frame for auto, ms")
      .def_readwrite("reseed_fraction", &GaParams::reseed_fraction, "share redrawn while the marker is lost")
      .def_readwrite("islands", &GaParams::islands, "independent populations; 1: the papers' GA")
      .def_readwrite("pivot_rate", &GaParams::pivot_rate)
      .def_readwrite("pivot_max_deg", &GaParams::pivot_max_deg, "degrees")
      .def_readwrite("island_restart_frames", &GaParams::island_restart_frames)
      .def_readwrite("leader_restart_frames", &GaParams::leader_restart_frames)
      .def_readwrite("leader_generations", &GaParams::leader_generations)
      .def_readwrite("polish_rounds", &GaParams::polish_rounds)
      .def_readwrite("coarse_level", &GaParams::coarse_level, "wide on a CPU: generations at 1/this resolution")
      .def_readwrite("fine_genes", &GaParams::fine_genes, "wide, coarse_level > 1: best genes rescored in full");
  py::class_<FitnessParams>(m, "FitnessParams", "fitness.*")
      .def(py::init<>())
      .def_readwrite("detect_threshold", &FitnessParams::detect_threshold, "a frame is detected at this fitness, 0..1")
      .def_readwrite("ring_scale", &FitnessParams::ring_scale, "negative ring's outer radius / projected radius")
      .def_readwrite("definition", &FitnessParams::definition, "dualeye or papers (paper 003's eqs 1-3)")
      .def_readwrite("papers_reference_mm", &FitnessParams::papers_reference_mm,
                     "papers: the distance whose head-on sphere area normalises, mm");
  py::class_<AdaptationParams>(m, "AdaptationParams", "adaptation.* (lighting adaptation); docs/config.md has the rest")
      .def(py::init<>())
      .def_readwrite("enabled", &AdaptationParams::enabled);
  py::class_<RefineParams>(m, "RefineParams", "refine.* (sub-pixel refinement, occlusion hold)")
      .def(py::init<>())
      .def_readwrite("enabled", &RefineParams::enabled)
      .def_readwrite("max_iterations", &RefineParams::max_iterations)
      .def_readwrite("pixel_encoding", &RefineParams::pixel_encoding, "linear or srgb: the frames' transfer function");
  py::class_<FilterParams>(m, "FilterParams", "filter.* (temporal filter of T_cam_marker_filtered)")
      .def(py::init<>())
      .def_readwrite("enabled", &FilterParams::enabled)
      .def_readwrite("alpha", &FilterParams::alpha, "position gain, (0, 1]")
      .def_readwrite("beta", &FilterParams::beta, "velocity gain, (0, 2)");

  py::class_<TrackerConfig>(m, "TrackerConfig", R"doc(
The tracker's parameters, the in-memory form of the config YAML (docs/config.md). Nested groups are edited in
place: config.ga.population = 40. Tracker() checks them (ValueError naming the key).)doc")
      .def(py::init<>())
      .def_readwrite("search", &TrackerConfig::search)
      .def_readwrite("ga", &TrackerConfig::ga)
      .def_readwrite("fitness", &TrackerConfig::fitness)
      .def_readwrite("adaptation", &TrackerConfig::adaptation)
      .def_readwrite("refine", &TrackerConfig::refine)
      .def_readwrite("filter", &TrackerConfig::filter)
      .def_readwrite("backend", &TrackerConfig::backend, "auto | cpu | reference | simd | vulkan")
      .def_readwrite("device", &TrackerConfig::device, "Vulkan device index or part of its name; empty: the first GPU")
      .def_readwrite("cpu_threads", &TrackerConfig::cpu_threads,
                     "threads for simd's large populations and the frame's stages; 0: one per hardware thread")
      .def("validate", [](const TrackerConfig& config) { validate(config); }, "ValueError naming a key out of range");
}

}  // namespace

void bind_types(py::module_& m) {
  bind_rig(m);
  bind_marker(m);
  bind_config(m);
}

}  // namespace dualeye::python
