#include "ow/estimator/kinematics/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "ow/estimator/input_limits.hpp"
#include "urdf_structure.hpp"

namespace ow {
namespace {

/// collects urdfdom's console_bridge errors instead of printing them
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      messages += (messages.empty() ? "" : "; ") + text;
    }
  }
  std::string messages;
};

/// runs urdfdom with its log captured (console_bridge's handler is global, hence the lock)
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, std::string& errors) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  CapturingOutput output;
  console_bridge::useOutputHandler(&output);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    output.messages += std::string("; ") + e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = output.messages;
  return model;
}

Eigen::Matrix3d toMatrix(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

Eigen::Vector3d toVector(const urdf::Vector3& v) {
  return {v.x, v.y, v.z};
}

/// "a, b, c" from at most `max` names, with a count of the rest
std::string nameList(const std::vector<std::string>& names, std::size_t max = 6) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < max; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > max) out += ", … (" + std::to_string(names.size() - max) + " more)";
  return out;
}

/// notes on the URDF traps listed in shared/models/third_party/README.md
void addTrapNotes(const kin_detail::XmlTree& tree, RobotModel& model) {
  const Link& root = model.links.front();
  if (root.mass > 0.0) {
    std::ostringstream s;
    s << "root link '" << root.name << "' carries " << root.mass
      << " kg: kept (MuJoCo drops it unless a floating joint connects the root to the world)";
    model.notes.push_back(s.str());
  }
  std::vector<std::string> fixed, joint_rpy, inertial_rpy, no_inertial, no_inertial_collision,
      continuous;
  for (const auto& j : tree.joints) {
    if (j.type == "fixed") fixed.push_back(j.name);
    if (j.type == "continuous") continuous.push_back(j.name);
    if (j.origin_rpy) joint_rpy.push_back(j.name);
  }
  for (const auto& l : tree.links) {
    if (l.inertial_rpy) inertial_rpy.push_back(l.name);
    if (!l.has_inertial) (l.has_collision ? no_inertial_collision : no_inertial).push_back(l.name);
  }
  if (!fixed.empty()) {
    model.notes.push_back(
        std::to_string(fixed.size()) +
        " fixed joints chain links into rigid bodies (masses kept): " + nameList(fixed));
  }
  if (!joint_rpy.empty()) {
    model.notes.push_back(std::to_string(joint_rpy.size()) +
                          " joints have a rotated <origin rpy> (applied): " + nameList(joint_rpy));
  }
  if (!inertial_rpy.empty()) {
    model.notes.push_back(std::to_string(inertial_rpy.size()) +
                          " links have <inertial><origin rpy> (inertia rotated into the link "
                          "frame): " +
                          nameList(inertial_rpy));
  }
  if (!no_inertial.empty()) {
    model.notes.push_back(std::to_string(no_inertial.size()) +
                          " links have no <inertial> and are massless: " + nameList(no_inertial));
  }
  if (!no_inertial_collision.empty()) {
    model.notes.push_back("WARNING " + std::to_string(no_inertial_collision.size()) +
                          " links have no <inertial> but a <collision>: massless here, while "
                          "MuJoCo would give them mass from their geometry: " +
                          nameList(no_inertial_collision));
  }
  if (!continuous.empty()) {
    model.notes.push_back(std::to_string(continuous.size()) +
                          " continuous joints have no position limits: " + nameList(continuous));
  }
}

/// WARNING notes on values urdfdom accepts but no physical robot has: an inertia tensor with a
/// negative principal moment or whose moments break the triangle inequality (MuJoCo rejects
/// both), and position limits with lower > upper.
void addValueWarnings(RobotModel& model) {
  std::vector<std::string> inertia, limits;
  for (const Link& link : model.links) {
    if (link.has_inertial) {
      const Eigen::Vector3d m =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.L_I_C, Eigen::EigenvaluesOnly)
              .eigenvalues();  // ascending
      const double tolerance = 1e-9 * m.cwiseAbs().maxCoeff();
      if (m[0] < -tolerance || m[0] + m[1] < m[2] - tolerance) {
        std::ostringstream s;
        s << link.name << " (principal moments " << m[0] << ", " << m[1] << ", " << m[2] << ")";
        inertia.push_back(s.str());
      }
    }
    if (link.limits.has_position_limits && link.limits.lower > link.limits.upper) {
      std::ostringstream s;
      s << link.joint_name << " (lower " << link.limits.lower << " > upper " << link.limits.upper
        << ")";
      limits.push_back(s.str());
    }
  }
  if (!inertia.empty()) {
    model.notes.push_back("WARNING " + std::to_string(inertia.size()) +
                          " links have an inertia no rigid body has (a negative principal moment, "
                          "or one larger than the sum of the other two): " +
                          nameList(inertia));
  }
  if (!limits.empty()) {
    model.notes.push_back("WARNING " + std::to_string(limits.size()) +
                          " joints have inverted position limits: " + nameList(limits));
  }
}

