// `owcomm robot new MODEL`: a first robot description of an MJCF, every key guessed from the
// model in its first keyframe (or qpos0) and each guess said so in a comment; what cannot be
// guessed is marked TODO, so `owcomm robot check` then names what is left to do.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "inspect.hpp"
#include "ow/models/urdf_import.hpp"
#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/robot_description.hpp"
#include "ow/sim/robot_spec.hpp"
#include "robot_cli.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace fs = std::filesystem;

std::string nameOf(const mjModel* m, int type, int id) {
  const char* n = id >= 0 ? mj_id2name(m, type, id) : nullptr;
  return n != nullptr ? n : "";
}

/// One key's value and why: "" = read off the model, else the comment written after it.
struct Guess {
  std::string value;
  std::string note;
};

/// What the model shows in its nominal posture.
class Guesser {
 public:
  explicit Guesser(const mjModel* m) : m_(m), d_(mj_makeData(m)) {
    if (m->nkey > 0) mj_resetDataKeyframe(m, d_, 0);
    mj_kinematics(m, d_);
    for (int g = 0; g < m->ngeom && floor_ < 0; ++g) {
      if (m->geom_type[g] == mjGEOM_PLANE && m->geom_bodyid[g] == 0) floor_ = g;
    }
  }
  ~Guesser() { mj_deleteData(d_); }
  Guesser(const Guesser&) = delete;
  Guesser& operator=(const Guesser&) = delete;

  int base() const {
    for (int b = 1; b < m_->nbody; ++b) {
      if (m_->body_jntnum[b] == 1 && m_->jnt_type[m_->body_jntadr[b]] == mjJNT_FREE) return b;
    }
    return -1;
  }

