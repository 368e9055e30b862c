// MuJoCo-2.2-loadable copies of MJCF files written for newer MuJoCo or shipped without meshes.
#include "ow/models/mjcf_compat.hpp"

#include "mujoco_xml.hpp"
#include "ow/models/urdf_import.hpp"

#include <tinyxml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace ow::models {
namespace {

namespace fs = std::filesystem;

/// Calls visit(parent, child) for every element below `root`, depth first, without recursion
/// (the nesting is the input's); `visit` may remove `child` from `parent` and returns whether to
/// walk below it.
template <class Visit>
void forEachElement(TiXmlElement* root, const Visit& visit) {
  std::vector<TiXmlElement*> parents{root};
  while (!parents.empty()) {
    TiXmlElement* e = parents.back();
    parents.pop_back();
    TiXmlElement* c = e->FirstChildElement();
    while (c != nullptr) {
      TiXmlElement* next = c->NextSiblingElement();
      if (visit(e, c)) parents.push_back(c);
      c = next;
    }
  }
}

/// removes attributes MuJoCo 2.2 rejects from every element below `root`; counts them
void dropNewAttributes(TiXmlElement* root, int& count) {
  forEachElement(root, [&count](TiXmlElement*, TiXmlElement* c) {
    for (const char* a : {"actuatorfrcrange", "actuatorfrclimited"}) {
      if (c->Attribute(a) != nullptr) {
        c->RemoveAttribute(a);
        ++count;
      }
    }
    return true;
  });
}

using detail::formatNumber;

/// actuatorfrcrange of every named joint below `root` outside <default>, unless limited="false"
std::map<std::string, std::array<double, 2>> jointForceRanges(TiXmlElement* root) {
  std::map<std::string, std::array<double, 2>> ranges;
  forEachElement(root, [&ranges](TiXmlElement*, TiXmlElement* c) {
    if (std::string(c->Value()) == "default") return false;
    const char* name = c->Attribute("name");
    const char* range = c->Attribute("actuatorfrcrange");
    const char* limited = c->Attribute("actuatorfrclimited");
    if (std::string(c->Value()) != "joint" || name == nullptr || range == nullptr) return true;
    if (limited != nullptr && std::string(limited) == "false") return true;
    std::istringstream in(range);
    std::array<double, 2> r{};
    if (in >> r[0] >> r[1]) ranges[name] = r;
    return true;
  });
  return ranges;
}

/// Sets forcerange = actuatorfrcrange / gear on the one actuator driving each such joint (see
/// mujoco22Compatible); returns how many actuators got one.
int moveJointForceRanges(TiXmlElement* root) {
  const auto ranges = jointForceRanges(root);
  std::map<std::string, std::vector<TiXmlElement*>> actuators;  // by joint name
  for (TiXmlElement* section = root->FirstChildElement("actuator"); section != nullptr;
       section = section->NextSiblingElement("actuator")) {
    for (TiXmlElement* a = section->FirstChildElement(); a != nullptr;
         a = a->NextSiblingElement()) {
      if (const char* joint = a->Attribute("joint")) actuators[joint].push_back(a);
    }
  }
  int moved = 0;
  for (const auto& [joint, range] : ranges) {
    const auto it = actuators.find(joint);
    if (it == actuators.end() || it->second.size() != 1) continue;
    TiXmlElement* a = it->second.front();
    if (a->Attribute("forcerange") != nullptr) continue;
    const char* gear_text = a->Attribute("gear");
    const double gear = gear_text != nullptr ? std::abs(std::strtod(gear_text, nullptr)) : 1.0;
    if (!(gear > 0.0)) continue;
    a->SetAttribute("forcelimited", "true");
    a->SetAttribute("forcerange",
                    formatNumber(range[0] / gear) + " " + formatNumber(range[1] / gear));
    ++moved;
  }
  return moved;
}

/// removes geoms whose mesh is in `missing` from every element below `root`; counts them
void dropMeshGeoms(TiXmlElement* root, const std::set<std::string>& missing, int& count) {
  forEachElement(root, [&](TiXmlElement* parent, TiXmlElement* c) {
    const char* mesh = c->Attribute("mesh");
    if (std::string(c->Value()) == "geom" && mesh != nullptr && missing.count(mesh) != 0) {
      parent->RemoveChild(c);
      ++count;
      return false;
    }
    return true;
  });
}

}  // namespace

