// A small biped for the robot-side tests, inline (MuJoCo test-fixture style): a pelvis with an IMU
// link, two legs of hip pitch, knee, ankle pitch and ankle roll, and the pipeline's description of
// its feet. With q = 0 the legs hang straight: feet 0.9 m below the pelvis, soles 0.08 m lower.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "ow/robot/robot_pipeline.hpp"

namespace ow::test {

inline std::string bipedLeg(const std::string& side, double y) {
  const std::string s = side + "_";
  return R"(
  <link name=")" +
         s + R"(thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="4"/>
    <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial></link>
  <link name=")" +
         s + R"(shin"><inertial><origin xyz="0 0 -0.2"/><mass value="3"/>
    <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.01"/></inertial></link>
  <link name=")" +
         s + R"(ankle"><inertial><mass value="0.2"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name=")" +
         s + R"(foot"><inertial><origin xyz="0.02 0 -0.05"/><mass value="1"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name=")" +
         s + R"(hip_pitch" type="revolute"><parent link="pelvis"/><child link=")" + s + R"(thigh"/>
    <origin xyz="0 )" +
         std::to_string(y) + R"( -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="200" velocity="10"/></joint>
  <joint name=")" +
         s + R"(knee" type="revolute"><parent link=")" + s + R"(thigh"/><child link=")" + s +
         R"(shin"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.5" effort="200" velocity="10"/></joint>
  <joint name=")" +
         s + R"(ankle_pitch" type="revolute"><parent link=")" + s + R"(shin"/><child link=")" + s +
         R"(ankle"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>
  <joint name=")" +
         s + R"(ankle_roll" type="revolute"><parent link=")" + s + R"(ankle"/><child link=")" + s +
         R"(foot"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>)";
}

inline std::string bipedUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="biped">
  <link name="pelvis"><inertial><origin xyz="0 0 0.15"/><mass value="20"/>
    <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.3"/></inertial></link>
  <link name="imu"/>
  <joint name="imu_mount" type="fixed"><parent link="pelvis"/><child link="imu"/>
    <origin xyz="-0.05 0 0.02"/></joint>)" +
         bipedLeg("l", 0.1) + bipedLeg("r", -0.1) + "\n</robot>\n";
}

/// The biped's model, loaded once.
inline std::shared_ptr<const RobotModel> bipedModel() {
  static const auto model =
      std::make_shared<const RobotModel>(loadUrdfString(bipedUrdf(), "biped"));
  return model;
}

/// The joint order a driver might use (not the URDF's).
inline std::vector<std::string> bipedJoints() {
  return {"r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll",
          "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"};
}

/// Feet: the sole 0.2 × 0.1 m, 0.08 m below the ankle, its centre 2 cm ahead; the F/T sensor
/// 4 cm below the ankle.
inline RobotDescription bipedDescription() {
  RobotDescription d;
  for (int i = 0; i < 2; ++i) {
    FootDescription& f = d.feet[static_cast<std::size_t>(i)];
    f.link = i == 0 ? "l_foot" : "r_foot";
    f.x_min = -0.08;
    f.x_max = 0.12;
    f.y_min = -0.05;
    f.y_max = 0.05;
    f.z = -0.08;
    f.F_p_S = Eigen::Vector3d(0.0, 0.0, -0.04);
  }
  d.imu_link = "imu";
  d.wrench_range << 500.0, 500.0, 1500.0, 40.0, 40.0, 40.0;
  return d;
}

/// Total mass of the biped (kg).
inline double bipedMass() {
  return bipedModel()->total_mass;
}

/// The ankle wrench of a foot at rest carrying `load` (N) at the CoP (x, y) of its sensor frame S,
/// the sensor 0.04 m above the sole: the leg's wrench on the foot, f = (0, 0, −load),
/// τ = (p − s) × f.
inline Wrench ankleWrench(double load, double x = 0.0, double y = 0.0) {
  const Eigen::Vector3d f(0.0, 0.0, -load), p(x, y, -0.04);
  Wrench w;
  w << f, p.cross(f);
  return w;
}

}  // namespace ow::test