  Guess floor() const {
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_type[g] == mjGEOM_PLANE && m_->geom_bodyid[g] == 0) {
        const std::string n = nameOf(m_, mjOBJ_GEOM, g);
        if (!n.empty()) return {n, ""};
        return {"TODO", "the floor plane has no name: name it in the MJCF"};
      }
    }
    return {"TODO", "the model has no floor plane"};
  }

  /// The lowest leaf body on a side (+1 left, −1 right of the base, in its frame).
  int foot(int base, int side) const {
    int best = -1;
    double best_z = INFINITY;
    for (int b = base + 1; b < m_->nbody; ++b) {
      if (!inSubtree(b, base) || hasChild(b)) continue;
      if (side * lateral(base, b) <= 0.0) continue;
      if (d_->xpos[3 * b + 2] < best_z) best = b, best_z = d_->xpos[3 * b + 2];
    }
    return best;
  }

  Guess sole(int foot) const {
    int best = -1, best_box = -1;
    double z = INFINITY, z_box = INFINITY;
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] != foot) continue;
      if (!ow::scenarios::canTouchFloor(*m_, g, floor_)) continue;  // drawn, or a limb's
      const double bottom = d_->geom_xpos[3 * g + 2] - m_->geom_rbound[g];
      if (bottom < z) best = g, z = bottom;
      if (m_->geom_type[g] == mjGEOM_BOX && bottom < z_box) best_box = g, z_box = bottom;
    }
    if (best_box >= 0) return named(mjOBJ_GEOM, best_box, "the foot's lowest box geom");
    if (best >= 0) {
      const std::string n = nameOf(m_, mjOBJ_GEOM, best);
      return {"TODO", "the foot has no box geom (its lowest geom, " +
                          (n.empty() ? "unnamed geom " + std::to_string(best) : "'" + n + "'") +
                          ", is not a box): add a box sole under the foot"};
    }
    return {"TODO",
            "the foot body has no collision geom: set \"\" and give the box sole with "
            "sole_center and sole_half_size"};
  }

  /// The sensor of `type` at a site of `body` (or at `site` when ≥ 0; anywhere when both < 0).
  int sensor(int type, int body, int site) const {
    for (int s = 0; s < m_->nsensor; ++s) {
      if (m_->sensor_type[s] != type || m_->sensor_objtype[s] != mjOBJ_SITE) continue;
      const int at = m_->sensor_objid[s];
      if (site >= 0 ? at == site : body < 0 || m_->site_bodyid[at] == body) return s;
    }
    return -1;
  }

  Guess sensorGuess(int type, int body, int site, const char* what) const {
    const int s = sensor(type, body, site);
    if (s >= 0) return named(mjOBJ_SENSOR, s, "");
    return {"TODO", std::string("the model has no ") + what + " there: add one"};
  }

  /// The hinge nearest the foot (the foot body and up to two parents) whose axis is nearest `axis`
  /// (0 = x roll, 1 = y pitch) in the world.
  Guess ankle(int foot, int axis) const {
    int best = -1;
    double best_dot = 0.7;
    for (int b = foot, level = 0; b > 0 && level < 3; b = m_->body_parentid[b], ++level) {
      for (int j = m_->body_jntadr[b]; j < m_->body_jntadr[b] + m_->body_jntnum[b]; ++j) {
        if (m_->jnt_type[j] != mjJNT_HINGE) continue;
        const double dot = std::abs(d_->xaxis[3 * j + axis]);
        if (dot > best_dot) best = j, best_dot = dot;
      }
      if (best >= 0) break;
    }
    if (best < 0)
      return {"TODO", "no hinge about " + std::string(axis == 0 ? "x" : "y") +
                          " within two bodies of the foot"};
    return named(mjOBJ_JOINT, best,
                 "the hinge about " + std::string(axis == 0 ? "x" : "y") + " nearest the foot");
  }

  /// A hinge about y within three bodies below the base, on no leg, that is not an arm joint.
  Guess torso(int base, const std::set<int>& legs, const std::vector<std::string>& arms) const {
    const auto arm = [&](const std::string& n) {
      return std::any_of(arms.begin(), arms.end(),
                         [&](const std::string& p) { return ow::sim::globMatch(p, n); });
    };
    const auto depth = [&](int b) {
      int levels = 0;
      for (; b > 0 && b != base; b = m_->body_parentid[b]) ++levels;
      return b == base ? levels : 0;
    };
    for (int b = base + 1; b < m_->nbody; ++b) {
      if (depth(b) < 1 || depth(b) > 3 || legs.count(legRoot(base, b)) != 0) continue;
      for (int j = m_->body_jntadr[b]; j < m_->body_jntadr[b] + m_->body_jntnum[b]; ++j) {
        if (m_->jnt_type[j] == mjJNT_HINGE && std::abs(d_->xaxis[3 * j + 1]) > 0.7 &&
            !arm(nameOf(m_, mjOBJ_JOINT, j))) {
          return named(mjOBJ_JOINT, j, "the pitch hinge above the base");
        }
      }
    }
    return {"", "no torso pitch hinge found: the hip strategy has none"};
  }

  /// The first body under the base on the chain down to `b`.
  int legRoot(int base, int b) const {
    while (b > 0 && m_->body_parentid[b] != base) b = m_->body_parentid[b];
    return b;
  }

  std::vector<std::string> armPatterns() const {
    std::vector<std::string> out;
    const auto lower = [](std::string t) {
      for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return t;
    };
    // the word as the model spells it (SHOULDER, Shoulder, shoulder)
    for (const std::string word : {"shoulder", "elbow", "wrist", "arm", "hand"}) {
      for (int j = 0; j < m_->njnt; ++j) {
        const std::string name = nameOf(m_, mjOBJ_JOINT, j);
        const std::size_t at = lower(name).find(word);
        if (m_->jnt_type[j] == mjJNT_HINGE && at != std::string::npos) {
          out.push_back("*" + name.substr(at, word.size()) + "*");
          break;
        }
      }
    }
    return out;
  }

  Guess named(int type, int id, const std::string& why) const {
    const std::string n = nameOf(m_, type, id);
    if (n.empty()) return {"TODO", why + " (id " + std::to_string(id) + ") has no name"};
    return {n, why.empty() ? "" : "guessed: " + why};
  }

  const mjModel* model() const { return m_; }

 private:
  bool inSubtree(int b, int root) const {
    while (b > 0 && b != root) b = m_->body_parentid[b];
    return b == root;
  }
  bool hasChild(int b) const {
    for (int c = b + 1; c < m_->nbody; ++c) {
      if (m_->body_parentid[c] == b) return true;
    }
    return false;
  }
  /// y of body b in the base's frame
  double lateral(int base, int b) const {
    const mjtNum* R = d_->xmat + 9 * base;
    double y = 0.0;
    for (int k = 0; k < 3; ++k) y += R[3 * k + 1] * (d_->xpos[3 * b + k] - d_->xpos[3 * base + k]);
    return y;
  }

  const mjModel* m_;
  mjData* d_;
  int floor_ = -1;  ///< the floor plane geom (-1: none)
};

