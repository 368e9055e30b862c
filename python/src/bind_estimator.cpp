// The CoMM for Python: its settings, status, estimate, one estimator and the real + commanded
// module. Inputs are numpy arrays (4×4 pose, 6-D twist, the IMU as the 10-vector
// [f (3); w, x, y, z (4); ω (3)]); outputs are copies (a ComEstimate is a snapshot of one tick).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "ow/estimator/com_module.hpp"

namespace ow::python {
namespace {

using ImuVector = Eigen::Matrix<double, 10, 1>;

// the plain fields of ComEstimatorConfig, named as in C++ (com_estimator_config.hpp documents
// each): one list for the properties
#define OW_ESTIMATOR_FIELDS(X)                                                                    \
  X(nominal_period)                                                                               \
  X(max_period)                                                                                   \
  X(reset_timeout)                                                                                \
  X(accel_noise_density) X(accel_bias_random_walk) X(gyro_noise_density) X(gyro_bias_random_walk) \
      X(unmodeled_accel_density) X(unmodeled_accel_relative_density) X(initial_accel_bias_stddev) \
          X(initial_gyro_bias_stddev) X(kinematic_position_stddev) X(kinematic_velocity_stddev)   \
              X(kinematic_orientation_stddev) X(imu_orientation_stddev) X(M_p_I)                  \
                  X(lever_arm_terms) X(relative_motion_cutoff_hz) X(accel_input_cutoff_hz)        \
                      X(angular_accel_cutoff_hz) X(use_imu) X(kinematics_only_accel_density)      \
                          X(imu_hold_time) X(imu_dropout_accel_density) X(dcm_height_mode)        \
                              X(nominal_com_height) X(support_height) X(gravity)                  \
                                  X(accel_full_scale) X(gyro_full_scale) X(min_period)            \
                                      X(max_com_distance) X(max_com_speed) X(max_lever_arm)       \
                                          X(gate_probability) X(gate_downweight_factor)           \
                                              X(max_consecutive_rejections)                       \
                                                  X(quaternion_norm_tolerance)                    \
                                                      X(rotation_orthonormality_tolerance)        \
                                                          X(dcm_height_tolerance)

Eigen::Vector4d wxyz(const Quaternion& q) {
  return q.wxyz();
}
Quaternion quaternionOf(const Eigen::Vector4d& v) {
  return {v[0], v[1], v[2], v[3]};
}

void bindConfig(py::module_& m) {
  py::enum_<DcmHeightMode>(m, "DcmHeightMode")
      .value("nominal", DcmHeightMode::kNominal)
      .value("filtered_height", DcmHeightMode::kFilteredHeight);
  py::class_<ComEstimatorConfig> c(m, "ComEstimatorConfig",
                                   "Settings of one CoM estimator (com_estimator_config.hpp)");
  c.def(py::init(&configFromKwargs<ComEstimatorConfig>));
#define OW_FIELD(f) c.def_readwrite(#f, &ComEstimatorConfig::f);
  OW_ESTIMATOR_FIELDS(OW_FIELD)
#undef OW_FIELD
  c.def_property(
      "M_q_I", [](const ComEstimatorConfig& s) { return wxyz(s.M_q_I); },
      [](ComEstimatorConfig& s, const Eigen::Vector4d& q) { s.M_q_I = quaternionOf(q); },
      "IMU mounting rotation (w, x, y, z)");
  c.def("validate", &ComEstimatorConfig::validate,
        "the first invalid field as a sentence, empty when valid");
  py::class_<ComModuleConfig>(m, "ComModuleConfig")
      .def(py::init(&configFromKwargs<ComModuleConfig>))
      .def_readwrite("estimator", &ComModuleConfig::estimator)
      .def_readwrite("commanded_uses_imu", &ComModuleConfig::commanded_uses_imu);
}

void bindEstimate(py::module_& m) {
  py::class_<ComEstimate>(m, "ComEstimate", "One tick's CoMM output (W frame, SI units)")
      .def_readonly("stamp", &ComEstimate::stamp)
      .def_readonly("pose", &ComEstimate::pose, "[x, y, z, roll, pitch, yaw] of the CoM frame")
      .def_readonly("pose_covariance", &ComEstimate::pose_covariance)
      .def_property_readonly("orientation",
                             [](const ComEstimate& e) { return wxyz(e.orientation); })
      .def_readonly("twist", &ComEstimate::twist, "[ċ (3); ω (3)]")
      .def_readonly("twist_covariance", &ComEstimate::twist_covariance)
      .def_readonly("acceleration", &ComEstimate::acceleration)
      .def_readonly("dcm", &ComEstimate::dcm)
      .def_readonly("dcm_covariance", &ComEstimate::dcm_covariance)
      .def_readonly("dcm_velocity", &ComEstimate::dcm_velocity)
      .def_readonly("dcm_velocity_covariance", &ComEstimate::dcm_velocity_covariance)
      .def_readonly("dcm_time_constant", &ComEstimate::dcm_time_constant)
      .def_readonly("accel_bias", &ComEstimate::accel_bias)
      .def_readonly("gyro_bias", &ComEstimate::gyro_bias);
}

// the model (validated settings) lives with the estimator: one Python object owns both
struct PyComEstimator {
  explicit PyComEstimator(const ComEstimatorConfig& c) : model(c), estimator(model) {}
  ComEstimatorModel model;
  ComEstimator estimator;
};

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The leading size of `a` after checking its trailing shape is `shape` (a ValueError naming
/// `name` otherwise).
py::ssize_t rowsOf(const Rows& a, std::initializer_list<py::ssize_t> shape, const char* name) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size()) + 1;
  for (std::size_t i = 0; ok && i < shape.size(); ++i) {
    ok = a.shape(static_cast<py::ssize_t>(i) + 1) == shape.begin()[i];
  }
  if (!ok) {
    std::string want = "(N";
    for (const py::ssize_t s : shape) want += ", " + std::to_string(s);
    throw py::value_error(std::string(name) + ": expected an array of shape " + want + ")");
  }
  return a.shape(0);
}

/// A whole recording through the estimator, tick by tick, the GIL released: numpy arrays in
/// (stamps (N), W_T_M (N, 4, 4), W_v_M (N, 6), imu (N, 10)), a dict of arrays out, row k the
/// estimate after tick k (exactly what update() then .estimate give).
py::dict filterRecording(PyComEstimator& e, const Rows& stamps, const Rows& W_T_M,
                         const Rows& W_v_M, const Rows& imu) {
  const py::ssize_t n = rowsOf(stamps, {}, "stamps");
  if (rowsOf(W_T_M, {4, 4}, "W_T_M") != n || rowsOf(W_v_M, {6}, "W_v_M") != n ||
      rowsOf(imu, {10}, "imu") != n) {
    throw py::value_error("stamps, W_T_M, W_v_M, imu: expected the same number of rows");
  }
  py::array_t<double> pose({n, py::ssize_t{6}}), twist({n, py::ssize_t{6}}),
      dcm({n, py::ssize_t{3}}), dcm_velocity({n, py::ssize_t{3}}),
      dcm_covariance({n, py::ssize_t{3}, py::ssize_t{3}});
  py::array_t<std::uint32_t> status(n);
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < n; ++k) {
      const HomogeneousTransformation T =
          Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(W_T_M.data(k));
      const UpdateStatus st = e.estimator.update(
          stamps.data()[k], T, Eigen::Map<const CartesianVelocity>(W_v_M.data(k)),
          ImuSensor::fromVector(Eigen::Map<const ImuVector>(imu.data(k))));
      const ComEstimate& o = e.estimator.estimate();
      status.mutable_data()[k] = st.bits();
      std::copy_n(o.pose.data(), 6, pose.mutable_data(k));
      std::copy_n(o.twist.data(), 6, twist.mutable_data(k));
      std::copy_n(o.dcm.data(), 3, dcm.mutable_data(k));
      std::copy_n(o.dcm_velocity.data(), 3, dcm_velocity.mutable_data(k));
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(dcm_covariance.mutable_data(k)) =
          o.dcm_covariance;
    }
  }
  py::dict out;
  out["pose"] = pose;
  out["twist"] = twist;
  out["dcm"] = dcm;
  out["dcm_velocity"] = dcm_velocity;
  out["dcm_covariance"] = dcm_covariance;
  out["status"] = status;
  return out;
}