std::string mujoco22Compatible(const std::string& path, std::vector<std::string>& changes) {
  TiXmlDocument doc;
  if (!doc.LoadFile(path.c_str())) {
    throw MjcfLoadError(path + ":" + std::to_string(doc.ErrorRow()) +
                        ": XML syntax error: " + doc.ErrorDesc());
  }
  TiXmlElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Value()) != "mujoco") {
    throw MjcfLoadError(path + ": expected the root element <mujoco>");
  }

  // compiler: meshdir for finding meshes; autolimits as in MuJoCo ≥ 2.3
  fs::path meshdir = fs::path(path).parent_path();
  TiXmlElement* compiler = root->FirstChildElement("compiler");
  if (compiler != nullptr && compiler->Attribute("meshdir") != nullptr) {
    meshdir /= compiler->Attribute("meshdir");
  }
  if (compiler == nullptr) {
    root->InsertBeforeChild(root->FirstChild(), TiXmlElement("compiler"));
    compiler = root->FirstChildElement("compiler");
  }
  if (compiler->Attribute("autolimits") == nullptr) {
    compiler->SetAttribute("autolimits", "true");
    changes.push_back("set <compiler autolimits=\"true\"> (the default since MuJoCo 2.3)");
  }

  // mesh assets whose files are missing, and the geoms that use them
  std::set<std::string> missing;
  for (TiXmlElement* asset = root->FirstChildElement("asset"); asset != nullptr;
       asset = asset->NextSiblingElement("asset")) {
    TiXmlElement* m = asset->FirstChildElement("mesh");
    while (m != nullptr) {
      TiXmlElement* next = m->NextSiblingElement("mesh");
      const char* file = m->Attribute("file");
      if (file != nullptr && !fs::exists(meshdir / file)) {
        const char* name = m->Attribute("name");
        missing.insert(name != nullptr ? name : fs::path(file).stem().string());
        asset->RemoveChild(m);
      }
      m = next;
    }
  }
  if (!missing.empty()) {
    int geoms = 0;
    dropMeshGeoms(root, missing, geoms);
    changes.push_back("removed " + std::to_string(missing.size()) +
                      " mesh assets whose files are "
                      "missing and the " +
                      std::to_string(geoms) +
                      " geoms using them (masses from <inertial> are unaffected; a body whose "
                      "mass came from a mesh geom would lose it)");
  }
  const int moved = moveJointForceRanges(root);
  if (moved > 0) {
    changes.push_back("moved the actuatorfrcrange of " + std::to_string(moved) +
                      " joints (MuJoCo >= 2.3) onto their actuators as forcerange (divided by "
                      "the gear)");
  }
  int attributes = 0;
  dropNewAttributes(root, attributes);
  if (attributes > 0) {
    changes.push_back("dropped " + std::to_string(attributes) +
                      " actuatorfrcrange/actuatorfrclimited attributes (MuJoCo >= 2.3)");
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

namespace detail {

std::string formatNumber(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.17g", value);
  return buffer.data();
}

std::mutex& mujocoXmlMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string oneLine(std::string text) {
  for (char& c : text) c = (c == '\n') ? ' ' : c;
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

MjModelPtr loadFromMemoryLocked(const std::filesystem::path& path, const std::string& xml,
                                std::array<char, 1000>& error) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB of names: not on the stack
  mj_defaultVFS(vfs.get());
  if (xml.empty() || mj_makeEmptyFileVFS(vfs.get(), path.c_str(), static_cast<int>(xml.size()))) {
    std::snprintf(error.data(), error.size(), "cannot put the compatible copy into a VFS");
    return nullptr;
  }
  const int id = mj_findFileVFS(vfs.get(), path.c_str());
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());
  MjModelPtr model(
      mj_loadXML(path.c_str(), vfs.get(), error.data(), static_cast<int>(error.size())));
  mj_deleteVFS(vfs.get());
  return model;
}

std::string rootElement(const std::filesystem::path& path) {
  TiXmlDocument doc;
  if (!doc.LoadFile(path.c_str()) || doc.RootElement() == nullptr) return "";
  return doc.RootElement()->Value();
}

}  // namespace detail

