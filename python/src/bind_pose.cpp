// Transform: T_a_b maps a point written in frame b into frame a, X_a = R X_b + t, t in mm (dualeye/pose.hpp).
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include "dualeye/pose.hpp"
#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace dualeye::python {
namespace {

using Wxyz = std::array<double, 4>;

Eigen::Quaterniond quaternion_of(const Wxyz& wxyz) {
  const Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  const double norm = q.norm();
  if (!std::isfinite(norm) || norm < 1e-9)
    throw py::value_error("rotation: must be a finite, non-zero quaternion (w, x, y, z)");
  return canonical(q);
}

Wxyz wxyz_of(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace

void bind_pose(py::module_& m) {
  py::class_<Transform>(m, "Transform", R"doc(
A rigid transform named by its frames: T_a_b maps a point written in frame b into frame a,
X_a = R X_b + t. Translations are in millimetres. Frames: cam (the left camera: x right, y down, z along the
optical axis), marker (the marker's own), H (the vehicle: x forward, y starboard, z down).)doc")
      .def(py::init([](const Wxyz& rotation, const Eigen::Vector3d& translation_mm) {
             return Transform{quaternion_of(rotation), translation_mm};
           }),
           py::arg("rotation") = Wxyz{1, 0, 0, 0}, py::arg("translation_mm") = Eigen::Vector3d::Zero().eval(),
           "rotation: a unit quaternion (w, x, y, z), normalised and kept with w >= 0; translation_mm: (3,), mm")
      .def_property(
          "rotation", [](const Transform& T) { return py::tuple(py::cast(wxyz_of(T.rotation))); },
          [](Transform& T, const Wxyz& rotation) { T.rotation = quaternion_of(rotation); },
          "the rotation R as a unit quaternion (w, x, y, z), Hamilton convention, w >= 0")
      .def_readwrite("translation_mm", &Transform::translation_mm,
                     "the translation t, numpy (3,), mm: the origin of frame b written in frame a")
      .def("rotation_matrix", &Transform::rotation_matrix, "R, numpy (3, 3)")
      .def(
          "matrix",
          [](const Transform& T) {
            Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
            M.topLeftCorner<3, 3>() = T.rotation_matrix();
            M.topRightCorner<3, 1>() = T.translation_mm;
            return M;
          },
          "the homogeneous 4x4 matrix [[R, t], [0, 1]], numpy, t in mm")
      .def("inverse", &Transform::inverse, "T_b_a from T_a_b")
      .def("apply", &Transform::apply, py::arg("X_b_mm"), "X_a = R X_b + t: a point (3,) of frame b, mm, in frame a")
      .def(py::self * py::self, "T_a_c = T_a_b * T_b_c")
      .def("__repr__", [](const Transform& T) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "Transform(rotation=(%.6f, %.6f, %.6f, %.6f), translation_mm=(%.3f, %.3f, %.3f))", T.rotation.w(),
                      T.rotation.x(), T.rotation.y(), T.rotation.z(), T.translation_mm.x(), T.translation_mm.y(),
                      T.translation_mm.z());
        return std::string(text);
      });
}

}  // namespace dualeye::python
