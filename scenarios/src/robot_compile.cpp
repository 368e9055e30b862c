// compileRobot(): a robot description's model as the harness runs it: loaded (through its
// MuJoCo 2.2 copy when needed), with what the description asks the harness to add (box soles,
// ankle F/T sites and sensors, IMU sensors, rotor inertia), every added name written back into
// the description's names.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "ow/estimator/input_limits.hpp"
#include "ow/scenarios/robot_description.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/sim/world.hpp"

namespace ow::scenarios {
namespace {

using Edit = ow::models::MjcfEdit;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", v);
  return buffer;
}

/// Half extents (body frame, axis-aligned) of geom g: exact for spheres and boxes, the bounding
/// sphere otherwise.
std::array<double, 3> halfExtents(const mjModel& m, int g) {
  const mjtNum* s = m.geom_size + 3 * g;
  if (m.geom_type[g] == mjGEOM_SPHERE) return {s[0], s[0], s[0]};
  if (m.geom_type[g] != mjGEOM_BOX) return {m.geom_rbound[g], m.geom_rbound[g], m.geom_rbound[g]};
  mjtNum R[9];
  mju_quat2Mat(R, m.geom_quat + 4 * g);
  std::array<double, 3> h{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) h[i] += std::abs(R[3 * i + k]) * s[k];
  }
  return h;
}

/// The box sole element: centre and half sizes (m, body frame), no mass.
std::string soleBox(const std::string& name, const std::array<double, 3>& c,
                    const std::array<double, 3>& h) {
  return "<geom name=\"" + name + "\" type=\"box\" density=\"0\" pos=\"" + num(c[0]) + " " +
         num(c[1]) + " " + num(c[2]) + "\" size=\"" + num(h[0]) + " " + num(h[1]) + " " +
         num(h[2]) + "\" rgba=\"0.25 0.25 0.25 1\"/>";
}

/// The box sole the description gives for `foot` (sole_half_size non-zero).
void addGivenSole(const ow::sim::FootSpec& foot, const std::string& name, std::vector<Edit>& edits,
                  std::string& note) {
  const std::array<double, 3>& h = foot.sole_half_size;
  edits.push_back({Edit::Kind::kNoBodyCollisions, foot.body, "", 0.0});
  edits.push_back({Edit::Kind::kAddToBody, foot.body, soleBox(name, foot.sole_center, h), 0.0});
  note = "added the box sole '" + name + "' (" + num(2 * h[0]) + " × " + num(2 * h[1]) +
         " m) the description gives to '" + foot.body + "'";
}

/// A box sole around the geoms of `body` that can touch the floor `floor` (their lowest points
/// its bottom face, 1 cm thick, no mass), theirs switched off; false when the body has none.
bool addSole(const mjModel& m, int body, int floor, const std::string& name,
             std::vector<Edit>& edits, std::string& note) {
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  int count = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] != body || !canTouchFloor(m, g, floor)) continue;
    const std::array<double, 3> h = halfExtents(m, g);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.geom_pos[3 * g + k] - h[k]);
      hi[k] = std::max(hi[k], m.geom_pos[3 * g + k] + h[k]);
    }
    ++count;
  }
  if (count == 0) return false;
  const double thickness = 0.01;
  const std::string body_name = mj_id2name(&m, mjOBJ_BODY, body);
  edits.push_back({Edit::Kind::kNoBodyCollisions, body_name, "", 0.0});
  edits.push_back(
      {Edit::Kind::kAddToBody, body_name,
       soleBox(name, {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), lo[2] + 0.5 * thickness},
               {0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 0.5 * thickness}),
       0.0});
  note = "added the box sole '" + name + "' (" + num(hi[0] - lo[0]) + " × " + num(hi[1] - lo[1]) +
         " m) around the " + std::to_string(count) + " collision geoms of '" + body_name +
         "', theirs switched off";
  return true;
}

/// `name` = the added sensor's name when empty, with its edit.
void addSensor(std::string& name, const std::string& added, const std::string& element,
               std::vector<Edit>& edits, std::vector<std::string>& notes) {
  if (!name.empty()) return;
  name = added;
  edits.push_back({Edit::Kind::kAddSensor, "", element, 0.0});
  notes.push_back("added the sensor " + element);
}

