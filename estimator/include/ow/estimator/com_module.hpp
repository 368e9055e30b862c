// The CoMM of the OpenWalker module description: one estimator for the real robot and one for the
// commanded robot, sharing one configuration (seed §1-2).
#pragma once

#include "ow/estimator/com_estimator.hpp"

namespace ow {

/// Settings of the module: one estimator configuration shared by both robots.
struct ComModuleConfig {
  /// shared estimator settings
  ComEstimatorConfig estimator;
  /// feed the IMU to the commanded robot's estimator too. Default false: the commanded robot is
  /// the controller's intention, the IMU measures the real one; its estimator then runs on the
  /// commanded kinematics with a constant-velocity model.
  bool commanded_uses_imu = false;
};

/// The seed's eight outputs: for each robot the filtered CoM pose (6) and velocity (6), the DCM
/// and its velocity (3 each), every one with its covariance.
struct ComModuleOutput {
  const ComEstimate* real = nullptr;       ///< real robot (measured joints + IMU)
  const ComEstimate* commanded = nullptr;  ///< commanded robot (commanded joints)
  UpdateStatus real_status;
  UpdateStatus commanded_status;
};

/// Holds the real and the commanded CoM estimator. update() is noexcept and allocates nothing.
class ComModule {
 public:
  /// Validates the configuration; throws std::invalid_argument naming the bad field otherwise.
  explicit ComModule(const ComModuleConfig& config);
  ComModule(const ComModule&) = delete;
  ComModule& operator=(const ComModule&) = delete;

  /// One tick with the seed's six inputs: real CoM pose W_T_M and velocity, commanded CoM pose
  /// W_T_Mc and velocity, and the IMU (the seed lists it once per robot; it is one sensor).
  ComModuleOutput update(double stamp, const HomogeneousTransformation& W_T_M,
                         const CartesianVelocity& W_v_M, const HomogeneousTransformation& W_T_Mc,
                         const CartesianVelocity& W_v_Mc, const ImuSensor& imu) noexcept;

  /// One tick with full inputs (lever arm, kinematic covariance) for each robot.
  ComModuleOutput update(const ComInput& real, const ComInput& commanded) noexcept;

  /// Forgets both estimators' state; the next valid tick re-initializes them.
  void clear() noexcept {
    real_.clear();
    commanded_.clear();
  }

  const ComEstimator& real() const noexcept { return real_; }
  const ComEstimator& commanded() const noexcept { return commanded_; }

  /// Moves the real robot's CoM estimate by W_d (m): its odometry's frame moved (ComEstimator::
  /// translate). The commanded robot's kinematics have no such correction.
  void translateReal(const Eigen::Vector3d& W_d) noexcept { real_.translate(W_d); }

 private:
  ComEstimatorModel real_model_;
  ComEstimatorModel commanded_model_;
  ComEstimator real_;
  ComEstimator commanded_;
};

}  // namespace ow
