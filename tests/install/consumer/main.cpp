// An out-of-tree user of the installed owcomm (tests/install), built once through the CMake
// config (CMakeLists.txt) and once through pkg-config: loads the installed humanoid URDF, stands
// it (zero joints, pelvis 0.92 m up: soles on the floor), feeds its kinematic CoM and a level,
// still IMU sample to an ow::ComModule for 500 ticks at 1 kHz and prints mass, CoM and DCM; then
// runs the robot-side pipeline (ow::robot) on the same robot — joints, IMU, both ankle wrenches —
// and prints its CoM and DCM (its world frame: soles on the floor, origin midway between the
// soles' centres, 2 cm ahead of the ankles).
// Usage: my_controller ROBOT.urdf. Exit codes: 0 ok, 1 an error (said on stderr), 2 usage.
#include <cstdio>
#include <exception>

#include <memory>

#include "ow/estimator/com_module.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"
#include "ow/robot/robot_pipeline.hpp"

namespace {

constexpr double kPelvisHeight = 0.92;  // hip 0.08 + thigh 0.38 + shank 0.38 + ankle 0.08 (m)
constexpr int kTicks = 500;
constexpr double kPeriod = 1e-3;  // s

void print(const char* name, const Eigen::Vector3d& v) {
  std::printf("%s %.9f %.9f %.9f\n", name, v.x(), v.y(), v.z());
}

/// The robot side on the standing humanoid: every joint at zero, a still IMU, each foot carrying
/// half the weight at its sole's centre; prints the last tick's kinematic CoM, DCM and status.
void runPipeline(const std::shared_ptr<const ow::RobotModel>& model) {
  ow::RobotPipelineConfig config;
  config.comm.estimator.nominal_com_height = 0.87;
  // the defaults of RobotDescription are this humanoid's feet, soles, F/T sensors and IMU link
  const ow::RobotPipelineModel robot(model, ow::RobotDescription{}, model->jointNames(), config);
  ow::RobotPipeline pipeline(robot);
  ow::RobotInput in = robot.makeInput();  // sized once: joints zero, IMU still and level
  const double load = 0.5 * model->total_mass * 9.81;
  for (ow::Wrench& w : in.ankle_wrench) {
    // the leg's wrench on the foot, measured 4 cm above the sole, the CoP 2 cm ahead of it
    w << 0.0, 0.0, -load, 0.0, 0.02 * load, 0.0;
  }
  for (int k = 1; k <= kTicks; ++k) {
    in.stamp = k * kPeriod;
    pipeline.update(in);  // noexcept, no allocation
  }
  // the output's CoMM estimates live in the pipeline: read them while it does
  const ow::RobotOutput& out = pipeline.output();
  char status[256];
  print("robot_com", out.W_T_M.topRightCorner<3, 1>());
  print("robot_dcm", out.real->dcm);
  std::printf("robot_status %s\n",
              ow::describe(out.status, status, static_cast<int>(sizeof(status))));
}

int run(const char* urdf) {
  const auto shared = std::make_shared<const ow::RobotModel>(ow::loadUrdfFile(urdf));
  const ow::RobotModel& model = *shared;
  ow::KinematicsData data(model);
  ow::HomogeneousTransformation W_T_B = ow::HomogeneousTransformation::Identity();
  W_T_B(2, 3) = kPelvisHeight;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  ow::computeComState(model, data, W_T_B, ow::CartesianVelocity::Zero(), q, q);

  ow::ComModule comm{ow::ComModuleConfig{}};
  ow::ImuSensor imu;  // level and still: the accelerometer measures −g, the gyro nothing
  imu.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  ow::ComModuleOutput out;
  for (int k = 1; k <= kTicks; ++k) {
    out = comm.update(k * kPeriod, data.W_T_M, data.W_twist_M, data.W_T_M, data.W_twist_M, imu);
  }

  char status[256];
  std::printf("mass %.4f\n", model.total_mass);
  print("com", data.W_p_M);
  print("dcm", out.real->dcm);
  print("dcm_commanded", out.commanded->dcm);
  std::printf("status %s\n",
              ow::describe(out.real_status, status, static_cast<int>(sizeof(status))));
  runPipeline(shared);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ROBOT.urdf\n", argv[0]);
    return 2;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "my_controller: %s\n", e.what());
    return 1;
  }
}
