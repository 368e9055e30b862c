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
/// floating-base robot); one revolute/continuous URDF joint per MJCF hinge; a body without joints
/// hangs on a fixed joint `<body>_fixed`. Every URDF link of a body is in that body's frame, so
/// its inertial, its sites and its children are where MuJoCo puts them.
///
/// Hinges follow mj_kinematics: the k hinges of a body act in order, each rotating the body frame
/// about its anchor (jnt_pos, in the body frame as already rotated by the hinges before it) along
/// jnt_axis. Hinge i becomes URDF joint i with its origin on its anchor: body_pos/body_quat times
/// jnt_pos for the first hinge, the step jnt_pos_i - jnt_pos_(i-1) for later ones. The child of
/// each hinge but the last is a massless link `<body>__<joint>` whose frame sits on the anchor. The
/// last hinge drives the body link itself when its anchor is the body origin (jnt_pos = 0, the
/// usual case: no extra link); otherwise it drives a massless `<body>__<joint>` too, and a fixed
/// joint `<body>_fixed` with origin -jnt_pos carries the body link back to the body frame.
///
/// Joint values: a URDF joint angle is MuJoCo's qpos of that hinge, as is, also for a hinge with
/// a nonzero reference (ref, qpos0): R(axis, -qpos0) is folded into its joint origin, since
/// MuJoCo rotates by qpos - qpos0. So joint sensors, qpos and URDF limits (jnt_range) share one
/// meaning; the URDF's zero pose is then the MJCF's qpos = 0 pose, not the pose the MJCF is drawn
/// in (qpos0).
///
/// Origins are written as xyz and rpy in the URDF Z-Y-X convention (R = Rz(yaw) Ry(pitch)
/// Rx(roll)); inertial origins and the diagonal inertia come from body_ipos/body_iquat/
/// body_inertia. Effort limits (joint torque, N m) are gear times the forcerange of the joint's
/// actuators, or gear times their ctrlrange for those without one (several actuators add up).
/// Numbers are printed with 17 significant digits so the kinematics agree with MuJoCo to rounding.
///
/// Throws MjcfToUrdfError for slide or ball joints, unlimited actuators, a missing or ambiguous
/// free-joint root, or name clashes between bodies, sites and generated links.
std::string mjcfToUrdf(const mjModel& m, const UrdfWriterOptions& options = {});

/// Loads the MJCF file `mjcf_path`, converts it (mjcfToUrdf) and writes `urdf_path` atomically
/// (temporary file in the same folder, then rename), so an interrupted run never leaves a
/// half-written URDF. Throws MjcfToUrdfError with the file name on any failure.
void convertMjcfFileToUrdf(const std::filesystem::path& mjcf_path,
                           const std::filesystem::path& urdf_path,
                           const UrdfWriterOptions& options = {});

}  // namespace ow::models
