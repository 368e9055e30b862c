#include "urdf_structure.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "ow/estimator/input_limits.hpp"
#include "ow/estimator/kinematics/urdf_loader.hpp"

namespace ow::kin_detail {
namespace {

/// "a b c" → three finite doubles, or false
bool parseTriple(const char* text, double out[3]) {
  std::istringstream in(text);
  for (int i = 0; i < 3; ++i) {
    if (!(in >> out[i]) || !std::isfinite(out[i])) return false;
  }
  std::string rest;
  return !(in >> rest);
}

/// true if `element` has an <origin rpy="…"> child with a non-zero angle
bool hasNonZeroRpy(const TiXmlElement* element, const std::string& file) {
  const TiXmlElement* origin = element->FirstChildElement("origin");
  if (origin == nullptr || origin->Attribute("rpy") == nullptr) return false;
  double rpy[3];
  if (!parseTriple(origin->Attribute("rpy"), rpy)) {
    throw ModelLoadError(file, origin->Row(),
                         std::string("<origin rpy=\"") + origin->Attribute("rpy") +
                             "\">: expected three finite numbers (rad)");
  }
  return rpy[0] != 0.0 || rpy[1] != 0.0 || rpy[2] != 0.0;
}

/// the required attribute `name` of `element`, or a ModelLoadError
std::string requiredAttribute(const TiXmlElement* element, const char* name,
                              const std::string& file, const std::string& what) {
  const char* value = element->Attribute(name);
  if (value == nullptr || *value == '\0') {
    throw ModelLoadError(file, element->Row(),
                         what + ": expected a non-empty attribute '" + name + "'");
  }
  return value;
}

XmlLink readLink(const TiXmlElement* element, const std::string& file) {
  XmlLink link;
  link.line = element->Row();
  link.name = requiredAttribute(element, "name", file, "<link>");
  link.has_collision = element->FirstChildElement("collision") != nullptr;
  const TiXmlElement* inertial = element->FirstChildElement("inertial");
  if (inertial == nullptr) return link;
  link.has_inertial = true;
  link.inertial_rpy = hasNonZeroRpy(inertial, file);
  // the mass: present, a finite number, not negative
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  const std::string where = "link '" + link.name + "' <inertial>";
  if (mass == nullptr) {
    throw ModelLoadError(file, inertial->Row(), where + ": expected a <mass value=…> element");
  }
  const std::string text = requiredAttribute(mass, "value", file, where + " <mass>");
  char* end = nullptr;
  link.mass = std::strtod(text.c_str(), &end);
  while (end != nullptr && *end == ' ') ++end;
  if (end == text.c_str() || *end != '\0' || !std::isfinite(link.mass)) {
    throw ModelLoadError(file, mass->Row(),
                         where + ": mass value '" + text + "' is not a finite number (kg)");
  }
  if (link.mass < 0.0) {
    throw ModelLoadError(file, mass->Row(), where + ": mass " + text + " is negative");
  }
  return link;
}

XmlJoint readJoint(const TiXmlElement* element, const std::string& file) {
  XmlJoint joint;
  joint.line = element->Row();
  joint.name = requiredAttribute(element, "name", file, "<joint>");
  const std::string where = "joint '" + joint.name + "'";
  joint.type = requiredAttribute(element, "type", file, where);
  if (joint.type == "floating" || joint.type == "planar") {
    throw ModelLoadError(file, joint.line,
                         where + ": type '" + joint.type +
                             "' is not supported: the root link is the floating base already; "
                             "remove this joint (and any dummy world link)");
  }
  if (joint.type != "revolute" && joint.type != "continuous" && joint.type != "prismatic" &&
      joint.type != "fixed") {
    throw ModelLoadError(file, joint.line,
                         where + ": unknown type '" + joint.type +
                             "', expected revolute, continuous, prismatic or fixed");
  }
  const TiXmlElement* parent = element->FirstChildElement("parent");
  const TiXmlElement* child = element->FirstChildElement("child");
  if (parent == nullptr) {
    throw ModelLoadError(file, joint.line, where + ": expected a <parent link=…> element");
  }
  if (child == nullptr) {
    throw ModelLoadError(file, joint.line, where + ": expected a <child link=…> element");
  }
  joint.parent = requiredAttribute(parent, "link", file, where + " <parent>");
  joint.child = requiredAttribute(child, "link", file, where + " <child>");
  joint.origin_rpy = hasNonZeroRpy(element, file);
  return joint;
}

/// name → index in XmlTree::links (or joints)
using NameIndex = std::map<std::string, int>;

/// Parses `xml` into `doc` and returns its root element, <robot>; throws on a syntax error or
/// another root.
const TiXmlElement* parseRobotElement(TiXmlDocument& doc, const std::string& xml,
                                      const std::string& file) {
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    throw ModelLoadError(file, doc.ErrorRow(), std::string("XML syntax error: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw ModelLoadError(
        file, robot != nullptr ? robot->Row() : 1,
        std::string("expected the root element <robot>, found ") +
            (robot != nullptr ? "<" + std::string(robot->Value()) + ">" : "nothing"));
  }
  return robot;
}

/// Reads the <`tag`> children of <robot> with `read` into `items`, their names unique, at most
/// kMaxLinks of them; returns their index by name.
template <typename Item, typename Read>
NameIndex readUnique(const TiXmlElement* robot, const char* tag, const std::string& file, Read read,
                     std::vector<Item>& items) {
  NameIndex index;
  for (const TiXmlElement* e = robot->FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag)) {
    if (items.size() == static_cast<std::size_t>(kMaxLinks)) {
      throw ModelLoadError(file, e->Row(),
                           "more than " + std::to_string(kMaxLinks) + " <" + tag +
                               "> elements (the limit, docs/scenarios.md \"Input limits\")");
    }
    Item item = read(e, file);
    if (auto it = index.find(item.name); it != index.end()) {
      throw ModelLoadError(file, item.line,
                           std::string(tag) + " '" + item.name +
                               "' is defined twice (first at line " +
                               std::to_string(items[it->second].line) + ")");
    }
    index[item.name] = static_cast<int>(items.size());
    items.push_back(std::move(item));
  }
  return index;
}

/// Checks that the parent and child links of `joint` are defined and not the same link.
void checkJointEnds(const XmlJoint& joint, const NameIndex& link_index, const std::string& file) {
  for (const std::string* end : {&joint.parent, &joint.child}) {
    if (link_index.count(*end) == 0) {
      throw ModelLoadError(file, joint.line,
                           "joint '" + joint.name + "' names " +
                               (end == &joint.parent ? "parent" : "child") + " link '" + *end +
                               "', which is not defined");
    }
  }
  if (joint.parent == joint.child) {
    throw ModelLoadError(
        file, joint.line,
        "joint '" + joint.name + "' connects link '" + joint.parent + "' to itself (a loop)");
  }
}

/// Connects the links through the joints (ends defined, at most one parent joint per link):
/// sets tree.parent_joint and returns each link's child joints in file order.
std::vector<std::vector<int>> connectLinks(XmlTree& tree, const NameIndex& link_index,
                                           const std::string& file) {
  tree.parent_joint.assign(tree.links.size(), -1);
  std::vector<std::vector<int>> child_joints(tree.links.size());
  for (int j = 0; j < static_cast<int>(tree.joints.size()); ++j) {
    const XmlJoint& joint = tree.joints[j];
    checkJointEnds(joint, link_index, file);
    const int child = link_index.at(joint.child);
    if (tree.parent_joint[child] >= 0) {
      const XmlJoint& first = tree.joints[tree.parent_joint[child]];
      throw ModelLoadError(file, joint.line,
                           "link '" + joint.child + "' has two parent joints, '" + first.name +
                               "' (line " + std::to_string(first.line) + ") and '" + joint.name +
                               "': a URDF must be a tree");
    }
    tree.parent_joint[child] = j;
    child_joints[link_index.at(joint.parent)].push_back(j);
  }
  return child_joints;
}

/// The one link without a parent joint; throws if there are several (not one connected tree)
/// or none (the joints form a loop).
int findRoot(const XmlTree& tree, const std::string& file) {
  std::vector<int> roots;
  for (int k = 0; k < static_cast<int>(tree.links.size()); ++k) {
    if (tree.parent_joint[k] < 0) roots.push_back(k);
  }
  if (roots.size() > 1) {
    std::string names;
    for (int k : roots) names += (names.empty() ? "'" : ", '") + tree.links[k].name + "'";
    throw ModelLoadError(
        file, tree.links[roots[1]].line,
        "several root links (" + names + "): the links do not form one connected tree");
  }
  if (roots.empty()) {
    throw ModelLoadError(file, tree.joints.front().line,
                         "no root link: every link has a parent joint, so the joints form a loop");
  }
  return roots.front();
}

/// The links reached depth-first from the root, children in file order; marks them in `reached`.
std::vector<int> depthFirstOrder(const XmlTree& tree,
                                 const std::vector<std::vector<int>>& child_joints,
                                 const NameIndex& link_index, std::vector<bool>& reached) {
  std::vector<int> order;
  std::vector<int> stack{tree.root};
  reached.assign(tree.links.size(), false);
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    reached[k] = true;
    order.push_back(k);
    for (auto it = child_joints[k].rbegin(); it != child_joints[k].rend(); ++it) {
      stack.push_back(link_index.at(tree.joints[*it].child));
    }
  }
  return order;
}

