// `owcomm inspect`: command line, dispatch by file type, text and JSON output.
#include "inspect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ow::cli {
namespace {

struct InspectArgs {
  std::string file;
  std::string base;
  std::vector<std::string> joints;
  bool json = false;
};

/// "x,y,z,qw,qx,qy,qz" → base pose; the quaternion is normalized
void parseBase(const std::string& text, Configuration& config) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--base: '" + item + "' is not a number");
    }
    if (!std::isfinite(v.back())) throw UsageError("--base: '" + item + "' is not finite");
  }
  if (v.size() != 7) {
    throw UsageError("--base: expected 7 numbers x,y,z,qw,qx,qy,qz, got " +
                     std::to_string(v.size()));
  }
  config.W_p_B = {v[0], v[1], v[2]};
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (!(q.norm() > 1e-9)) throw UsageError("--base: the quaternion has zero norm");
  config.W_q_B = q.normalized();
}

/// "NAME=VALUE" → (name, value)
std::pair<std::string, double> parseJoint(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError("--joint: expected NAME=VALUE, got '" + text + "'");
  }
  const std::string value = text.substr(eq + 1);
  double x = 0.0;
  try {
    std::size_t used = 0;
    x = std::stod(value, &used);
    if (used != value.size()) throw std::invalid_argument(value);
  } catch (const std::exception&) {
    throw UsageError("--joint: '" + value + "' is not a number (rad or m)");
  }
  if (!std::isfinite(x)) throw UsageError("--joint: '" + value + "' is not finite (rad or m)");
  return {text.substr(0, eq), x};
}

std::string fmt(double x, int precision = 9) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", precision, x);
  return buf;
}

std::string vec(const Eigen::Vector3d& v, int precision = 9) {
  return "(" + fmt(v.x(), precision) + ", " + fmt(v.y(), precision) + ", " + fmt(v.z(), precision) +
         ")";
}

/// deepest indentation of the tree: deeper links say their depth instead, so the text grows with
/// the number of links, not with their square
constexpr int kMaxIndent = 32;

/// One line of the tree: the link at `depth` (0 = a root), its mass and the joint moving it.
void printLink(const InspectLink& l, int depth, std::ostream& out) {
  out << std::string(2 + 2 * static_cast<std::size_t>(std::min(depth, kMaxIndent)), ' ');
  if (depth > kMaxIndent) out << "[depth " << depth << "] ";
  out << l.name << "  " << fmt(l.mass, 6) << " kg";
  if (!l.joint_type.empty() && l.parent >= 0) {
    out << "   <- " << (l.joint.empty() ? "(unnamed)" : l.joint) << " [" << l.joint_type;
    if (l.joint_type != "fixed" && l.joint_type != "free" && l.joint_type != "ball") {
      out << ", axis " << vec(l.axis, 3);
      if (l.limited) {
        out << ", " << fmt(l.lower, 4) << " .. " << fmt(l.upper, 4);
      } else {
        out << ", no limits";
      }
    }
    out << "]";
  }
  out << "\n";
}

/// The tree depth first from each root, children in file order: with an explicit stack, as the
/// depth is the input's (a chain of 100 000 links overflowed the recursion that was here).
void printTree(const InspectReport& r, std::ostream& out) {
  const int n = static_cast<int>(r.links.size());
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  std::vector<std::pair<int, int>> stack;  // (link, depth), the next on top
  for (int k = n - 1; k >= 0; --k) {
    const int parent = r.links[k].parent;
    if (parent >= 0 && parent < n) {
      children[parent].push_back(k);  // in reverse file order: popped in file order
    } else {
      stack.emplace_back(k, 0);
    }
  }
  while (!stack.empty()) {
    const auto [k, depth] = stack.back();
    stack.pop_back();
    printLink(r.links[k], depth, out);
    for (const int c : children[k]) stack.emplace_back(c, depth + 1);
  }
}