/// The inertial of a link from urdfdom: mass, CoM in the link frame, inertia rotated into the
/// link frame.
void readInertial(const urdf::LinkConstSharedPtr& u_link, Link& link) {
  if (!u_link || !u_link->inertial) return;
  const urdf::Inertial& in = *u_link->inertial;
  link.has_inertial = true;
  link.mass = in.mass;
  link.L_p_C = toVector(in.origin.position);
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d R = toMatrix(in.origin.rotation);
  link.L_I_C = R * I * R.transpose();
}

JointType jointType(const std::string& type) {
  return type == "fixed"        ? JointType::kFixed
         : type == "revolute"   ? JointType::kRevolute
         : type == "continuous" ? JointType::kContinuous
                                : JointType::kPrismatic;
}

/// The joint from the parent of `link` (its urdfdom values): type, origin, axis (a movable joint
/// gets the next q index) and limits.
void readParentJoint(const kin_detail::XmlJoint& xml_joint, const urdf::Joint& u_joint,
                     const std::string& source_name, RobotModel& model, Link& link) {
  link.joint_name = xml_joint.name;
  link.joint_type = jointType(xml_joint.type);
  link.P_p_J = toVector(u_joint.parent_to_joint_origin_transform.position);
  link.P_R_J = toMatrix(u_joint.parent_to_joint_origin_transform.rotation);
  link.has_origin_rotation = !link.P_R_J.isIdentity(0.0);
  if (link.joint_type != JointType::kFixed) {
    const Eigen::Vector3d axis = toVector(u_joint.axis);
    if (!(axis.norm() > 1e-9)) {
      throw ModelLoadError(source_name, xml_joint.line,
                           "joint '" + xml_joint.name + "': <axis xyz> must not be zero");
    }
    link.J_axis = axis.normalized();
    link.P_axis = link.P_R_J * link.J_axis;
    link.q_index = static_cast<int>(model.movable_links.size());
    model.movable_links.push_back(static_cast<int>(model.links.size()));
  }
  if (u_joint.limits) {
    link.limits.velocity = u_joint.limits->velocity;
    link.limits.effort = u_joint.limits->effort;
    if (link.joint_type == JointType::kRevolute || link.joint_type == JointType::kPrismatic) {
      link.limits.has_position_limits = true;
      link.limits.lower = u_joint.limits->lower;
      link.limits.upper = u_joint.limits->upper;
    }
  }
}

/// Throws ModelLoadError unless `link`'s values are where a robot's can be (input_limits.hpp): a
/// mass of 1e308 at 1e308 m made the CoM Inf.
void checkMagnitudes(const Link& link, int link_line, int joint_line,
                     const std::string& source_name) {
  const auto within = [](const auto& v, double limit) {
    return v.allFinite() && v.cwiseAbs().maxCoeff() <= limit;
  };
  const std::string where = "link '" + link.name + "'";
  if (!(link.mass <= kMaxLinkMass)) {
    throw ModelLoadError(source_name, link_line,
                         where + ": expected a mass of at most " + std::to_string(kMaxLinkMass) +
                             " kg, got " + std::to_string(link.mass));
  }
  if (!within(link.L_p_C, kMaxModelLength) ||
      !within(link.L_I_C, kMaxLinkMass * kMaxModelLength * kMaxModelLength)) {
    throw ModelLoadError(source_name, link_line,
                         where + " <inertial>: expected an origin within " +
                             std::to_string(kMaxModelLength) +
                             " m and a finite inertia of at most mass limit × length limit²");
  }
  if (!within(link.P_p_J, kMaxModelLength)) {
    throw ModelLoadError(source_name, joint_line,
                         "joint '" + link.joint_name +
                             "' <origin xyz>: expected components within " +
                             std::to_string(kMaxModelLength) + " m");
  }
}