/// "key: value  # note"
void line(std::ostream& out, const std::string& indent, const std::string& key, const Guess& g) {
  out << indent << key << ": " << (g.value.empty() ? "\"\"" : g.value);
  if (!g.note.empty()) out << "  # " << g.note;
  out << "\n";
}

void writeFoot(std::ostream& out, const Guesser& g, int foot, const char* side) {
  const mjModel* m = g.model();
  out << "  " << side << ":\n";
  if (foot < 0) {
    out << "    body: TODO  # no leaf body on this side of the base\n";
    return;
  }
  line(out, "    ", "body", g.named(mjOBJ_BODY, foot, "the lowest body on this side"));
  line(out, "    ", "sole_geom", g.sole(foot));
  const int force = g.sensor(mjSENS_FORCE, foot, -1);
  const int site = force >= 0 ? m->sensor_objid[force] : -1;
  if (site < 0) {
    // the harness adds what a foot without an F/T sensor lacks (docs/robots.md)
    line(out, "    ", "ft_site", {"", "the foot has no force sensor: one is added at its origin"});
    line(out, "    ", "force_sensor", {"", "added at ft_site"});
    line(out, "    ", "torque_sensor", {"", "added at ft_site"});
    return;
  }
  line(out, "    ", "ft_site", g.named(mjOBJ_SITE, site, "the force sensor's site"));
  line(out, "    ", "force_sensor", g.sensorGuess(mjSENS_FORCE, foot, site, "force sensor"));
  line(out, "    ", "torque_sensor", g.sensorGuess(mjSENS_TORQUE, foot, site, "torque sensor"));
}