void printText(const InspectReport& r, std::ostream& out) {
  out << "robot: " << r.robot << "  (" << r.format << " via " << r.engine << ")\n"
      << "file: " << r.file << "\n"
      << "links: " << r.links.size() << ", joint coordinates: " << r.dof << "\n\n";
  printTree(r, out);
  out << "\ntotal mass: " << fmt(r.total_mass, 6) << " kg\n"
      << "CoM in W:            " << vec(r.W_p_M) << " m\n"
      << "CoM in base frame:   " << vec(r.B_p_M) << " m  (base: " << r.base_link << ")\n";
  if (!r.notes.empty()) {
    out << "\nnotes:\n";
    for (const std::string& n : r.notes) out << "  - " << n << "\n";
  }
}

void printJson(const InspectReport& r, std::ostream& out) {
  nlohmann::json links = nlohmann::json::array();
  for (const InspectLink& l : r.links) {
    nlohmann::json j = {{"name", l.name},
                        {"parent", l.parent >= 0 ? nlohmann::json(r.links[l.parent].name)
                                                 : nlohmann::json(nullptr)},
                        {"mass", l.mass}};
    if (l.parent >= 0) {
      j["joint"] = {{"name", l.joint},
                    {"type", l.joint_type},
                    {"axis", {l.axis.x(), l.axis.y(), l.axis.z()}}};
      if (l.limited) j["joint"]["limits"] = {l.lower, l.upper};
    }
    links.push_back(j);
  }
  const nlohmann::json doc = {{"file", r.file},
                              {"format", r.format},
                              {"engine", r.engine},
                              {"robot", r.robot},
                              {"dof", r.dof},
                              {"total_mass", r.total_mass},
                              {"base_link", r.base_link},
                              {"com_world", {r.W_p_M.x(), r.W_p_M.y(), r.W_p_M.z()}},
                              {"com_base", {r.B_p_M.x(), r.B_p_M.y(), r.B_p_M.z()}},
                              {"links", links},
                              {"notes", r.notes}};
  out << doc.dump(2) << "\n";
}

int runInspect(const InspectArgs& args) {
  try {
    Configuration config;
    if (!args.base.empty()) parseBase(args.base, config);
    for (const std::string& j : args.joints) config.joints.push_back(parseJoint(j));

    // the file type decides the engine
    const std::string ext = std::filesystem::path(args.file).extension().string();
    InspectReport report;
    if (ext == ".urdf") {
      report = inspectUrdf(args.file, config);
    } else if (ext == ".xml" || ext == ".mjcf") {
      report = inspectMjcf(args.file, config);
    } else {
      throw InputError(args.file + ": expected a .urdf (URDF) or .xml (MJCF) file");
    }
    if (args.json) {
      printJson(report, std::cout);
    } else {
      printText(report, std::cout);
    }
    return kOk;
  } catch (const UsageError& e) {
    std::cerr << "owcomm inspect: " << e.what() << "\n";
    return kUsageError;
  } catch (const InputError& e) {
    std::cerr << "owcomm inspect: " << e.what() << "\n";
    return kInputError;
  }
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Print the kinematic tree (joints, types, limits), per-link and total mass, and the CoM at\n"
      "a configuration (zero joints, identity base by default). A URDF goes through owcomm's\n"
      "kinematics, an MJCF (.xml) through MuJoCo, so the two descriptions of one robot can be\n"
      "compared. Warns about URDF traps (root-link mass, fixed-joint chains, rpy on inertials,\n"
      "links without <inertial>, continuous joints).\n"
      "Exit codes: 0 ok, 2 usage error (bad option, non-finite value, unknown joint), 3 input\n"
      "file error (missing, malformed, unsupported, over an input limit: docs/scenarios.md).");
  cmd->add_option("robot", args->file, "robot description: ROBOT.urdf or ROBOT.xml (MJCF)")
      ->required();
  cmd->add_option("--base", args->base,
                  "pose of the root link in W: x,y,z,qw,qx,qy,qz (m; unit quaternion w first)");
  cmd->add_option("--joint", args->joints, "joint position NAME=VALUE (rad or m); repeatable")
      ->expected(1)
      ->take_all();
  cmd->add_flag("--json", args->json, "print JSON instead of text");
  cmd->callback([args]() {
    const int code = runInspect(*args);
    if (code != kOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace ow::cli
