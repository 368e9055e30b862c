#include "mjcf_compat.hpp"

#include <tinyxml.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

namespace ow::cli {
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
    throw std::runtime_error(path + ":" + std::to_string(doc.ErrorRow()) +
                             ": XML syntax error: " + doc.ErrorDesc());
  }
  TiXmlElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Value()) != "mujoco") {
    throw std::runtime_error(path + ": expected the root element <mujoco>");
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

}  // namespace ow::cli
