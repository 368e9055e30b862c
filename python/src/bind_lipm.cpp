// The LIPM tools for Python (ow::lipm, docs/lipm.md): capture point, DCM motion, push jumps,
// recoverable impulse, N-step capture regions. Horizontal vectors are 2-D numpy arrays in W.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ow/scenarios/lipm.hpp"

namespace ow::python {
namespace {

using V2 = Eigen::Vector2d;

void bindModels(py::module_& lipm) {
  py::class_<lipm::Lipm>(lipm, "Lipm", "Constant-height point-mass pendulum")
      .def(py::init([](double mass, double height, double gravity) {
             return lipm::Lipm{mass, height, gravity};
           }),
           py::arg("mass") = 1.0, py::arg("height") = 1.0, py::arg("gravity") = 9.81)
      .def_readwrite("mass", &lipm::Lipm::mass)
      .def_readwrite("height", &lipm::Lipm::height)
      .def_readwrite("gravity", &lipm::Lipm::gravity)
      .def_property_readonly("omega", &lipm::Lipm::omega)
      .def_property_readonly("dcm_time_constant", &lipm::Lipm::dcmTimeConstant);
  py::class_<lipm::ConvexPolygon>(lipm, "ConvexPolygon", "Support polygon (counter-clockwise)")
      .def(py::init<std::vector<V2>>(), py::arg("vertices"))
      .def_static("rectangle", &lipm::ConvexPolygon::rectangle, py::arg("x_min"), py::arg("x_max"),
                  py::arg("y_min"), py::arg("y_max"))
      .def("contains", &lipm::ConvexPolygon::contains, py::arg("point"), py::arg("tolerance") = 0.0)
      .def("margin", &lipm::ConvexPolygon::margin, py::arg("point"))
      .def("distance_along", &lipm::ConvexPolygon::distanceAlong, py::arg("point"),
           py::arg("direction"))
      .def_property_readonly("vertices", &lipm::ConvexPolygon::vertices);
  py::class_<lipm::SteppingLimits>(lipm, "SteppingLimits", "Koolen et al. 2012 stepping limits")
      .def(py::init([](double step_time, double max_step_length, double cop_radius) {
             const lipm::SteppingLimits s{step_time, max_step_length, cop_radius};
             s.validate();
             return s;
           }),
           py::arg("step_time") = 0.3, py::arg("max_step_length") = 0.4,
           py::arg("cop_radius") = 0.0)
      .def_readwrite("step_time", &lipm::SteppingLimits::step_time)
      .def_readwrite("max_step_length", &lipm::SteppingLimits::max_step_length)
      .def_readwrite("cop_radius", &lipm::SteppingLimits::cop_radius);
}

void bindFunctions(py::module_& lipm) {
  lipm.def("capture_point", py::overload_cast<const V2&, const V2&, double>(&lipm::capturePoint),
           py::arg("com"), py::arg("com_velocity"), py::arg("omega"), "ξ = x + ẋ/ω (L2)");
  lipm.def("dcm_at", &lipm::dcmAt, py::arg("t"), py::arg("dcm0"), py::arg("cop"), py::arg("omega"),
           "ξ(t) = p + (ξ₀ − p) e^{ωt} (L4)");
  lipm.def("dcm_rate", &lipm::dcmRate, py::arg("dcm"), py::arg("cop"), py::arg("omega"));
  lipm.def("push_velocity_jump", &lipm::pushVelocityJump, py::arg("impulse"), py::arg("mass"));
  lipm.def("push_dcm_jump_impulse", &lipm::pushDcmJumpImpulse, py::arg("impulse"), py::arg("mass"),
           py::arg("omega"), "Δξ = J/(m ω) (L5)");
  lipm.def("push_dcm_jump_finite", &lipm::pushDcmJumpFinite, py::arg("force"), py::arg("duration"),
           py::arg("mass"), py::arg("omega"), "Δξ(T) = F/(m ω²)(e^{ωT} − 1) (L7)");
  lipm.def("finite_push_factor", &lipm::finitePushFactor, py::arg("omega_duration"));
  lipm.def("recoverable_impulse",
           py::overload_cast<double, double, double, double>(&lipm::recoverableImpulse),
           py::arg("dcm_margin"), py::arg("mass"), py::arg("omega"), py::arg("duration") = 0.0,
           "largest impulse along a line the ankle strategy recovers (L8, L9)");
  lipm.def(
      "recoverable_impulse_in",
      py::overload_cast<const lipm::ConvexPolygon&, const V2&, const V2&, double, double, double>(
          &lipm::recoverableImpulse),
      py::arg("support"), py::arg("dcm0"), py::arg("direction"), py::arg("mass"), py::arg("omega"),
      py::arg("duration") = 0.0,
      "largest impulse along a unit direction from dcm0 in a polygon (L10); None if outside");
  lipm.def("capture_region_radius", &lipm::captureRegionRadius, py::arg("steps"), py::arg("limits"),
           py::arg("omega"), "d_N (L11)");
  lipm.def("capture_region_radius_limit", &lipm::captureRegionRadiusLimit, py::arg("limits"),
           py::arg("omega"), "d_∞ (L12)");
  lipm.def("steps_to_capture", &lipm::stepsToCapture, py::arg("icp_minus_foot"), py::arg("limits"),
           py::arg("omega"), py::arg("max_steps"),
           "fewest steps that capture the ICP offset; None beyond max_steps");
}

}  // namespace

void bindLipm(py::module_& m) {
  py::module_ lipm = m.def_submodule("lipm", "Linear inverted pendulum tools (docs/lipm.md)");
  bindModels(lipm);
  bindFunctions(lipm);
}

}  // namespace ow::python