void addFoot(const mjModel& m, ow::sim::FootSpec& foot, int floor, const std::string& side,
             std::vector<Edit>& edits, std::vector<std::string>& notes) {
  const int body = mj_name2id(&m, mjOBJ_BODY, foot.body.c_str());
  if (body < 0) return;  // the check names it
  std::string note;
  const std::string sole = "owcomm_" + side + "_sole";
  const bool given = foot.sole_half_size != std::array<double, 3>{0.0, 0.0, 0.0};
  if (foot.sole_geom.empty() && given) addGivenSole(foot, sole, edits, note);
  if (foot.sole_geom.empty() && (given || addSole(m, body, floor, sole, edits, note))) {
    foot.sole_geom = sole;
    notes.push_back(note);
  }
  if (foot.ft_site.empty()) {
    foot.ft_site = "owcomm_" + side + "_ft";
    edits.push_back({Edit::Kind::kAddToBody, foot.body,
                     "<site name=\"" + foot.ft_site + "\" pos=\"0 0 0\" size=\"0.01\"/>", 0.0});
    notes.push_back("added the F/T site '" + foot.ft_site + "' at the origin of '" + foot.body +
                    "'");
  }
  // sensors only at a site there is (else the check names the site, not MuJoCo the sensor)
  const bool site = foot.ft_site.rfind("owcomm_", 0) == 0 ||
                    mj_name2id(&m, mjOBJ_SITE, foot.ft_site.c_str()) >= 0;
  if (!site) return;
  const std::string at = "site=\"" + foot.ft_site + "\"/>";
  addSensor(foot.force_sensor, "owcomm_" + side + "_force",
            "<force name=\"owcomm_" + side + "_force\" " + at, edits, notes);
  addSensor(foot.torque_sensor, "owcomm_" + side + "_torque",
            "<torque name=\"owcomm_" + side + "_torque\" " + at, edits, notes);
}

/// The IMU's sensors the description leaves "" at the site named by `at`.
void addImuSensors(ow::sim::ImuMountSpec& imu, const std::string& at, std::vector<Edit>& edits,
                   std::vector<std::string>& notes) {
  addSensor(imu.accelerometer, "owcomm_imu_acc", "<accelerometer name=\"owcomm_imu_acc\" " + at,
            edits, notes);
  addSensor(imu.gyro, "owcomm_imu_gyro", "<gyro name=\"owcomm_imu_gyro\" " + at, edits, notes);
  addSensor(imu.orientation, "owcomm_imu_quat",
            "<framequat name=\"owcomm_imu_quat\" objtype=\"site\" objname=\"" + imu.site + "\"/>",
            edits, notes);
}

/// The edits of `spec` against the model as loaded; fills the added names into `spec`.
std::vector<Edit> addedParts(const mjModel& m, ow::sim::RobotSpec& spec,
                             std::vector<std::string>& notes) {
  std::vector<Edit> edits;
  const int floor = mj_name2id(&m, mjOBJ_GEOM, spec.floor_geom.c_str());
  addFoot(m, spec.feet[0], floor, "left", edits, notes);
  addFoot(m, spec.feet[1], floor, "right", edits, notes);
  ow::sim::ImuMountSpec& imu = spec.imu;
  const bool on_body = mj_name2id(&m, mjOBJ_BODY, imu.body.c_str()) >= 0;  // else the check says
  const bool add_site = on_body && mj_name2id(&m, mjOBJ_SITE, imu.site.c_str()) < 0;
  if (add_site) {
    const std::array<double, 3>& p = imu.site_pos;
    edits.push_back({Edit::Kind::kAddToBody, imu.body,
                     "<site name=\"" + imu.site + "\" pos=\"" + num(p[0]) + " " + num(p[1]) + " " +
                         num(p[2]) + "\" size=\"0.01\" rgba=\"1 0.5 0 1\"/>",
                     0.0});
    notes.push_back("added the IMU site '" + imu.site + "' to '" + imu.body + "'");
  }
  // sensors only at a site there is (else the check names the site, not MuJoCo the sensor)
  const bool site = add_site || mj_name2id(&m, mjOBJ_SITE, imu.site.c_str()) >= 0;
  const std::string at = "site=\"" + imu.site + "\"/>";
  if (site) addImuSensors(imu, at, edits, notes);
  if (spec.joint_armature > 0.0) {
    edits.push_back({Edit::Kind::kJointArmature, "", "", spec.joint_armature});
    notes.push_back("gave every hinge without an armature " + num(spec.joint_armature) +
                    " kg m² of rotor inertia");
  }
  return edits;
}

