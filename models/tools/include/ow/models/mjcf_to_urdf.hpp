// Conversion of a compiled MuJoCo model (MJCF) into a URDF of the same robot.
//
// The URDF carries kinematics and inertia only (no visual or collision geometry): the robot-side
// software (forward kinematics, CoM) needs nothing else, and the MJCF stays the single source of
// truth for the simulated world. Every MJCF site becomes a massless URDF link on a fixed joint so
// the robot side finds the IMU, force/torque and sole frames by the same names.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace ow::models {

/// Raised when the MJCF cannot be loaded or uses something a URDF cannot express; what() names
/// the file (where known), the offending element and what was expected.
class MjcfToUrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Settings of the conversion that the MJCF does not carry.
struct UrdfWriterOptions {
  /// `<robot name>`; empty means "use the MJCF model name".
  std::string robot_name;
  /// joint velocity limit written into every `<limit velocity>` (rad/s); MJCF has none.
  double velocity_limit = 10.0;
  /// export every site as a massless link on a fixed joint (frame for IMU, F/T, soles).
  bool export_sites = true;
};

/// Returns the URDF text of the robot rooted at the single free-joint body of `m`.
///
/// Mapping: root link = free-joint body (the free joint itself is not written, the URDF is a
/// floating-base robot); one revolute/continuous URDF joint per MJCF hinge; a body with k > 1
/// hinges gets k - 1 massless intermediate links named `<body>__<joint>` joined by zero-offset
/// joints; a body without joints hangs on a fixed joint `<body>_fixed`. Joint origins come from
/// body_pos/body_quat (rpy in the URDF Z-Y-X convention, R = Rz(yaw) Ry(pitch) Rx(roll)); inertial
/// origins and the diagonal inertia from body_ipos/body_iquat/body_inertia. Effort limits (joint
/// torque, N m) are gear times the forcerange of the joint's actuators, or gear times their
/// ctrlrange for those without one (several actuators add up). Numbers are printed with 17
/// significant digits so the kinematics agree with MuJoCo to rounding.
///
/// Throws MjcfToUrdfError for slide or ball joints, hinges off the body origin (jnt_pos != 0),
/// hinges with a nonzero reference (qpos0), unlimited actuators, a missing or ambiguous free-joint
/// root, or name clashes between bodies, sites and generated links.
std::string mjcfToUrdf(const mjModel& m, const UrdfWriterOptions& options = {});

/// Loads the MJCF file `mjcf_path`, converts it (mjcfToUrdf) and writes `urdf_path` atomically
/// (temporary file in the same folder, then rename), so an interrupted run never leaves a
/// half-written URDF. Throws MjcfToUrdfError with the file name on any failure.
void convertMjcfFileToUrdf(const std::filesystem::path& mjcf_path,
                           const std::filesystem::path& urdf_path,
                           const UrdfWriterOptions& options = {});

}  // namespace ow::models
