// Immutable kinematic tree of a robot (links, joints, inertials), built once by a loader.
//
// Frames: every link L has its own frame (the URDF link frame). A joint J sits in its parent
// link P at the fixed pose P_T_J (URDF <joint><origin>); for q = 0 the child link frame equals J.
// The root link is the floating base B: its pose in the world W is an input of every algorithm.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace ow {

/// URDF joint types the kinematics understands (floating/planar are rejected by the loader: the
/// floating base is implicit, it is the root link).
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// Name of a joint type as written in URDF ("fixed", "revolute", ...).
std::string_view jointTypeName(JointType type);

/// Position, velocity and effort limits of a joint, as declared in URDF (SI: rad or m, rad/s or
/// m/s, N·m or N). Continuous and fixed joints have no position limits (±infinity).
struct JointLimits {
  /// true if the URDF declared lower/upper (revolute, prismatic)
  bool has_position_limits = false;
  /// lower position limit (rad or m)
  double lower = -std::numeric_limits<double>::infinity();
  /// upper position limit (rad or m)
  double upper = std::numeric_limits<double>::infinity();
  /// velocity limit (rad/s or m/s), 0 if not given
  double velocity = 0.0;
  /// effort limit (N·m or N), 0 if not given
  double effort = 0.0;
};

/// One link of the tree together with the joint that connects it to its parent (none for the
/// root). Links are stored in topological order: a parent always comes before its children.
///
/// The members every kinematics pass reads come first, so that they share the first 200 bytes
/// (4 cache lines instead of the 6 that the names, limits and inertia between them spread them
/// over: fewer D1 misses per FKM update, the links being cold after each physics step); the
/// names, limits and inertia tensor follow.
struct Link {
  /// index of the parent link in RobotModel::links, -1 for the root
  int parent = -1;

  // --- the joint from the parent to this link (unused for the root) ---
  /// joint type (kFixed for the root)
  JointType joint_type = JointType::kFixed;
  /// index of this joint's coordinate in q, -1 for fixed joints and the root
  int q_index = -1;
  /// false if P_R_J is exactly the identity (rpy = 0), which lets the algorithms skip a product
  bool has_origin_rotation = false;
  /// rotation of the joint frame J in the parent link frame P (URDF origin rpy)
  Eigen::Matrix3d P_R_J = Eigen::Matrix3d::Identity();
  /// position of the joint frame origin in the parent link frame P (m, URDF origin xyz)
  Eigen::Vector3d P_p_J = Eigen::Vector3d::Zero();
  /// unit joint axis in the joint frame J (= child link frame L)
  Eigen::Vector3d J_axis = Eigen::Vector3d::UnitX();
  /// the same axis expressed in the parent link frame P (P_R_J · J_axis)
  Eigen::Vector3d P_axis = Eigen::Vector3d::UnitX();

  // --- inertial ---
  /// link mass (kg); 0 for a link without <inertial>
  double mass = 0.0;
  /// position of the link CoM in the link frame L (m, URDF inertial origin xyz)
  Eigen::Vector3d L_p_C = Eigen::Vector3d::Zero();
  /// total mass of the subtree rooted at this link (kg), this link included
  double subtree_mass = 0.0;

  // --- not read by the per-tick passes ---
  /// URDF link name
  std::string name;
  /// URDF joint name ("" for the root)
  std::string joint_name;
  /// limits as declared in URDF
  JointLimits limits;
  /// rotational inertia about the link CoM, expressed in L (kg·m², inertial origin rpy applied)
  Eigen::Matrix3d L_I_C = Eigen::Matrix3d::Zero();
  /// true if the URDF link has an <inertial> element
  bool has_inertial = false;
};

/// Immutable robot description: a kinematic tree whose root link is the floating base.
/// Build it with loadUrdfFile()/loadUrdfString(); share it by const& between data workspaces.
struct RobotModel {
  /// URDF <robot name>
  std::string name;
  /// file the model came from (or the source name given to loadUrdfString)
  std::string source;
  /// links in topological order; links[0] is the root link (floating base B)
  std::vector<Link> links;
  /// links[movable_links[i]] is the link moved by coordinate q[i]; size nq
  std::vector<int> movable_links;
  /// total mass (kg), > 0
  double total_mass = 0.0;
  /// facts about the description worth a user's attention (URDF traps found, see inspect)
  std::vector<std::string> notes;

  /// number of joint coordinates (movable joints), the size of q and q̇
  int nq() const { return static_cast<int>(movable_links.size()); }
  /// number of links, the root included
  int nlinks() const { return static_cast<int>(links.size()); }
  /// index of the link named `name` in links, or -1
  int linkIndex(std::string_view name) const;
  /// index in q of the movable joint named `name`, or -1 (also -1 for fixed joints)
  int jointIndex(std::string_view name) const;
  /// name of the joint of coordinate q[i]
  const std::string& jointName(int q_index) const;
  /// names of the movable joints in q order
  std::vector<std::string> jointNames() const;
};

}  // namespace ow
