// simulationMjcfFromUrdf(): MuJoCo's URDF importer, then what the harness needs and a URDF lacks.
#include "ow/models/urdf_import.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>

#include "mujoco_xml.hpp"

namespace ow::models {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.9g", v);
  return buffer.data();
}

using detail::formatNumber;

std::string printed(const TiXmlDocument& doc) {
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

TiXmlElement parsed(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  return *doc.RootElement();
}

/// what the URDF says that MuJoCo's import loses or needs
struct UrdfFacts {
  std::string root_link;
  /// <limit effort> (N·m) of each revolute or continuous joint that has one > 0
  std::map<std::string, double> effort;
  int removed_elements = 0;
};

/// removes every element below `parent` whose tag is in `tags`; counts them
void removeElements(TiXmlElement* parent, const std::set<std::string>& tags, int& count) {
  TiXmlElement* child = parent->FirstChildElement();
  while (child != nullptr) {
    TiXmlElement* next = child->NextSiblingElement();
    if (tags.count(child->Value()) != 0) {
      parent->RemoveChild(child);
      ++count;
    } else {
      removeElements(child, tags, count);
    }
    child = next;
  }
}

/// the one link that is no joint's child; throws naming the file when there is not exactly one
std::string rootLink(const fs::path& path, TiXmlElement* robot) {
  std::set<std::string> children;
  for (TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* c = j->FirstChildElement("child");
    if (c != nullptr && c->Attribute("link") != nullptr) children.insert(c->Attribute("link"));
  }
  std::vector<std::string> roots;
  for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    if (l->Attribute("name") != nullptr && children.count(l->Attribute("name")) == 0) {
      roots.emplace_back(l->Attribute("name"));
    }
  }
  if (roots.size() != 1) {
    throw MjcfLoadError(path.string() +
                        ": expected one root link (a link no joint has as child), " + "found " +
                        std::to_string(roots.size()));
  }
  return roots.front();
}

/// the URDF made ready for MuJoCo's importer: no meshes or extensions, a floating root
UrdfFacts prepareUrdf(const fs::path& path, TiXmlElement* robot) {
  UrdfFacts facts;
  removeElements(robot, {"visual", "collision", "mujoco"}, facts.removed_elements);
  facts.root_link = rootLink(path, robot);
  for (TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* type = j->Attribute("type");
    const TiXmlElement* limit = j->FirstChildElement("limit");
    double effort = 0.0;
    if (type == nullptr || j->Attribute("name") == nullptr || limit == nullptr ||
        limit->QueryDoubleAttribute("effort", &effort) != TIXML_SUCCESS) {
      continue;
    }
    const std::string t = type;
    if ((t == "revolute" || t == "continuous") && std::isfinite(effort) && effort > 0.0) {
      facts.effort[j->Attribute("name")] = effort;
    }
  }
  // a world link and a floating joint to the root: without it MuJoCo fuses the root link into
  // the world and drops its mass
  robot->InsertEndChild(parsed("<link name=\"world\"/>"));
  robot->InsertEndChild(
      parsed("<joint name=\"floating_base\" type=\"floating\"><parent "
             "link=\"world\"/><child link=\"" +
             facts.root_link + "\"/></joint>"));
  return facts;
}

/// MuJoCo's import of the URDF text `urdf` (standing for `path`)
MjModelPtr imported(const fs::path& path, const std::string& urdf) {
  std::array<char, 1000> error{};
  MjModelPtr model;
  {
    const std::lock_guard<std::mutex> lock(detail::mujocoXmlMutex());
    model = detail::loadFromMemoryLocked(path, urdf, error);
  }
  if (!model) {
    throw MjcfLoadError(path.string() +
                        ": MuJoCo's URDF importer refuses it: " + detail::oneLine(error.data()));
  }
  return model;
}

std::string numbers(const mjtNum* v, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out.append(i ? " " : "").append(formatNumber(v[i]));
  return out;
}

