// checkRobotDescription(): every name of a robot description held against the compiled model,
// every problem collected (not only the first), each with the nearest names the model has.
#include <algorithm>
#include <cmath>
#include <set>

#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "ow/models/mjcf_to_urdf.hpp"
#include "ow/scenarios/robot_description.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "yaml_reader.hpp"

namespace ow::scenarios {

namespace {

using ow::sim::FootSpec;
using ow::sim::RobotSpec;

std::string nameOf(const mjModel& m, int type, int id) {
  const char* n = mj_id2name(&m, type, id);
  return n != nullptr ? n : "";
}

int count(const mjModel& m, int type) {
  switch (type) {
    case mjOBJ_BODY:
      return m.nbody;
    case mjOBJ_JOINT:
      return m.njnt;
    case mjOBJ_GEOM:
      return m.ngeom;
    case mjOBJ_SITE:
      return m.nsite;
    case mjOBJ_SENSOR:
      return m.nsensor;
    case mjOBJ_KEY:
      return m.nkey;
    default:
      return 0;
  }
}

/// "; the nearest: 'a', 'b', 'c'" among the model's objects of `type` accepted by `fits`; or
/// "; the model has none" / "; it has: …" when there are few.
std::string nearest(const mjModel& m, int type, const std::string& name,
                    const std::function<bool(int)>& fits) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (int i = 0; i < count(m, type); ++i) {
    const std::string n = nameOf(m, type, i);
    if (!n.empty() && fits(i)) ranked.emplace_back(editDistance(name, n), n);
  }
  if (ranked.empty()) return "; the model has none";
  std::sort(ranked.begin(), ranked.end());
  std::string out;
  for (std::size_t i = 0; i < std::min<std::size_t>(3, ranked.size()); ++i) {
    out += (out.empty() ? "" : ", ") + ("'" + ranked[i].second + "'");
  }
  return (ranked.size() <= 3 ? "; it has " : "; the nearest: ") + out;
}

/// The problems of one description, collected in key order.
class Checker {
 public:
  Checker(const RobotDescriptionFile& f, const mjModel& m) : f_(f), m_(m) {}

  std::vector<RobotProblem> problems;

  void problem(const std::string& key, const std::string& message) {
    const bool set = f_.locations.count(key) != 0;
    problems.push_back({f_.where(key), key, message + (set ? "" : " (the default; set the key)")});
  }

  /// The id of the object `key` names, of `type` and accepted by `fits` (else -1, reported).
  int require(
      const std::string& key, const std::string& name, int type, const char* what,
      const std::function<bool(int)>& fits = [](int) { return true; }) {
    const int id = mj_name2id(&m_, type, name.c_str());
    if (id >= 0 && fits(id)) return id;
    problem(key, std::string("expected ") + what + ", got " +
                     (id < 0 ? "'" + name + "', which the model does not have"
                             : "'" + name + "', which is not one") +
                     nearest(m_, type, name, fits));
    return -1;
  }

  void base() {
    const std::string& b = f_.spec.base_body;
    require("base_body", b, mjOBJ_BODY, "a body with a free joint", [&](int id) {
      return m_.body_jntnum[id] == 1 && m_.jnt_type[m_.body_jntadr[id]] == mjJNT_FREE;
    });
    require("floor_geom", f_.spec.floor_geom, mjOBJ_GEOM, "a plane geom",
            [&](int id) { return m_.geom_type[id] == mjGEOM_PLANE; });
  }

  void foot(int side) {
    const FootSpec& foot = f_.spec.feet[static_cast<std::size_t>(side)];
    const std::string k = side == 0 ? "feet.left." : "feet.right.";
    const int body = require(k + "body", foot.body, mjOBJ_BODY, "a body");
    const auto on_body = [&](const int* body_of) {
      return [=](int id) { return body < 0 || body_of[id] == body; };
    };
    const int sole = require(k + "sole_geom", foot.sole_geom, mjOBJ_GEOM, "a geom of the foot body",
                             on_body(m_.geom_bodyid));
    if (sole >= 0 && m_.geom_type[sole] != mjGEOM_BOX) {
      problem(k + "sole_geom",
              "expected a box geom, got a " + geomTypeName(m_.geom_type[sole]) + " '" +
                  foot.sole_geom +
                  "': the harness stands the robot on a rectangular sole (its CoP and support "
                  "polygon), which a capsule or a sphere does not have; add a box geom under the "
                  "foot (the soles of most humanoids are flat)");
    }
    const int site = require(k + "ft_site", foot.ft_site, mjOBJ_SITE, "a site of the foot body",
                             on_body(m_.site_bodyid));
    sensorAt(k + "force_sensor", foot.force_sensor, mjSENS_FORCE, "a force sensor", site);
    sensorAt(k + "torque_sensor", foot.torque_sensor, mjSENS_TORQUE, "a torque sensor", site);
  }