void bindComEstimator(py::module_& m) {
  py::class_<PyComEstimator>(m, "ComEstimator", "One CoM estimator (com_estimator.hpp)")
      .def(py::init<const ComEstimatorConfig&>(), py::arg("config") = ComEstimatorConfig{})
      .def(
          "update",
          [](PyComEstimator& e, double stamp, const HomogeneousTransformation& W_T_M,
             const CartesianVelocity& W_v_M, const ImuVector& imu) {
            return e.estimator.update(stamp, W_T_M, W_v_M, ImuSensor::fromVector(imu));
          },
          py::arg("stamp"), py::arg("W_T_M"), py::arg("W_v_M"), py::arg("imu"),
          "one tick: CoM pose (4×4), CoM twist (6), IMU [f; w, x, y, z; ω] (10) → UpdateStatus")
      .def_property_readonly("estimate",
                             [](const PyComEstimator& e) { return e.estimator.estimate(); })
      .def_property_readonly("initialized",
                             [](const PyComEstimator& e) { return e.estimator.initialized(); })
      .def("filter", &filterRecording, py::arg("stamps"), py::arg("W_T_M"), py::arg("W_v_M"),
           py::arg("imu"),
           "a recording, tick by tick (GIL released): stamps (N), W_T_M (N, 4, 4), W_v_M (N, 6), "
           "imu (N, 10) → dict of pose, twist, dcm, dcm_velocity, dcm_covariance, status (bits)")
      .def("clear", [](PyComEstimator& e) { e.estimator.clear(); })
      .def(
          "translate",
          [](PyComEstimator& e, const Eigen::Vector3d& W_d) { e.estimator.translate(W_d); },
          py::arg("W_d"), "moves the CoM estimate by W_d (m): the kinematics' frame moved");
}