/// the joints of body b, as MJCF elements
void writeJoints(const mjModel& m, int b, TiXmlElement& body) {
  for (int j = m.body_jntadr[b]; j >= 0 && j < m.body_jntadr[b] + m.body_jntnum[b]; ++j) {
    const std::string name = mj_id2name(&m, mjOBJ_JOINT, j);
    if (m.jnt_type[j] == mjJNT_FREE) {
      body.InsertEndChild(parsed("<freejoint name=\"" + name + "\"/>"));
      continue;
    }
    const int dof = m.jnt_dofadr[j];
    std::string e = "<joint name=\"" + name + "\" type=\"" +
                    (m.jnt_type[j] == mjJNT_HINGE ? "hinge" : "slide") + "\" pos=\"" +
                    numbers(m.jnt_pos + 3 * j, 3) + "\" axis=\"" + numbers(m.jnt_axis + 3 * j, 3) +
                    "\" limited=\"" + (m.jnt_limited[j] ? "true" : "false") + "\"";
    if (m.jnt_limited[j]) e += " range=\"" + numbers(m.jnt_range + 2 * j, 2) + "\"";
    // only those the URDF gives (<dynamics>): a robot description's edits fill the rest
    const std::pair<const char*, double> dynamics[] = {{"damping", m.dof_damping[dof]},
                                                       {"armature", m.dof_armature[dof]},
                                                       {"frictionloss", m.dof_frictionloss[dof]}};
    for (const auto& [attribute, value] : dynamics) {
      if (value != 0.0) e.append(" ").append(attribute).append("=\"" + formatNumber(value) + "\"");
    }
    e += "/>";
    body.InsertEndChild(parsed(e));
  }
}

/// the element `tag` of `root`, made when missing
TiXmlElement* section(TiXmlElement* root, const char* tag) {
  TiXmlElement* e = root->FirstChildElement(tag);
  return e != nullptr ? e : root->InsertEndChild(TiXmlElement(tag))->ToElement();
}

/// half sizes of the solid box with mass `mass` and principal moments `inertia` (each ≥ 5 mm)
std::array<double, 3> inertiaBox(double mass, const mjtNum* inertia) {
  std::array<double, 3> half{};
  for (int k = 0; k < 3; ++k) {
    // I_k = m (h_{k+1}² + h_{k+2}²) / 3 for a box of half sizes h
    const double sum = inertia[(k + 1) % 3] + inertia[(k + 2) % 3] - inertia[k];
    half[static_cast<std::size_t>(k)] = std::max(0.005, std::sqrt(std::max(0.0, 1.5 * sum / mass)));
  }
  return half;
}

/// a box with the principal inertia of body b, drawn (group 1), without mass, colliding with the
/// other links' boxes (contype = conaffinity = 2) but not with the floor or soles (1), so an arm
/// cannot pass through a leg
TiXmlElement inertiaBoxGeom(const mjModel& m, int b) {
  const std::array<double, 3> h = inertiaBox(m.body_mass[b], m.body_inertia + 3 * b);
  return parsed("<geom type=\"box\" group=\"1\" contype=\"2\" conaffinity=\"2\" pos=\"" +
                numbers(m.body_ipos + 3 * b, 3) + "\" quat=\"" + numbers(m.body_iquat + 4 * b, 4) +
                "\" size=\"" + num(h[0]) + " " + num(h[1]) + " " + num(h[2]) +
                "\" rgba=\"0.8 0.8 0.82 1\"/>");
}

/// the MJCF of the compiled model `m` (bodies, inertials, joints; it has no geoms or sites), every
/// number at full precision: MuJoCo 2.2's own mj_saveLastXML writes six digits, and writes no
/// inertial for a body whose mass came from the links fused into it
TiXmlDocument mjcfOfModel(const mjModel& m, const std::string& model_name) {
  TiXmlDocument doc;
  TiXmlElement* root = doc.InsertEndChild(TiXmlElement("mujoco"))->ToElement();
  root->SetAttribute("model", model_name.c_str());
  root->InsertEndChild(parsed("<compiler angle=\"radian\" inertiafromgeom=\"false\"/>"));
  std::vector<TiXmlElement*> element(static_cast<std::size_t>(m.nbody), nullptr);
  element[0] = root->InsertEndChild(TiXmlElement("worldbody"))->ToElement();
  for (int b = 1; b < m.nbody; ++b) {  // parents come before their children
    TiXmlElement body = parsed("<body name=\"" + std::string(mj_id2name(&m, mjOBJ_BODY, b)) +
                               "\" pos=\"" + numbers(m.body_pos + 3 * b, 3) + "\" quat=\"" +
                               numbers(m.body_quat + 4 * b, 4) + "\"/>");
    if (m.body_mass[b] > 0.0) {
      body.InsertEndChild(parsed("<inertial pos=\"" + numbers(m.body_ipos + 3 * b, 3) +
                                 "\" quat=\"" + numbers(m.body_iquat + 4 * b, 4) + "\" mass=\"" +
                                 formatNumber(m.body_mass[b]) + "\" diaginertia=\"" +
                                 numbers(m.body_inertia + 3 * b, 3) + "\"/>"));
      body.InsertEndChild(inertiaBoxGeom(m, b));
    }
    writeJoints(m, b, body);
    element[static_cast<std::size_t>(b)] =
        element[static_cast<std::size_t>(m.body_parentid[b])]->InsertEndChild(body)->ToElement();
  }
  return doc;
}