  void imu() {
    const ow::sim::ImuMountSpec& imu = f_.spec.imu;
    if (!imu.body.empty()) require("imu.body", imu.body, mjOBJ_BODY, "a body");
    const int site = require("imu.site", imu.site, mjOBJ_SITE, "a site");
    if (site < 0) return;  // its sensors "" were not added: the site is the problem
    sensorAt("imu.accelerometer", imu.accelerometer, mjSENS_ACCELEROMETER, "an accelerometer",
             site);
    sensorAt("imu.gyro", imu.gyro, mjSENS_GYRO, "a gyro", site);
    sensorAt("imu.orientation", imu.orientation, mjSENS_FRAMEQUAT, "a framequat sensor", site);
  }

  void joints(RobotFacts& facts) {
    const ow::sim::JointGroups& g = f_.spec.joints;
    const auto hinge = [&](int id) { return m_.jnt_type[id] == mjJNT_HINGE; };
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string side = k == 0 ? "[0]" : "[1]";
      if (require("joints.ankle_pitch" + side, g.ankle_pitch[k], mjOBJ_JOINT, "a hinge joint",
                  hinge) >= 0) {
        facts.groups["ankle_pitch"].push_back(g.ankle_pitch[k]);
      }
      if (require("joints.ankle_roll" + side, g.ankle_roll[k], mjOBJ_JOINT, "a hinge joint",
                  hinge) >= 0) {
        facts.groups["ankle_roll"].push_back(g.ankle_roll[k]);
      }
    }
    if (!g.torso_pitch.empty() &&
        require("joints.torso_pitch", g.torso_pitch, mjOBJ_JOINT, "a hinge joint", hinge) >= 0) {
      facts.groups["torso_pitch"].push_back(g.torso_pitch);
    }
    arms(facts, hinge);
  }

  void arms(RobotFacts& facts, const std::function<bool(int)>& hinge) {
    const ow::sim::JointGroups& g = f_.spec.joints;
    std::set<std::string> special(g.ankle_pitch.begin(), g.ankle_pitch.end());
    special.insert(g.ankle_roll.begin(), g.ankle_roll.end());
    std::vector<std::string>& arms = facts.groups["arms"];
    std::vector<std::string>& legs = facts.groups["legs"];
    for (std::size_t i = 0; i < g.arms.size(); ++i) {
      bool matched = false;
      for (int j = 0; j < m_.njnt; ++j) {
        matched =
            matched || (hinge(j) && ow::sim::globMatch(g.arms[i], nameOf(m_, mjOBJ_JOINT, j)));
      }
      if (!matched) {
        problem(item("joints.arms", i), "expected a pattern matching a hinge joint, got '" +
                                            g.arms[i] + "', which matches none" +
                                            nearest(m_, mjOBJ_JOINT, g.arms[i], hinge));
      }
    }
    for (int j = 0; j < m_.njnt; ++j) {
      if (!hinge(j)) continue;
      const std::string n = nameOf(m_, mjOBJ_JOINT, j);
      const bool arm = std::any_of(g.arms.begin(), g.arms.end(),
                                   [&](const std::string& p) { return ow::sim::globMatch(p, n); });
      if (arm) {
        arms.push_back(n);
      } else if (special.count(n) == 0 && n != g.torso_pitch) {
        legs.push_back(n);
      }
      ++facts.hinge_count;
      if (!hasMotor(j)) {
        problem("model",
                "expected a motor on every hinge joint (the harness drives each with "
                "one), got none on '" +
                    n + "'");
      }
    }
  }

  void keyframe() {
    if (f_.spec.keyframe.empty()) return;
    require("keyframe", f_.spec.keyframe, mjOBJ_KEY, "a keyframe");
  }

  /// every joint of the posture a hinge of the model
  void posture() {
    for (const auto& [joint, angle] : f_.spec.posture) {
      require("posture." + joint, joint, mjOBJ_JOINT, "a hinge joint",
              [&](int id) { return m_.jnt_type[id] == mjJNT_HINGE; });
    }
  }

 private:
  void sensorAt(const std::string& key, const std::string& name, int type, const char* what,
                int site) {
    require(key, name, mjOBJ_SENSOR, what, [&](int id) {
      return m_.sensor_type[id] == type &&
             (site < 0 || (m_.sensor_objtype[id] == mjOBJ_SITE && m_.sensor_objid[id] == site));
    });
  }

  bool hasMotor(int joint) const {
    for (int a = 0; a < m_.nu; ++a) {
      if (m_.actuator_trntype[a] == mjTRN_JOINT && m_.actuator_trnid[2 * a] == joint) return true;
    }
    return false;
  }

  static std::string geomTypeName(int type) {
    static const char* const names[] = {"plane",     "hfield",   "sphere", "capsule",
                                        "ellipsoid", "cylinder", "box",    "mesh"};
    return type >= 0 && type < 8 ? names[type] : "geom of type " + std::to_string(type);
  }

  const RobotDescriptionFile& f_;
  const mjModel& m_;
};