/// The links in the tree's depth-first order (parents first), each with its inertial and the
/// joint from its parent.
void addLinks(const kin_detail::XmlTree& tree, const urdf::ModelInterface& urdf_model,
              const std::string& source_name, RobotModel& model) {
  std::vector<int> new_index(tree.links.size(), -1);
  std::map<std::string, int> xml_index;
  for (std::size_t k = 0; k < tree.links.size(); ++k) xml_index[tree.links[k].name] = int(k);
  for (int k : tree.order) {
    Link link;
    link.name = tree.links[k].name;
    new_index[k] = static_cast<int>(model.links.size());
    readInertial(urdf_model.getLink(link.name), link);
    const int pj = tree.parent_joint[k];
    if (pj >= 0) {
      const kin_detail::XmlJoint& xml_joint = tree.joints[pj];
      link.parent = new_index[xml_index.at(xml_joint.parent)];  // parents come first
      readParentJoint(xml_joint, *urdf_model.getJoint(xml_joint.name), source_name, model, link);
    }
    checkMagnitudes(link, tree.links[k].line, pj >= 0 ? tree.joints[pj].line : 0, source_name);
    model.links.push_back(std::move(link));
  }
}

/// Subtree and total masses (children come after parents); throws if the total is not positive.
void sumMasses(const std::string& source_name, RobotModel& model) {
  for (Link& link : model.links) link.subtree_mass = link.mass;
  for (int k = model.nlinks() - 1; k > 0; --k) {
    model.links[model.links[k].parent].subtree_mass += model.links[k].subtree_mass;
  }
  model.total_mass = model.links.front().subtree_mass;
  if (!(model.total_mass > 0.0)) {
    throw ModelLoadError(source_name, 0,
                         "total mass is zero: no link has an <inertial> with a positive <mass>, "
                         "so the CoM is undefined");
  }
}

/// Throws ModelLoadError if `xml` is larger than kMaxRobotFileBytes or nests deeper than
/// kMaxXmlDepth (TinyXML and urdfdom recurse once per level: 50 000 levels overflow the stack).
void checkUrdfLimits(const std::string& xml, const std::string& source_name) {
  if (xml.size() > kMaxRobotFileBytes) {
    throw ModelLoadError(source_name, 0,
                         "expected a URDF of at most " + std::to_string(kMaxRobotFileBytes) +
                             " bytes (the limit, docs/scenarios.md \"Input limits\"), got " +
                             std::to_string(xml.size()));
  }
  try {
    scanXmlNesting(xml, source_name);
  } catch (const InputFileError& e) {
    throw ModelLoadError(e.file(), e.line(), e.reason());
  }
}

}  // namespace

ModelLoadError::ModelLoadError(std::string file, int line, const std::string& message)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : "") + " " + message),
      file_(std::move(file)),
      line_(line) {}

RobotModel loadUrdfFile(const std::string& path) {
  // a regular file within the size limit, checked before it is read
  std::string xml;
  try {
    xml = readInputFile(path, "a URDF file", kMaxRobotFileBytes);
  } catch (const InputFileError& e) {
    throw ModelLoadError(e.file(), e.line(), e.reason());
  }
  return loadUrdfString(xml, path);
}

RobotModel loadUrdfString(const std::string& xml, const std::string& source_name) {
  // the limits on size and nesting, before a recursive XML parser sees the text
  checkUrdfLimits(xml, source_name);
  // structure: syntax, names, one tree — with line numbers
  const kin_detail::XmlTree tree = kin_detail::parseUrdfStructure(xml, source_name);
  // values from urdfdom
  std::string errors;
  const urdf::ModelInterfaceSharedPtr urdf_model = parseWithUrdfdom(xml, errors);
  if (!urdf_model) {
    throw ModelLoadError(source_name, 0,
                         "urdfdom rejected the file: " + (errors.empty() ? "no reason" : errors));
  }
  // the links, parents first, with their inertials and joints
  RobotModel model;
  model.name = tree.robot_name;
  model.source = source_name;
  addLinks(tree, *urdf_model, source_name, model);
  // subtree and total masses
  sumMasses(source_name, model);
  // notes on the URDF traps the file has, warnings on impossible values
  addTrapNotes(tree, model);
  addValueWarnings(model);
  return model;
}

}  // namespace ow