/// one motor per hinge, limited to the URDF's effort where it gives one; returns how many
/// are limited
int addMotors(TiXmlElement* root, const mjModel& m, const UrdfFacts& facts) {
  TiXmlElement* actuators = section(root, "actuator");
  int limited = 0;
  for (int j = 0; j < m.njnt; ++j) {
    if (m.jnt_type[j] != mjJNT_HINGE) continue;
    const std::string name = mj_id2name(&m, mjOBJ_JOINT, j);
    std::string motor = "<motor name=\"" + name + "\" joint=\"" + name + "\" gear=\"1\"";
    const auto it = facts.effort.find(name);
    if (it != facts.effort.end()) {
      motor +=
          " ctrllimited=\"true\" ctrlrange=\"" + num(-it->second) + " " + num(it->second) + "\"";
      ++limited;
    }
    actuators->InsertEndChild(parsed(motor + "/>"));
  }
  return limited;
}

/// the floor, its material and a light
void addWorld(TiXmlElement* root) {
  TiXmlElement* asset = section(root, "asset");
  asset->InsertEndChild(
      parsed("<texture name=\"owcomm_grid\" type=\"2d\" builtin=\"checker\" "
             "rgb1=\"0.82 0.84 0.86\" rgb2=\"0.62 0.64 0.66\" width=\"512\" "
             "height=\"512\"/>"));
  asset->InsertEndChild(
      parsed("<material name=\"owcomm_floor\" texture=\"owcomm_grid\" "
             "texrepeat=\"8 8\" reflectance=\"0.1\"/>"));
  TiXmlElement* world = section(root, "worldbody");
  TiXmlElement light = parsed(
      "<light name=\"owcomm_sun\" pos=\"0 -2 4\" dir=\"0 0.45 -0.9\" directional=\"true\" "
      "castshadow=\"true\" diffuse=\"0.8 0.8 0.8\"/>");
  TiXmlElement floor = parsed(std::string("<geom name=\"") + kUrdfFloorGeom +
                              "\" type=\"plane\" size=\"20 20 0.05\" material=\"owcomm_floor\" "
                              "condim=\"3\" friction=\"1 0.005 0.0001\"/>");
  if (world->FirstChild() != nullptr) {
    world->InsertBeforeChild(world->FirstChild(), floor);
    world->InsertBeforeChild(world->FirstChild(), light);
  } else {
    world->InsertEndChild(light);
    world->InsertEndChild(floor);
  }
}

}  // namespace

bool isUrdfFile(const fs::path& path) {
  return detail::rootElement(path) == "robot";
}

std::string simulationMjcfFromUrdf(const fs::path& path, std::vector<std::string>& notes) {
  // the URDF, ready for MuJoCo's importer
  TiXmlDocument urdf;
  if (!urdf.LoadFile(path.c_str())) {
    throw MjcfLoadError(path.string() + ":" + std::to_string(urdf.ErrorRow()) +
                        ": XML syntax error: " + urdf.ErrorDesc());
  }
  TiXmlElement* robot = urdf.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw MjcfLoadError(path.string() + ": expected the root element <robot> of a URDF");
  }
  const UrdfFacts facts = prepareUrdf(path, robot);

  // MuJoCo's import, as MJCF
  const MjModelPtr model = imported(path, printed(urdf));
  const char* name = robot->Attribute("name");
  TiXmlDocument doc = mjcfOfModel(*model, name != nullptr ? name : path.stem().string());
  TiXmlElement* root = doc.RootElement();

  // what the harness needs besides: the floor, motors, something to draw
  addWorld(root);
  const int limited = addMotors(root, *model, facts);
  int boxes = 0;
  for (int b = 1; b < model->nbody; ++b) boxes += model->body_mass[b] > 0.0 ? 1 : 0;
  notes.push_back(
      "compiled the URDF with MuJoCo's importer: " + std::to_string(facts.removed_elements) +
      " <visual>/<collision>/<mujoco> elements removed (no meshes), links on fixed "
      "joints fused into their parents, the free joint 'floating_base' added to the "
      "root link '" +
      facts.root_link + "'");
  notes.push_back("added the floor '" + std::string(kUrdfFloorGeom) + "', a motor per hinge (" +
                  std::to_string(limited) + " limited to the URDF's effort) and " +
                  std::to_string(boxes) + " inertia boxes for drawing (no collision, no mass)");
  return printed(doc);
}

}  // namespace ow::models