std::string describe(const mjModel* m, const fs::path& model_path, bool urdf) {
  const Guesser g(m);
  std::ostringstream out;
  const int base = g.base();
  out << "# A first robot description of " << model_path.filename().string()
      << ", written by `owcomm robot new`.\n"
      << "# Each `guessed:` comment says how a value was found; fix every TODO, then run\n"
      << "# `owcomm robot check` on this file (docs/robots.md explains each key).\n"
      << "name: " << model_path.stem().string() << "\n"
      << "model: " << model_path.string() << "\n";
  if (urdf) out << "urdf: " << model_path.string() << "  # the robot side reads the same URDF\n";
  line(out, "", "base_body",
       base >= 0 ? g.named(mjOBJ_BODY, base, "the body with the free joint")
                 : Guess{"TODO", "the model has no free joint: the robot must float"});
  line(out, "", "floor_geom", g.floor());
  const int left = base >= 0 ? g.foot(base, 1) : -1;
  const int right = base >= 0 ? g.foot(base, -1) : -1;
  out << "feet:\n";
  writeFoot(out, g, left, "left");
  writeFoot(out, g, right, "right");
  const int acc = g.sensor(mjSENS_ACCELEROMETER, -1, -1);
  out << "imu:\n";
  if (acc < 0) {
    out << "  site: TODO  # the model has no accelerometer: name the IMU site (and imu.body to "
           "have it added)\n"
        << "  accelerometer: \"\"  # added at the site\n"
        << "  gyro: \"\"  # added at the site\n"
        << "  orientation: \"\"  # added at the site\n";
  } else {
    const int site = m->sensor_objid[acc];
    line(out, "  ", "site", g.named(mjOBJ_SITE, site, "the accelerometer's site"));
    line(out, "  ", "accelerometer", g.named(mjOBJ_SENSOR, acc, ""));
    line(out, "  ", "gyro", g.sensorGuess(mjSENS_GYRO, -1, site, "gyro"));
    line(out, "  ", "orientation", g.sensorGuess(mjSENS_FRAMEQUAT, -1, site, "framequat sensor"));
  }
  out << "joints:\n";
  for (int axis : {1, 0}) {
    const Guess l = left >= 0 ? g.ankle(left, axis) : Guess{"TODO", ""};
    const Guess r = right >= 0 ? g.ankle(right, axis) : Guess{"TODO", ""};
    out << "  " << (axis == 1 ? "ankle_pitch" : "ankle_roll") << ": [" << l.value << ", " << r.value
        << "]" << (l.note.empty() ? "" : "  # " + l.note) << "\n";
  }
  const std::set<int> legs = {base >= 0 && left >= 0 ? g.legRoot(base, left) : -1,
                              base >= 0 && right >= 0 ? g.legRoot(base, right) : -1};
  const std::vector<std::string> arms = g.armPatterns();
  line(out, "  ", "torso_pitch", base >= 0 ? g.torso(base, legs, arms) : Guess{"", ""});
  out << "  arms: [";
  for (std::size_t i = 0; i < arms.size(); ++i) out << (i ? ", " : "") << '"' << arms[i] << '"';
  out << "]  # guessed: joint names with shoulder, elbow, wrist, arm or hand\n";
  if (urdf) {
    out << "posture: {}  # a URDF has no keyframe: qpos0's joint angles (set some here), the "
           "base moved onto the floor\n";
  } else {
    line(out, "", "keyframe",
         m->nkey > 0 ? g.named(mjOBJ_KEY, 0, "the model's first keyframe")
                     : Guess{"", "no keyframe: qpos0 is the nominal posture"});
  }
  out << "# com_height_m: measured in the nominal posture when not given\n";
  return out.str();
}

int newMain(const std::string& model_arg, const std::string& out_arg) {
  const fs::path model(model_arg);
  const ow::models::MjModelPtr m = loadModelForRobot(model, model_arg);
  // the model path as the description will read it: relative to the file's folder
  const fs::path folder =
      out_arg.empty() ? fs::current_path() : fs::absolute(out_arg).parent_path();
  const fs::path absolute = fs::absolute(model).lexically_normal();
  const fs::path relative = absolute.lexically_relative(folder);
  const bool shorter = !relative.empty() && relative.string().size() < absolute.string().size();
  const bool urdf = ow::models::isUrdfFile(model);
  const std::string text = describe(m.get(), shorter ? relative : absolute, urdf);
  if (out_arg.empty()) {
    std::cout << text;
    return kScenarioOk;
  }
  if (fs::exists(out_arg)) throw UsageError(out_arg + " exists; not overwritten");
  ow::scenarios::writeFileAtomically(out_arg, text);
  std::cerr << "wrote " << out_arg << "\n";
  return kScenarioOk;
}

}  // namespace

void addRobotNewCommand(CLI::App& robot) {
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = robot.add_subcommand(
      "new",
      "Write a first robot description of an MJCF or a URDF: every key guessed from the model "
      "in its first keyframe (a URDF: qpos0), each guess commented, what cannot be guessed "
      "marked TODO.");
  cmd->add_option("model", *model, "MJCF or URDF file")->required();
  cmd->add_option("-o,--out", *out, "the description to write (never overwritten); default stdout");
  cmd->footer("Exit codes: 0 ok, 2 usage error (--out exists), 3 the model cannot be loaded.");
  cmd->callback([model, out]() { runCommand("robot new", [&] { return newMain(*model, *out); }); });
}

}  // namespace ow::cli