namespace {

using detail::oneLine;

/// mj_loadXML of `xml` standing for the file `path`, holding the library's MuJoCo XML lock
MjModelPtr loadFromMemory(const std::filesystem::path& path, const std::string& xml,
                          std::array<char, 1000>& error) {
  const std::lock_guard<std::mutex> lock(detail::mujocoXmlMutex());
  return detail::loadFromMemoryLocked(path, xml, error);
}

/// mj_loadXML of the file `path`, holding the library's MuJoCo XML lock
MjModelPtr loadFile(const std::filesystem::path& path, std::array<char, 1000>& error) {
  const std::lock_guard<std::mutex> lock(detail::mujocoXmlMutex());
  return MjModelPtr(
      mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
}

}  // namespace

namespace {

/// The element named `name` (attribute) below `root` with tag `tag`, or null.
TiXmlElement* findNamed(TiXmlElement* root, const char* tag, const std::string& name) {
  TiXmlElement* found = nullptr;
  forEachElement(root, [&](TiXmlElement*, TiXmlElement* c) {
    if (found == nullptr && std::string(c->Value()) == tag && c->Attribute("name") != nullptr &&
        name == c->Attribute("name")) {
      found = c;
    }
    return found == nullptr;
  });
  return found;
}

/// `xml` parsed as one element; throws naming `path` and the text.
TiXmlElement parsedElement(const std::filesystem::path& path, const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error() || doc.RootElement() == nullptr) {
    throw MjcfLoadError(path.string() +
                        ": an edit of the robot description does not parse: " + xml);
  }
  return *doc.RootElement();
}

void applyEdit(const std::filesystem::path& path, TiXmlElement* root, const MjcfEdit& edit) {
  using Kind = MjcfEdit::Kind;
  if (edit.kind == Kind::kAddSensor || edit.kind == Kind::kAddKeyframe ||
      edit.kind == Kind::kAddContact) {
    const char* tag = edit.kind == Kind::kAddSensor     ? "sensor"
                      : edit.kind == Kind::kAddKeyframe ? "keyframe"
                                                        : "contact";
    TiXmlElement* section = root->FirstChildElement(tag);
    if (section == nullptr) section = root->InsertEndChild(TiXmlElement(tag))->ToElement();
    section->InsertEndChild(parsedElement(path, edit.xml));
    return;
  }
  if (edit.kind == Kind::kJointArmature) {
    forEachElement(root, [&](TiXmlElement*, TiXmlElement* c) {
      const char* type = c->Attribute("type");
      if (std::string(c->Value()) == "joint" && (type == nullptr || std::string(type) == "hinge") &&
          c->Attribute("armature") == nullptr) {
        c->SetAttribute("armature", formatNumber(edit.value).c_str());
      }
      return std::string(c->Value()) != "default";
    });
    return;
  }
  TiXmlElement* body = findNamed(root, "body", edit.body);
  if (body == nullptr) {
    throw MjcfLoadError(path.string() + ": the robot description edits body '" + edit.body +
                        "', which the model does not have");
  }
  if (edit.kind == Kind::kAddToBody) {
    body->InsertEndChild(parsedElement(path, edit.xml));
    return;
  }
  for (TiXmlElement* g = body->FirstChildElement("geom"); g != nullptr;
       g = g->NextSiblingElement("geom")) {
    g->SetAttribute("contype", "0");
    g->SetAttribute("conaffinity", "0");
  }
}

}  // namespace

std::string loadableMjcfText(const std::filesystem::path& path, std::vector<std::string>& notes) {
  if (!fs::is_regular_file(path)) throw MjcfLoadError(path.string() + ": no such file");
  if (isUrdfFile(path)) return simulationMjcfFromUrdf(path, notes);
  std::array<char, 1000> error{};
  MjModelPtr model = loadFile(path, error);
  if (model) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::vector<std::string> changes;
  std::string xml = mujoco22Compatible(path.string(), changes);
  notes.push_back("MuJoCo 2.2 could not load the file as is (" + oneLine(error.data()) +
                  "); loaded a compatible copy:");
  for (const std::string& c : changes) notes.push_back("compatible copy: " + c);
  return xml;
}

std::string editedMjcf(const std::filesystem::path& path, const std::string& text,
                       const std::vector<MjcfEdit>& edits) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error() || doc.RootElement() == nullptr) {
    throw MjcfLoadError(path.string() + ":" + std::to_string(doc.ErrorRow()) +
                        ": XML syntax error: " + doc.ErrorDesc());
  }
  for (const MjcfEdit& e : edits) applyEdit(path, doc.RootElement(), e);
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

std::string simulationText(const std::filesystem::path& path, const std::vector<MjcfEdit>& edits,
                           std::vector<std::string>& notes) {
  const std::string text = loadableMjcfText(path, notes);
  return edits.empty() ? text : editedMjcf(path, text, edits);
}

MjModelPtr loadMjcfText(const std::filesystem::path& path, const std::string& text) {
  std::array<char, 1000> error{};
  MjModelPtr model = loadFromMemory(path, text, error);
  if (!model) {
    throw MjcfLoadError(path.string() + ": MuJoCo cannot load it: " + oneLine(error.data()));
  }
  return model;
}

MjModelPtr loadMjcfCompatible(const std::filesystem::path& path, std::vector<std::string>& notes) {
  if (!fs::is_regular_file(path)) throw MjcfLoadError(path.string() + ": no such file");
  if (isUrdfFile(path)) {
    return loadMjcfText(path, simulationMjcfFromUrdf(path, notes));
  }
  std::array<char, 1000> error{};
  MjModelPtr model = loadFile(path, error);
  if (model) return model;
  const std::string first_error = oneLine(error.data());

  std::vector<std::string> changes;
  const std::string xml = mujoco22Compatible(path.string(), changes);
  error.fill('\0');
  model = loadFromMemory(path, xml, error);
  if (!model) {
    throw MjcfLoadError(path.string() + ": MuJoCo cannot load it: " + first_error +
                        " (a MuJoCo 2.2 compatible copy fails too: " + oneLine(error.data()) + ")");
  }
  notes.push_back("MuJoCo 2.2 could not load the file as is (" + first_error +
                  "); loaded a compatible copy:");
  for (const std::string& c : changes) notes.push_back("compatible copy: " + c);
  return model;
}

}  // namespace ow::models