/// how long a posture settles on its soles before it becomes the keyframe (s)
constexpr double kSettleSeconds = 1.0;

/// Lets the robot in `d` settle on its soles for kSettleSeconds, rigid: its hinges held where
/// they are (a huge rotor inertia, and reset after every step), only the free joint at
/// `free_qpos` (the first, as a floating base's) moving and only the soles colliding; leaves the
/// settled state in `d` at rest.
void settle(const mjModel& model, const ow::sim::RobotSpec& spec, int free_qpos, mjData* d) {
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_copyModel(nullptr, &model), mj_deleteModel);
  std::set<int> soles;
  for (const ow::sim::FootSpec& f : spec.feet) {
    soles.insert(mj_name2id(m.get(), mjOBJ_GEOM, f.sole_geom.c_str()));
  }
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, spec.floor_geom.c_str());
  for (int g = 0; g < m->ngeom; ++g) {
    if (g != floor && soles.count(g) == 0) m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  }
  // rigid joints: a rotor inertia that makes their accelerations (and the base's reaction to
  // them) vanish; resetting them after each step alone would let the base react to falling limbs
  for (int v = 6; v < m->nv; ++v) m->dof_armature[v] = 1e4;
  const std::vector<mjtNum> held(d->qpos + free_qpos + 7, d->qpos + m->nq);
  const int steps = static_cast<int>(kSettleSeconds / m->opt.timestep);
  for (int k = 0; k < steps; ++k) {
    mj_step(m.get(), d);
    std::copy(held.begin(), held.end(), d->qpos + free_qpos + 7);
    std::fill(d->qvel + 6, d->qvel + m->nv, 0.0);
  }
  mju_zero(d->qvel, m->nv);
  mj_kinematics(m.get(), d);
}

/// settle() of the robot placed in `d`, kept if the base turned less than 0.02 rad doing so;
/// else (it tipped: its CoM is not over its soles) the placement is restored. Says which.
std::string settledOrPlaced(const mjModel& m, const ow::sim::RobotSpec& spec, mjData* d) {
  const std::vector<mjtNum> placed(d->qpos, d->qpos + m.nq);
  settle(m, spec, 0, d);
  mjtNum turn[3];
  mju_subQuat(turn, d->qpos + 3, placed.data() + 3);
  if (mju_norm3(turn) < 0.02) {
    return "settled for " + num(kSettleSeconds) + " s on its soles with the joints held";
  }
  std::copy(placed.begin(), placed.end(), d->qpos);
  mj_kinematics(&m, d);
  return "left as placed: settling tipped it by " + num(mju_norm3(turn)) +
         " rad (is its CoM over its soles?)";
}

/// The keyframe of spec.posture (kPostureKeyframe): qpos0 with the posture's hinges (others,
/// and names the model lacks, are left to the check), the base's free joint moved in z until the
/// lower sole's lowest corner is on the floor. Sets spec.keyframe to it.
Edit postureKeyframe(const mjModel& m, ow::sim::RobotSpec& spec, std::vector<std::string>& notes) {
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(&m), mj_deleteData);
  mj_resetData(&m, d.get());
  for (const auto& [joint, angle] : spec.posture) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, joint.c_str());
    if (j >= 0 && m.jnt_type[j] == mjJNT_HINGE) d->qpos[m.jnt_qposadr[j]] = angle;
  }
  // the base's free joint, and how far the lower sole is above the floor
  const int base = mj_name2id(&m, mjOBJ_BODY, spec.base_body.c_str());
  const int free = base >= 0 && m.body_jntnum[base] > 0 ? m.body_jntadr[base] : -1;
  const int floor = mj_name2id(&m, mjOBJ_GEOM, spec.floor_geom.c_str());
  mj_kinematics(&m, d.get());
  double lowest = INFINITY;
  for (const ow::sim::FootSpec& f : spec.feet) {
    const int g = mj_name2id(&m, mjOBJ_GEOM, f.sole_geom.c_str());
    if (g >= 0) lowest = std::min(lowest, soleBottom(m, d.get(), g));
  }
  double lift = 0.0;
  if (free >= 0 && m.jnt_type[free] == mjJNT_FREE && std::isfinite(lowest)) {
    lift = (floor >= 0 ? d->geom_xpos[3 * floor + 2] : 0.0) - lowest;
    d->qpos[m.jnt_qposadr[free] + 2] += lift;
  }
  const double placed = d->qpos[m.jnt_qposadr[std::max(free, 0)] + 2];
  std::string settled = "not settled: the base is not the first free joint";
  if (free >= 0 && m.jnt_type[free] == mjJNT_FREE && m.jnt_qposadr[free] == 0) {
    settled = settledOrPlaced(m, spec, d.get());
  }
  std::string qpos;
  for (int i = 0; i < m.nq; ++i) qpos.append(i ? " " : "").append(num(d->qpos[i]));
  spec.keyframe = ow::sim::kPostureKeyframe;
  notes.push_back("added the keyframe '" + spec.keyframe +
                  "': " + std::to_string(spec.posture.size()) +
                  " joint angles of `posture`, the base " + (lift >= 0.0 ? "raised " : "lowered ") +
                  num(std::abs(lift)) + " m onto the floor, then " + settled + " (" +
                  num(1e3 * (d->qpos[m.jnt_qposadr[std::max(free, 0)] + 2] - placed)) + " mm)");
  return {Edit::Kind::kAddKeyframe, "",
          "<key name=\"" + spec.keyframe + "\" qpos=\"" + qpos + "\"/>", 0.0};
}