/// The parent link of link `k` (which has a parent joint).
int parentLink(const XmlTree& tree, const NameIndex& link_index, int k) {
  return link_index.at(tree.joints[tree.parent_joint[k]].parent);
}

/// Throws naming the loop of the first link not reached from the root, if there is one: the
/// parents of such a link, walked up, repeat a link.
void rejectLoops(const XmlTree& tree, const std::vector<bool>& reached, const NameIndex& link_index,
                 const std::string& file) {
  const int nlinks = static_cast<int>(tree.links.size());
  for (int k = 0; k < nlinks; ++k) {
    if (reached[k]) continue;
    // walk up the parents until a link repeats: that is the loop
    std::vector<bool> on_path(nlinks, false);
    int cur = k;
    while (!on_path[cur]) {
      on_path[cur] = true;
      cur = parentLink(tree, link_index, cur);
    }
    std::string cycle = tree.links[cur].name;
    int walk = cur;
    do {
      walk = parentLink(tree, link_index, walk);
      cycle += " <- " + tree.links[walk].name;
    } while (walk != cur);
    const XmlJoint& joint = tree.joints[tree.parent_joint[cur]];
    throw ModelLoadError(file, joint.line,
                         "joints form a loop (" + cycle + "), through joint '" + joint.name +
                             "': a URDF must be a tree");
  }
}

}  // namespace

XmlTree parseUrdfStructure(const std::string& xml, const std::string& file) {
  // xml syntax, root element <robot>
  TiXmlDocument doc;
  const TiXmlElement* robot = parseRobotElement(doc, xml, file);
  // links and joints, names unique
  XmlTree tree;
  tree.robot_name = robot->Attribute("name") != nullptr ? robot->Attribute("name") : "";
  const NameIndex link_index = readUnique(robot, "link", file, readLink, tree.links);
  if (tree.links.empty()) throw ModelLoadError(file, robot->Row(), "<robot> has no <link>");
  readUnique(robot, "joint", file, readJoint, tree.joints);
  // parents and children exist; each link has at most one parent joint
  const std::vector<std::vector<int>> child_joints = connectLinks(tree, link_index, file);
  // exactly one root
  tree.root = findRoot(tree, file);
  // depth-first order from the root; whatever is not reached hangs in a loop
  std::vector<bool> reached;
  tree.order = depthFirstOrder(tree, child_joints, link_index, reached);
  rejectLoops(tree, reached, link_index, file);
  return tree;
}

}  // namespace ow::kin_detail
