// `owcomm inspect` for MJCF: MuJoCo loads the file and computes subtree masses and CoM.
#include <mujoco/mujoco.h>

#include <filesystem>

#include "inspect.hpp"
#include "ow/estimator/input_limits.hpp"
#include "ow/models/mjcf_compat.hpp"

namespace ow::cli {
namespace {

std::vector<std::string>* g_warnings = nullptr;
void collectWarning(const char* msg) {
  if (g_warnings != nullptr) g_warnings->push_back(std::string("MuJoCo warning: ") + msg);
}

/// mj_loadXML; on failure a MuJoCo-2.2-compatible copy (ow/models/mjcf_compat.hpp) is tried once
mjModel* loadModel(const std::string& path, std::vector<std::string>& notes) {
  // size, nesting and root element before a recursive parser (MuJoCo's, TinyXML) sees the file
  try {
    ow::readRobotXmlFile(path, "an MJCF file", "mujoco");
  } catch (const ow::InputFileError& e) {
    throw InputError(e.what());
  }
  try {
    return ow::models::loadMjcfCompatible(path, notes).release();
  } catch (const ow::models::MjcfLoadError& e) {
    throw InputError(e.what());
  }
}

const char* jointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    case mjJNT_HINGE:
      return "hinge";
  }
  return "unknown";
}

/// Puts the floating base (a free joint on a child of the world body) at the requested pose;
/// returns its body, or -1 if there is none.
int placeFloatingBase(const mjModel* m, mjData* d, const Configuration& config) {
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE && m->body_parentid[m->jnt_bodyid[j]] == 0) {
      const int a = m->jnt_qposadr[j];
      for (int i = 0; i < 3; ++i) d->qpos[a + i] = config.W_p_B[i];
      d->qpos[a + 3] = config.W_q_B.w();
      d->qpos[a + 4] = config.W_q_B.x();
      d->qpos[a + 5] = config.W_q_B.y();
      d->qpos[a + 6] = config.W_q_B.z();
      return m->jnt_bodyid[j];
    }
  }
  return -1;
}

/// Zeroes the hinge and slide joints, then sets the requested ones by name; false (and `bad`
/// names it) if the model has no hinge or slide joint of a requested name.
bool setJoints(const mjModel* m, mjData* d, const Configuration& config, std::string& bad) {
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
      d->qpos[m->jnt_qposadr[j]] = 0.0;
    }
  }
  for (const auto& [name, value] : config.joints) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)) {
      bad = name;
      return false;
    }
    d->qpos[m->jnt_qposadr[j]] = value;
  }
  return true;
}

/// Body `b` (≥ 1) as a link: its parent, mass and the joint(s) moving it.
InspectLink bodyLink(const mjModel* m, int b) {
  InspectLink l;
  l.name = m->names + m->name_bodyadr[b];
  l.parent = m->body_parentid[b] - 1;  // world (0) → -1
  l.mass = m->body_mass[b];
  const int nj = m->body_jntnum[b];
  if (nj == 0) {
    l.joint_type = "fixed";
  }
  for (int k = 0; k < nj; ++k) {
    const int j = m->body_jntadr[b] + k;
    l.joint += (k ? "+" : "") + std::string(m->names + m->name_jntadr[j]);
    l.joint_type += (k ? "+" : "") + std::string(jointTypeName(m->jnt_type[j]));
    l.axis = Eigen::Vector3d(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
    l.limited = m->jnt_limited[j] != 0;
    l.lower = m->jnt_range[2 * j];
    l.upper = m->jnt_range[2 * j + 1];
  }
  if (l.joint_type == "free") l.parent = -1;  // the floating base is a root here
  return l;
}

/// Joint coordinates besides those of free joints.
int jointDof(const mjModel* m) {
  int dof = m->nv;
  for (int b = 1; b < m->nbody; ++b) {
    for (int k = 0; k < m->body_jntnum[b]; ++k) {
      if (m->jnt_type[m->body_jntadr[b] + k] == mjJNT_FREE) dof -= 6;
    }
  }
  return dof;
}

/// The total mass and the CoM in W and in the base frame (in W when there is no floating base).
void comOf(const mjModel* m, const mjData* d, int base_body, const Configuration& config,
           InspectReport& r) {
  r.total_mass = m->body_subtreemass[0];
  r.W_p_M = Eigen::Map<const Eigen::Vector3d>(d->subtree_com);
  if (base_body > 0) {
    r.base_link = m->names + m->name_bodyadr[base_body];
  } else {
    r.base_link = "world (no free joint: --base ignored)";
  }
  r.B_p_M = config.W_q_B.conjugate() * (r.W_p_M - config.W_p_B);
  if (base_body <= 0) r.B_p_M = r.W_p_M;
}

}  // namespace

InspectReport inspectMjcf(const std::string& path, const Configuration& config) {
  InspectReport r;
  g_warnings = &r.notes;
  mju_user_warning = collectWarning;
  mjModel* m = loadModel(path, r.notes);
  if (m->nbody - 1 > ow::kMaxLinks) {
    const int bodies = m->nbody - 1;
    mj_deleteModel(m);
    throw InputError(path + ": expected at most " + std::to_string(ow::kMaxLinks) +
                     " bodies (the limit, docs/scenarios.md \"Input limits\"), got " +
                     std::to_string(bodies));
  }
  mjData* d = mj_makeData(m);
  // the configuration: the floating base at its pose, zero joints but the requested ones
  const int base_body = placeFloatingBase(m, d, config);
  std::string bad_joint;
  if (!setJoints(m, d, config, bad_joint)) {
    mj_deleteData(d);
    mj_deleteModel(m);
    throw UsageError("--joint " + bad_joint +
                     ": the model has no hinge or slide joint of that name");
  }
  // MuJoCo's kinematics and subtree CoMs there
  mj_kinematics(m, d);
  mj_comPos(m, d);
  // the tree: bodies below the world, each with the joint(s) moving it
  r.file = path;
  r.format = "MJCF";
  r.engine = std::string("MuJoCo ") + mj_versionString();
  r.robot = std::filesystem::path(path).stem().string();
  for (int b = 1; b < m->nbody; ++b) r.links.push_back(bodyLink(m, b));
  r.dof = jointDof(m);
  // masses and the CoM
  comOf(m, d, base_body, config, r);
  mj_deleteData(d);
  mj_deleteModel(m);
  mju_user_warning = nullptr;
  g_warnings = nullptr;
  return r;
}

}  // namespace ow::cli