/// `<exclude>` edits for the body pairs whose geoms touch in the nominal posture (neither the
/// world's): shapes that overlap where the robot stands (a URDF import's inertia boxes at the
/// hips) would push it apart from the first tick; every other self-contact stays.
std::vector<Edit> selfContactExcludes(const mjModel& m, const ow::sim::RobotSpec& spec,
                                      std::vector<std::string>& notes) {
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(&m), mj_deleteData);
  const int key = mj_name2id(&m, mjOBJ_KEY, spec.keyframe.c_str());
  key >= 0 ? mj_resetDataKeyframe(&m, d.get(), key) : mj_resetData(&m, d.get());
  mj_forward(&m, d.get());
  std::set<std::pair<int, int>> pairs;
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m.geom_bodyid[d->contact[c].geom1], b2 = m.geom_bodyid[d->contact[c].geom2];
    if (b1 != 0 && b2 != 0 && b1 != b2) pairs.insert({std::min(b1, b2), std::max(b1, b2)});
  }
  std::vector<Edit> edits;
  std::string names;
  for (const auto& [b1, b2] : pairs) {
    const std::string n1 = mj_id2name(&m, mjOBJ_BODY, b1), n2 = mj_id2name(&m, mjOBJ_BODY, b2);
    edits.push_back(
        {Edit::Kind::kAddContact, "", "<exclude body1=\"" + n1 + "\" body2=\"" + n2 + "\"/>", 0.0});
    names.append(names.empty() ? "" : ", ").append(n1 + "–" + n2);
  }
  if (!edits.empty()) {
    notes.push_back("excluded the contacts of the " + std::to_string(edits.size()) +
                    " body pairs that touch in the nominal posture: " + names);
  }
  return edits;
}

}  // namespace

CompiledRobot compileRobot(const RobotDescriptionFile& file) {
  CompiledRobot c;
  c.file = file;
  const std::filesystem::path path = file.modelPath();
  try {
    ow::sim::readSimulationModelFile(path);  // size and nesting first
    const std::string text = ow::models::loadableMjcfText(path, c.notes);
    c.model = ow::models::loadMjcfText(path, text);
    c.edits = addedParts(*c.model, c.file.spec, c.notes);
    if (!c.edits.empty()) {
      c.model = ow::models::loadMjcfText(path, ow::models::editedMjcf(path, text, c.edits));
    }
    // the posture's keyframe needs the soles, so it is added to the edited model
    if (c.file.spec.posture_given) {
      c.edits.push_back(postureKeyframe(*c.model, c.file.spec, c.notes));
      c.model = ow::models::loadMjcfText(path, ow::models::editedMjcf(path, text, c.edits));
    }
    // and the self-contacts of that posture need it
    const std::vector<Edit> excludes = selfContactExcludes(*c.model, c.file.spec, c.notes);
    if (!excludes.empty()) {
      c.edits.insert(c.edits.end(), excludes.begin(), excludes.end());
      c.model = ow::models::loadMjcfText(path, ow::models::editedMjcf(path, text, c.edits));
    }
  } catch (const std::exception& e) {
    throw ScenarioError(file.where("model") + ": model: " + e.what());
  }
  return c;
}

}  // namespace ow::scenarios