/// One tick of the module, copied out (the C++ output points into the module).
struct ModuleTick {
  ComEstimate real, commanded;
  UpdateStatus real_status, commanded_status;
};

void bindComModule(py::module_& m) {
  py::class_<ModuleTick>(m, "ComModuleOutput")
      .def_readonly("real", &ModuleTick::real)
      .def_readonly("commanded", &ModuleTick::commanded)
      .def_readonly("real_status", &ModuleTick::real_status)
      .def_readonly("commanded_status", &ModuleTick::commanded_status);
  py::class_<ComModule>(m, "ComModule", "The real and the commanded robot's CoM estimators")
      .def(py::init<const ComModuleConfig&>(), py::arg("config") = ComModuleConfig{})
      .def(
          "update",
          [](ComModule& c, double stamp, const HomogeneousTransformation& W_T_M,
             const CartesianVelocity& W_v_M, const HomogeneousTransformation& W_T_Mc,
             const CartesianVelocity& W_v_Mc, const ImuVector& imu) {
            const ComModuleOutput o =
                c.update(stamp, W_T_M, W_v_M, W_T_Mc, W_v_Mc, ImuSensor::fromVector(imu));
            return ModuleTick{*o.real, *o.commanded, o.real_status, o.commanded_status};
          },
          py::arg("stamp"), py::arg("W_T_M"), py::arg("W_v_M"), py::arg("W_T_Mc"),
          py::arg("W_v_Mc"), py::arg("imu"))
      .def("clear", &ComModule::clear)
      .def("translate_real", &ComModule::translateReal, py::arg("W_d"),
           "moves the real robot's CoM estimate by W_d (m): its odometry's frame moved");
}

}  // namespace

void bindEstimator(py::module_& m) {
  bindFlags<UpdateFlag>(m, "UpdateFlag", &toString);
  bindStatus<UpdateStatus, UpdateFlag>(m, "UpdateStatus", &describe);
  bindConfig(m);
  bindEstimate(m);
  bindComEstimator(m);
  bindComModule(m);
}

}  // namespace ow::python
