// What a user hands the tracker, read by the code the `dualeye` binary runs (dualeye/files.hpp): the same checks,
// and a bad file raises UsageError with the text the CLI prints. read_image decodes a frame as `track` does.
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dualeye/errors.hpp"
#include "dualeye/files.hpp"
#include "host/io/image_file.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace dualeye::python {
namespace {

// The decoded image itself, kept alive by the array that views it.
py::array_t<std::uint8_t> read_image(const std::string& path) {
  ImageFile file = read_image_file(path);
  if (!file.problem.empty()) throw InputError(path + ": " + file.problem);
  auto* image = new cv::Mat(std::move(file.image));
  const py::capsule owner(image, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array_t<std::uint8_t>({image->rows, image->cols, 3},
                                   {static_cast<py::ssize_t>(image->step[0]), py::ssize_t{3}, py::ssize_t{1}},
                                   image->data, owner);
}

}  // namespace

void bind_files(py::module_& m) {
  m.def("load_calibration", &load_calibration, py::arg("paths"), R"doc(
The stereo calibration -> StereoRig: one OpenCV FileStorage file (YAML, XML or JSON: M1 D1 M2 D2 R T, T in mm),
two joined by a comma (intrinsics.yml,extrinsics.yml), or a pair of ROS camera_info files
(left.yaml,right.yaml). Image sizes are 0 when the file has none (check_image_size fills them); T_H_cam is the
default mounting. UsageError naming the file and key.)doc");
  m.def("check_image_size", &check_image_size, py::arg("rig"), py::arg("calib_paths"), py::arg("width_px"),
        py::arg("height_px"), R"doc(
Sets rig's image size (in place) from the frames' when the calibration gave none; UsageError naming calib_paths
when the calibration's size differs.)doc");
  m.def("load_marker", &load_marker, py::arg("path"), R"doc(
The marker YAML (name, spheres: color, diameter_mm, center_mm; optional colors) -> Marker. UsageError naming
the file and key, e.g. "marker.yml: spheres[1].diameter_mm: must be > 0".)doc");

  py::class_<TrackerConfigFile>(m, "TrackerConfigFile", "a tracker config file: its config and rig.T_H_cam")
      .def_readonly("config", &TrackerConfigFile::config, "TrackerConfig: the file's keys over the defaults")
      .def_readonly("T_H_cam", &TrackerConfigFile::T_H_cam,
                    "the file's rig.T_H_cam (left camera frame into vehicle frame H, mm), or None");
  m.def("load_tracker_config", &load_tracker_config, py::arg("path"), R"doc(
The tracker config YAML over the defaults -> TrackerConfigFile (.config, .T_H_cam). Every key optional, an
unknown key an error (UsageError naming it); docs/config.md lists them.)doc");

  py::class_<TrackerSetup>(m, "TrackerSetup", "rig, marker and config, ready for Tracker(*setup)")
      .def_readonly("rig", &TrackerSetup::rig)
      .def_readonly("marker", &TrackerSetup::marker)
      .def_readonly("config", &TrackerSetup::config)
      .def("__iter__", [](const TrackerSetup& s) { return py::iter(py::make_tuple(s.rig, s.marker, s.config)); });
  m.def("load_tracker_setup", &load_tracker_setup, py::arg("calib"), py::arg("marker"), py::arg("config") = "",
        R"doc(
The three files at once -> TrackerSetup (rig, marker, config), the config's rig.T_H_cam applied to the rig;
config "": the default config. Tracker(*dualeye.load_tracker_setup(...)) makes the tracker.)doc");

  m.def("read_image", &read_image, py::arg("path"), R"doc(
An image file as `dualeye track` reads a sequence's frame -> numpy uint8 (height, width, 3), BGR (OpenCV's
order; cv2.imread gives the same). PNG, JPEG, BMP, TIFF or PNM, up to 8192 x 8192 pixels; InputError naming
the file otherwise. For programs without cv2.)doc");
}

}  // namespace dualeye::python