/// The model's data in the nominal posture (keyframe or qpos0), its positions computed.
struct PostureData {
  PostureData(const mjModel& m, const std::string& keyframe) : d(mj_makeData(&m)) {
    const int key = keyframe.empty() ? -1 : mj_name2id(&m, mjOBJ_KEY, keyframe.c_str());
    if (key >= 0) {
      mj_resetDataKeyframe(&m, d, key);
    } else {
      mj_resetData(&m, d);
    }
    mj_kinematics(&m, d);
    mj_comPos(&m, d);
  }
  ~PostureData() { mj_deleteData(d); }
  PostureData(const PostureData&) = delete;
  PostureData& operator=(const PostureData&) = delete;
  mjData* d;
};

}  // namespace

bool canTouchFloor(const mjModel& m, int g, int floor) noexcept {
  const int contype = floor >= 0 ? m.geom_contype[floor] : 1;
  const int conaffinity = floor >= 0 ? m.geom_conaffinity[floor] : 1;
  return (m.geom_contype[g] & conaffinity) != 0 || (contype & m.geom_conaffinity[g]) != 0;
}

double soleBottom(const mjModel& m, const mjData* d, int g) {
  const mjtNum* R = d->geom_xmat + 9 * g;
  const mjtNum* s = m.geom_size + 3 * g;
  return d->geom_xpos[3 * g + 2] -
         (std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2]);
}

double standingComHeight(const mjModel& model, const RobotSpec& spec) {
  const PostureData p(model, spec.keyframe);
  const int base = mj_name2id(&model, mjOBJ_BODY, spec.base_body.c_str());
  double soles = 0.0;
  for (const FootSpec& f : spec.feet) {
    soles += 0.5 * soleBottom(model, p.d, mj_name2id(&model, mjOBJ_GEOM, f.sole_geom.c_str()));
  }
  return p.d->subtree_com[3 * base + 2] - soles;
}

ow::RobotModel loadRobotSideModel(const RobotDescriptionFile& file, const mjModel& model) {
  if (!file.urdf.empty()) {
    try {
      return ow::loadUrdfFile(file.urdfPath().string());
    } catch (const std::exception& e) {
      throw ScenarioError(file.where("urdf") + ": urdf: " + e.what());
    }
  }
  try {
    return ow::loadUrdfString(ow::models::mjcfToUrdf(model), file.modelPath().string() + " (URDF)");
  } catch (const std::exception& e) {
    throw ScenarioError(file.where("model") +
                        ": model: the robot-side URDF cannot be converted "
                        "from it: " +
                        e.what() + " (give one with `urdf:`)");
  }
}

std::vector<RobotProblem> checkRobotSideModel(const RobotDescriptionFile& file,
                                              const ow::RobotModel& robot) {
  std::vector<RobotProblem> problems;
  const std::string source = file.urdf.empty() ? "the URDF converted from the model" : file.urdf;
  const auto need = [&](const std::string& key, const std::string& link, const char* what) {
    if (robot.linkIndex(link) >= 0) return;
    problems.push_back({file.where(key), key,
                        "expected " + std::string(what) + " '" + link + "' to be a link of " +
                            source + ", which has no such link"});
  };
  if (robot.links.empty() || robot.links.front().name != file.spec.base_body) {
    problems.push_back({file.where("base_body"), "base_body",
                        "expected the root link of " + source + " to be '" + file.spec.base_body +
                            "', got '" + (robot.links.empty() ? "" : robot.links.front().name) +
                            "'"});
  }
  need("feet.left.body", file.spec.feet[0].body, "the left foot");
  need("feet.right.body", file.spec.feet[1].body, "the right foot");
  need("imu.site", file.spec.imu.site, "the IMU site");
  return problems;
}

std::vector<RobotProblem> checkRobotDescription(const RobotDescriptionFile& file,
                                                const mjModel& model, RobotFacts* facts) {
  Checker c(file, model);
  RobotFacts found;
  c.base();
  c.foot(0);
  c.foot(1);
  c.imu();
  c.joints(found);
  c.keyframe();
  c.posture();
  if (!c.problems.empty() || facts == nullptr) return c.problems;
  const RobotSpec& spec = file.spec;
  found.mass = model.body_subtreemass[mj_name2id(&model, mjOBJ_BODY, spec.base_body.c_str())];
  found.measured_com_height = standingComHeight(model, spec);
  found.com_height = std::isnan(spec.com_height) ? found.measured_com_height : spec.com_height;
  found.gain_scale = std::isnan(spec.gain_scale)
                         ? ow::sim::autoGainScale(found.mass, found.com_height)
                         : spec.gain_scale;
  for (std::size_t i = 0; i < 2; ++i) {
    const int g = mj_name2id(&model, mjOBJ_GEOM, spec.feet[i].sole_geom.c_str());
    found.sole_size[i] = {2.0 * model.geom_size[3 * g], 2.0 * model.geom_size[3 * g + 1]};
  }
  *facts = found;
  return c.problems;
}

}  // namespace ow::scenarios
