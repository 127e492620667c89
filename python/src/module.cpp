// The compiled half of the Python package dualeye (python/dualeye/__init__.py re-exports it): the tracker, its
// loaders and the docking simulation, with dualeye's two kinds of user-facing failure as Python exceptions.
#include <pybind11/pybind11.h>

#include "dualeye/errors.hpp"
#include "dualeye/version.hpp"
#include "python/src/bindings.hpp"

PYBIND11_MODULE(_dualeye, m) {
  m.doc() = "dualeye: stereo model-based pose tracking of a coloured-sphere marker (docs/python.md)";
  m.attr("__version__") = dualeye::version();
  // The CLI's exit code 2 and 3, with the text it prints after "dualeye: ". pybind11 itself turns the engine's
  // std::invalid_argument (a bad parameter, named) into ValueError, as the CLI makes it exit code 2.
  pybind11::register_exception<dualeye::UsageError>(m, "UsageError", PyExc_ValueError);
  pybind11::register_exception<dualeye::InputError>(m, "InputError", PyExc_RuntimeError);
  dualeye::python::bind_pose(m);
  dualeye::python::bind_types(m);
  dualeye::python::bind_files(m);
  dualeye::python::bind_tracker(m);
  dualeye::python::bind_dock(m);
}
