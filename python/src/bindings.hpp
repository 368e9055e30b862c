// The pieces of the owcomm Python module (module.cpp calls each once) and what they share.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>

namespace ow::python {

namespace py = pybind11;

/// UpdateFlag, UpdateStatus, ComEstimatorConfig, ComEstimate, ComEstimator, ComModule.
void bindEstimator(py::module_& m);
/// RobotModel, load_urdf, Kinematics (CoM, its Jacobian, the CoM state).
void bindKinematics(py::module_& m);
/// RobotFlag, RobotStatus, the robot pipeline and its settings.
void bindRobot(py::module_& m);
/// The LIPM tools of ow::lipm.
void bindLipm(py::module_& m);
/// The harness: run a scenario, sweep it (the GIL released while simulating).
void bindHarness(py::module_& m);

/// An enum of every named bit of a flag table: `toString(Flag)` gives the names ("unknown" for a
/// bit that is no flag), so the Python names are the C++ status names.
template <typename Flag>
void bindFlags(py::module_& m, const char* name, const char* (*to_string)(Flag) noexcept) {
  py::enum_<Flag> e(m, name, py::arithmetic());
  for (int bit = 0; bit < 32; ++bit) {
    const auto f = static_cast<Flag>(std::uint32_t{1} << bit);
    const char* n = to_string(f);
    if (std::string(n) != "unknown") e.value(n, f);
  }
}

}  // namespace ow::python

namespace ow::python {

/// A status class (UpdateStatus, RobotStatus): its bits, its flags' names, accepted().
template <typename Status, typename Flag>
void bindStatus(py::module_& m, const char* name,
                const char* (*describe)(Status, char*, int) noexcept) {
  py::class_<Status>(m, name)
      .def(py::init<std::uint32_t>(), py::arg("bits") = 0)
      // lambdas, not &Status::bits: those are members of the base FlagSet, no Python class
      .def_property_readonly("bits", [](const Status& s) { return s.bits(); })
      .def(
          "has", [](const Status& s, Flag f) { return s.has(f); }, py::arg("flag"))
      .def("accepted", &Status::accepted, "the tick was processed (not rejected for its stamp)")
      .def_property_readonly("names",
                             [describe](const Status& s) {
                               char buf[1024];
                               return std::string(describe(s, buf, sizeof(buf)));
                             })
      .def("__int__", [](const Status& s) { return s.bits(); })
      .def("__eq__", [](const Status& a, const Status& b) { return a.bits() == b.bits(); })
      .def("__repr__", [describe, name](const Status& s) {
        char buf[1024];
        return std::string(name) + "(" + describe(s, buf, sizeof(buf)) + ")";
      });
}

/// A settings struct built from keyword arguments: every keyword sets the attribute of that name
/// (an unknown one is an AttributeError, as for any attribute of these classes).
template <typename Config>
Config configFromKwargs(const py::kwargs& kwargs) {
  py::object self = py::cast(Config{});
  for (const auto& [key, value] : kwargs) py::setattr(self, key, value);
  return self.cast<Config>();
}

}  // namespace ow::python
