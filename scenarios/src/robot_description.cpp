// Robot description files: the schema (one table per section, as the scenario files'), the
// loader, and the check of every name against the compiled model.
#include "ow/scenarios/robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "ow/estimator/input_limits.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "schema_table.hpp"

namespace ow::scenarios {

using Node = YAML::Node;
namespace fs = std::filesystem;

namespace {

using ow::sim::FootSpec;
using ow::sim::ImuMountSpec;
using ow::sim::JointGroups;
using ow::sim::RobotSpec;
using File = RobotDescriptionFile;

// ---------------------------------------------------------------------------------------------
// schema

/// A string that may be empty ("" = none).
std::string optionalText(Reader& r, const Node& v, const std::string& p) {
  if (!v.IsScalar()) r.ctx().fail(v, p, "a string", describe(v));
  return v.Scalar();
}

/// A name key that may be "" (= the harness adds the object to the model: `added` says how).
template <class T, class At>
Table<T>& addable(Table<T>& t, std::string name, At at, const T& defaults,
                  const std::string& description, const std::string& added) {
  return t.custom(std::move(name), "string", "", "`" + std::invoke(at, defaults) + "`",
                  "a name or \"\"", description + "; \"\" = " + added,
                  [at](Reader& r, const Node& v, const std::string& p, T& target) {
                    std::invoke(at, target) = optionalText(r, v, p);
                  });
}

/// [left, right]: two non-empty strings.
std::array<std::string, 2> pair(Reader& r, const Node& v, const std::string& p) {
  if (!v.IsSequence() || v.size() != 2) r.ctx().fail(v, p, "[left, right]", describe(v));
  return {r.text(v[0], item(p, 0)), r.text(v[1], item(p, 1))};
}

/// "`TEXT`" (or "`[TEXT]`"), the docs' spelling of a default; appended, not `"`" + s + "`"`:
/// GCC 12 warns -Wrestrict there (its bug 105329)
std::string code(const std::string& text, bool list = false) {
  std::string out = list ? "`[" : "`";
  out.append(text).append(list ? "]`" : "`");
  return out;
}

/// "a, b, c"
std::string commaList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out.append(out.empty() ? "" : ", ").append(n);
  return out;
}

/// [x, y, z] (m) into a std::array
template <class T>
typename Table<T>::Read readPoint(std::array<double, 3> T::*at, Range range) {
  return [at, range](Reader& r, const Node& v, const std::string& p, T& target) {
    const Eigen::Vector3d x = r.vector3(v, p, range);
    target.*at = {x[0], x[1], x[2]};
  };
}

const Table<FootSpec>& footTable() {
  static const Table<FootSpec> t = [] {
    const FootSpec d = ow::sim::RobotSpec{}.feet[0];
    Table<FootSpec> t;
    t.text("body", &FootSpec::body, "MJCF body of the foot; its frame is the ankle");
    addable(t, "sole_geom", &FootSpec::sole_geom, d,
            "box geom of that body whose bottom face is the sole (the only geom on the floor)",
            "a box around the body's collision geoms, theirs switched off");
    addable(t, "ft_site", &FootSpec::ft_site, d,
            "site of that body where the ankle F/T sensor measures, axes along the foot's",
            "one at the body's origin");
    addable(t, "force_sensor", &FootSpec::force_sensor, d, "MJCF `force` sensor at ft_site",
            "one is added");
    addable(t, "torque_sensor", &FootSpec::torque_sensor, d, "MJCF `torque` sensor at ft_site",
            "one is added");
    const Range offset = Range::closed(-1.0, 1.0);
    const Range half = Range::closed(0.0, 0.5);
    t.custom("sole_center", "[x, y, z]", "m", "`[0, 0, 0]`", "each " + offset.interval(),
             "centre of the box sole to add (sole_geom \"\"), in the foot body's frame",
             readPoint(&FootSpec::sole_center, offset))
        .custom("sole_half_size", "[x, y, z]", "m", "`[0, 0, 0]`", "each " + half.interval(),
                "half sizes of that box; `[0, 0, 0]` = a box around the body's collision geoms "
                "(a foot without any, as from a URDF without meshes, needs them)",
                readPoint(&FootSpec::sole_half_size, half));
    return t;
  }();
  return t;
}

const Table<std::array<FootSpec, 2>>& feetTable() {
  static const Table<std::array<FootSpec, 2>> t = [] {
    Table<std::array<FootSpec, 2>> t;
    t.section(
         "left", [](auto& f) -> auto& { return f[0]; }, footTable(),
         "the left foot: `feet.left` below")
        .section(
            "right", [](auto& f) -> auto& { return f[1]; }, footTable(),
            "the right foot, the same keys");
    return t;
  }();
  return t;
}

const Table<ImuMountSpec>& imuTable() {
  static const Table<ImuMountSpec> t = [] {
    const ImuMountSpec d;
    Table<ImuMountSpec> t;
    t.text("site", &ImuMountSpec::site,
           "site of the IMU (the robot-side URDF has a link of that name)");
    addable(t, "accelerometer", &ImuMountSpec::accelerometer, d, "MJCF `accelerometer` at the site",
            "one is added");
    addable(t, "gyro", &ImuMountSpec::gyro, d, "MJCF `gyro` at the site", "one is added");
    addable(t, "orientation", &ImuMountSpec::orientation, d, "MJCF `framequat` of the site",
            "one is added");
    const Range offset = Range::closed(-2.0, 2.0);
    t.custom("body", "string", "", "`\"\"`", "a body or \"\"",
             "the body to add `site` to when the model has no such site (a URDF's IMU link is "
             "fused into its parent); \"\" = the model has the site",
             [](Reader& r, const Node& v, const std::string& p, ImuMountSpec& imu) {
               imu.body = optionalText(r, v, p);
             })
        .custom("site_pos", "[x, y, z]", "m", "`[0, 0, 0]`", "each " + offset.interval(),
                "where on `body` the added site is (body frame; its axes are the body's)",
                readPoint(&ImuMountSpec::site_pos, offset));
    return t;
  }();
  return t;
}

void readArms(Reader& r, const Node& v, const std::string& p, JointGroups& g) {
  if (!v.IsSequence()) r.ctx().fail(v, p, "a sequence of joint names or patterns", describe(v));
  g.arms.clear();
  for (std::size_t i = 0; i < v.size(); ++i) g.arms.push_back(r.text(v[i], item(p, i)));
}

const Table<JointGroups>& jointsTable() {
  static const Table<JointGroups> t = [] {
    const JointGroups d;
    const auto pairText = [](const std::array<std::string, 2>& a) {
      return code(commaList({a[0], a[1]}), true);
    };
    Table<JointGroups> t;
    t.custom("ankle_pitch", "[left, right]", "", pairText(d.ankle_pitch), "hinge joints",
             "ankle joints about y: the ankle strategy's pitch torques",
             [](Reader& r, const Node& v, const std::string& p, JointGroups& g) {
               g.ankle_pitch = pair(r, v, p);
             })
        .custom("ankle_roll", "[left, right]", "", pairText(d.ankle_roll), "hinge joints",
                "ankle joints about x: the roll torques",
                [](Reader& r, const Node& v, const std::string& p, JointGroups& g) {
                  g.ankle_roll = pair(r, v, p);
                })
        .custom("torso_pitch", "string", "", code(d.torso_pitch), "a hinge joint or \"\"",
                "the hip strategy's torso joint; \"\" = none",
                [](Reader& r, const Node& v, const std::string& p, JointGroups& g) {
                  g.torso_pitch = optionalText(r, v, p);
                })
        .custom("arms", "sequence of strings", "", code(commaList(d.arms), true),
                "names or globs (`*`, `?`)",
                "joints with the arm gains; every other hinge but the ankles has the leg gains",
                readArms);
    return t;
  }();
  return t;
}

void readGainScale(Reader& r, const Node& v, const std::string& p, File& f) {
  if (v.IsScalar() && v.Scalar() == "auto") {
    f.spec.gain_scale = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  f.spec.gain_scale = r.number(v, p, Range::openClosed(0.0, 10.0));
}

void readPosture(Reader& r, const Node& v, const std::string& p, File& f) {
  if (!v.IsMap()) r.ctx().fail(v, p, "a map of joint names to angles (rad)", describe(v));
  const Range angle = Range::closed(-2.0 * M_PI, 2.0 * M_PI);
  f.spec.posture.clear();
  r.forEach(v, p, {}, [&](const std::string& joint, const Node& value, const std::string& at) {
    f.spec.posture.emplace_back(joint, r.number(value, at, angle));
  });
  f.spec.posture_given = true;
}

const Table<File>& topTable() {
  static const Table<File> t = [] {
    Table<File> t;
    t.text("name", member(&File::spec, &RobotSpec::name), "short name for reports")
        .defaultText("file name without extension")
        .text("model", &File::model,
              "the simulation model, relative to this file: an MJCF (MuJoCo 2.2 loads it or its "
              "2.2 copy), or a URDF (MuJoCo's URDF importer, plus a floor, a free joint, motors)")
        .defaultText("**required**")
        .text("urdf", &File::urdf, "the robot-side URDF, relative to this file")
        .defaultText("converted from `model` (owcomm-mjcf2urdf)")
        .text("base_body", member(&File::spec, &RobotSpec::base_body),
              "the floating-base body (free joint): the URDF's root link")
        .text("floor_geom", member(&File::spec, &RobotSpec::floor_geom), "the floor plane geom")
        .section("feet", member(&File::spec, &RobotSpec::feet), feetTable(),
                 "`left` and `right`: `feet.left` below")
        .section("imu", member(&File::spec, &RobotSpec::imu), imuTable(),
                 "the IMU's mounting: `imu` below")
        .section("joints", member(&File::spec, &RobotSpec::joints), jointsTable(),
                 "the controller's joint groups: `joints` below")
        .custom("keyframe", "string", "", "`stand`", "a keyframe or \"\"",
                "the nominal standing posture; \"\" = the model's qpos0",
                [](Reader& r, const Node& v, const std::string& p, File& f) {
                  f.spec.keyframe = optionalText(r, v, p);
                })
        .custom("posture", "map joint: angle", "rad", "none", "each [-2π, 2π]",
                "the nominal posture when the model has no keyframe for it: the harness adds the "
                "keyframe `" +
                    std::string(ow::sim::kPostureKeyframe) +
                    "`, qpos0 with these joints, the base raised or lowered until the lowest sole "
                    "corner is on the floor (`{}` = qpos0's joints); `keyframe` is then left out "
                    "or \"\"",
                readPosture)
        .number("com_height_m", member(&File::spec, &RobotSpec::com_height),
                Range::openClosed(0.0, 5.0), "m",
                "standing CoM height above the soles, the nominal b = √(Δz/g)")
        .defaultText("measured in the nominal posture")
        .custom("gain_scale", "number or `auto`", "1", "`1`", "(0, 10] or `auto`",
                "factor on the scenario's PD gains (which are the project humanoid's); `auto` = "
                "m h / (74.2 kg · 0.870 m), the robot's gravity torque m g h against the "
                "humanoid's (mass and standing CoM height as `owcomm robot check` prints them)",
                readGainScale)
        .number("joint_armature", member(&File::spec, &RobotSpec::joint_armature),
                Range::closed(0.0, 10.0), "kg·m²",
                "rotor inertia given to every hinge without one; 0 = none");
    return t;
  }();
  return t;
}

/// Every key the document sets (maps and sequences walked), with its "FILE:LINE:COLUMN".
void recordLocations(const Context& ctx, const Node& node, const std::string& path, File& f) {
  if (!path.empty()) f.locations[path] = ctx.where(node, path, false);
  if (node.IsMap()) {
    for (const auto& kv : node) {
      recordLocations(ctx, kv.second, child(path, kv.first.Scalar()), f);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) recordLocations(ctx, node[i], item(path, i), f);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// the file

std::string RobotDescriptionFile::where(const std::string& key) const {
  const auto it = locations.find(key);
  return it != locations.end() ? it->second : source_path.string();
}

fs::path RobotDescriptionFile::modelPath() const {
  return (source_path.parent_path() / model).lexically_normal();
}

fs::path RobotDescriptionFile::urdfPath() const {
  return urdf.empty() ? fs::path() : (source_path.parent_path() / urdf).lexically_normal();
}

RobotDescriptionFile loadRobotDescriptionFile(const fs::path& path) {
  std::string text;
  try {
    text = ow::readInputFile(path, "a robot description YAML file", kMaxRobotFileBytes);
  } catch (const ow::InputFileError& e) {
    throw ScenarioError(e.what());
  }
  const Node root = parseYaml(text, path.string());
  Context ctx(path.string());
  Reader r(ctx);
  r.setRoot(root);
  if (!root.IsMap()) r.ctx().fail(root, "", "a map of robot description keys", describe(root));
  File f;
  f.spec.name = path.stem().string();
  f.source_path = path;
  readSection(r, root, "", topTable(), f);
  if (f.model.empty()) r.ctx().fail(root, "model", "a model file (the key is required)", "none");
  if (f.spec.posture_given) {
    // the posture is the nominal one: its keyframe is added (compileRobot)
    if (r.has("keyframe") && !f.spec.keyframe.empty()) {
      r.ctx().fail(r.nodeAt("keyframe"), "keyframe", "\"\" (the file gives a `posture`)",
                   "'" + f.spec.keyframe + "'");
    }
    f.spec.keyframe.clear();
  }
  recordLocations(ctx, root, "", f);
  return f;
}

std::string RobotProblem::text() const {
  return where + ": " + key + ": " + message;
}

std::vector<SectionDoc> robotSchema() {
  const File d;
  return {topTable().doc("(document)", d), footTable().doc("feet.left", d.spec.feet[0]),
          imuTable().doc("imu", d.spec.imu), jointsTable().doc("joints", d.spec.joints)};
}

}  // namespace ow::scenarios
