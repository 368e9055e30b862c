// An out-of-tree user of the installed owcomm (tests/install), built once through the CMake
// config (CMakeLists.txt) and once through pkg-config: loads the installed humanoid URDF, stands
// it (zero joints, pelvis 0.92 m up: soles on the floor), feeds its kinematic CoM and a level,
// still IMU sample to an ow::ComModule for 500 ticks at 1 kHz and prints mass, CoM and DCM.
// Usage: my_controller ROBOT.urdf. Exit codes: 0 ok, 1 an error (said on stderr), 2 usage.
#include <cstdio>
#include <exception>

#include "ow/estimator/com_module.hpp"
#include "ow/estimator/kinematics/kinematics.hpp"

namespace {

constexpr double kPelvisHeight = 0.92;  // hip 0.08 + thigh 0.38 + shank 0.38 + ankle 0.08 (m)
constexpr int kTicks = 500;
constexpr double kPeriod = 1e-3;  // s

void print(const char* name, const Eigen::Vector3d& v) {
  std::printf("%s %.6f %.6f %.6f\n", name, v.x(), v.y(), v.z());
}

int run(const char* urdf) {
  const ow::RobotModel model = ow::loadUrdfFile(urdf);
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
  // >>> ow::robot: once the robot pipeline exists, run it here on the same model (encoders,
  // IMU, stance) and print its DCM too, so the installed ow::robot is exercised end to end.

  char status[256];
  std::printf("mass %.4f\n", model.total_mass);
  print("com", data.W_p_M);
  print("dcm", out.real->dcm);
  print("dcm_commanded", out.commanded->dcm);
  std::printf("status %s\n",
              ow::describe(out.real_status, status, static_cast<int>(sizeof(status))));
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
