// What the harness needs to know about a robot besides its model file: which bodies, geoms,
// sites, sensors and joints play which part. Every name the harness looks up in the MJCF comes
// from here; the defaults are the project humanoid's (models/owcomm_humanoid.xml). A robot
// description file (robots/*.yaml, ow::scenarios::RobotDescriptionFile) fills one of these.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ow::sim {

/// One foot: its body, the box geom that is its sole, and its ankle force/torque mounting. A
/// robot description leaves a geom, site or sensor name empty to have the harness add it to the
/// model (ow::scenarios::compileRobot); the harness itself sees every name filled.
struct FootSpec {
  /// MJCF body of the foot (its frame is the ankle the controller pivots about)
  std::string body;
  /// box geom on that body whose bottom face is the sole (the only geom touching the floor)
  std::string sole_geom;
  /// site on that body where the ankle F/T sensor measures (axes aligned with the foot)
  std::string ft_site;
  /// MJCF force and torque sensors at that site
  std::string force_sensor;
  std::string torque_sensor;
  /// (for a description whose foot has no collision geoms, e.g. a URDF without meshes) the box
  /// sole to add when sole_geom is "": centre (m, foot body frame) and half sizes (m); zero
  /// half sizes = a box around the body's collision geoms
  std::array<double, 3> sole_center{0.0, 0.0, 0.0};
  std::array<double, 3> sole_half_size{0.0, 0.0, 0.0};
};

/// The IMU: the site it sits at and the MJCF sensors the synthetic IMU reads as its truth.
struct ImuMountSpec {
  /// site of the IMU; the robot-side URDF has a link of the same name (sites are exported)
  std::string site = "imu";
  /// accelerometer, gyro and framequat sensors at that site
  std::string accelerometer = "imu_acc";
  std::string gyro = "imu_gyro";
  std::string orientation = "imu_quat";
  /// (for a model without the site) the body the harness adds `site` to, at `site_pos` (m, body
  /// frame; axes the body's); "" = the model has the site
  std::string body;
  std::array<double, 3> site_pos{0.0, 0.0, 0.0};
};

/// The joints the balance controller treats apart from the legs' posture PD.
struct JointGroups {
  /// left, right ankle pitch (y) and roll (x) joints: the ankle strategy's torques
  std::array<std::string, 2> ankle_pitch{"l_ankle_pitch", "r_ankle_pitch"};
  std::array<std::string, 2> ankle_roll{"l_ankle_roll", "r_ankle_roll"};
  /// the torso pitch joint of the hip strategy ("" = none)
  std::string torso_pitch = "torso_pitch";
  /// arm joints (arm gains): exact names or glob patterns with '*' and '?'
  std::vector<std::string> arms{"*shoulder*", "*elbow*"};
};

/// the keyframe the harness adds for RobotSpec::posture
inline constexpr const char* kPostureKeyframe = "owcomm_posture";

/// A robot as the harness sees it.
struct RobotSpec {
  /// short name for reports
  std::string name = "owcomm_humanoid";
  /// the floating-base body (pelvis): the URDF's root link, the fall test's body
  std::string base_body = "pelvis";
  /// the floor plane geom
  std::string floor_geom = "floor";
  /// left, right
  std::array<FootSpec, 2> feet{
      FootSpec{"l_foot", "l_sole", "l_ankle_ft", "l_ankle_force", "l_ankle_torque"},
      FootSpec{"r_foot", "r_sole", "r_ankle_ft", "r_ankle_force", "r_ankle_torque"}};
  ImuMountSpec imu;
  JointGroups joints;
  /// the keyframe of the nominal standing posture ("" = qpos0)
  std::string keyframe = "stand";
  /// (for a model without a standing keyframe) the nominal posture as joint angles (rad); when
  /// given, the harness adds the keyframe kPostureKeyframe: qpos0 with these joint angles and
  /// the base moved up or down until the lowest sole corner is on the floor
  std::vector<std::pair<std::string, double>> posture;
  bool posture_given = false;
  /// standing CoM height above the soles (m) that sets the nominal b = √(Δz/g); NaN = measured
  /// from the model in the nominal posture (standingComHeight)
  double com_height = std::numeric_limits<double>::quiet_NaN();
  /// factor on every PD gain of the scenario's controller (whose gains are the project
  /// humanoid's): a lighter, smaller robot wants softer joints. NaN = automatic, autoGainScale()
  double gain_scale = 1.0;
  /// reflected rotor inertia (kg m²) the harness gives every hinge without one (0 = none): a
  /// model without armature is too stiff for 1 kHz explicit PD on its light distal links
  double joint_armature = 0.0;
};

/// the robot the controller's default gains are the project humanoid's: its mass (kg) and
/// standing CoM height (m)
inline constexpr double kGainReferenceMass = 74.2;
inline constexpr double kGainReferenceComHeight = 0.870;

/// The automatic gain scale of a robot of `mass` (kg) standing with its CoM `com_height` (m)
/// above the soles: m h / (m_ref h_ref), the ratio of the gravity torque m g h a joint holds at
/// a given lean, relative to the project humanoid's.
inline double autoGainScale(double mass, double com_height) noexcept {
  return mass * com_height / (kGainReferenceMass * kGainReferenceComHeight);
}

/// true if `name` matches the glob `pattern` ('*' any run, '?' one character).
bool globMatch(const std::string& pattern, const std::string& name) noexcept;

}  // namespace ow::sim
