// Shared helpers of the model tests: owning MuJoCo pointers, loading, temp files, URDF wrapping.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "mujoco_test_util.hpp"

namespace ow::models::test {

using ow::test::DataPtr;
using ow::test::ModelPtr;

/// Result of loading an MJCF/URDF file: the model (null on error) and the compiler message.
struct Loaded {
  ModelPtr model;
  std::string message;
};

/// Loads an MJCF or URDF file with mj_loadXML; message holds the error or warning text.
inline Loaded loadXml(const std::filesystem::path& path) {
  std::array<char, 1024> error{};
  Loaded loaded;
  loaded.model.reset(mj_loadXML(path.c_str(), nullptr, error.data(), error.size()));
  loaded.message = error.data();
  return loaded;
}

/// Reads a whole text file.
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

/// Writes `text` into `name` under the gtest temporary folder and returns the path.
inline std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

/// Mass (kg) and inertia (kg m^2) that MuJoCo's importer gives massless URDF links when asked
/// (its compiler refuses moving bodies lighter than mjMINVAL = 1e-15).
constexpr double kImporterMassBound = 1e-12;

/// Returns the URDF with a "world" link and a floating joint world -> root inserted, so that
/// MuJoCo's URDF importer gives the root a free joint instead of welding it to the world. With
/// `bound_massless`, massless moving links (the converter's intermediate links) get
/// kImporterMassBound through MuJoCo's <compiler boundmass boundinertia> URDF extension.
inline std::string withFloatingBase(const std::string& urdf, const std::string& root,
                                    bool bound_massless = false) {
  const std::string tag = "<robot name=";
  const auto robot = urdf.find(tag);
  const auto end = urdf.find('>', robot);
  if (robot == std::string::npos || end == std::string::npos) return {};
  std::string extension;
  if (bound_massless) {
    // the literal is kImporterMassBound
    extension = "\n  <mujoco><compiler boundmass=\"1e-12\" boundinertia=\"1e-12\"/></mujoco>";
  }
  return urdf.substr(0, end + 1) + extension + "\n  <link name=\"world\"/>\n" +
         "  <joint name=\"floating_base\" type=\"floating\">\n    <parent link=\"world\"/>\n" +
         "    <child link=\"" + root + "\"/>\n  </joint>\n" + urdf.substr(end + 1);
}

/// Number of raised MuJoCo warnings of any kind in d.
inline int warningCount(const mjData& d) {
  int count = 0;
  for (int i = 0; i < mjNWARNING; ++i) count += d.warning[i].number;
  return count;
}

}  // namespace ow::models::test

#include <random>
#include <vector>

namespace ow::models::test {

/// Draws a joint angle inside the range of hinge j (rad); unlimited hinges draw in [-pi, pi].
inline double drawHinge(const mjModel& m, int j, std::mt19937& rng) {
  const double lo = m.jnt_limited[j] ? m.jnt_range[2 * j] : -mjPI;
  const double hi = m.jnt_limited[j] ? m.jnt_range[2 * j + 1] : mjPI;
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Checks at `samples` random configurations (seeded) that two models of one robot agree: the
/// subtree CoM of `root` and the pose of every body of `a` that `b` also has (by name). Joints are
/// matched by name; `a` must have a free joint on `root`, as must `b`. Tolerance in metres.
inline void expectSameKinematics(const mjModel& a, const mjModel& b, const std::string& root,
                                 int samples, unsigned seed, double tolerance) {
  DataPtr da(mj_makeData(&a));
  DataPtr db(mj_makeData(&b));
  const int root_a = mj_name2id(&a, mjOBJ_BODY, root.c_str());
  const int root_b = mj_name2id(&b, mjOBJ_BODY, root.c_str());
  ASSERT_GE(root_a, 0);
  ASSERT_GE(root_b, 0);
  ASSERT_EQ(a.body_jntnum[root_a], 1);
  ASSERT_EQ(b.body_jntnum[root_b], 1);
  ASSERT_EQ(a.jnt_type[a.body_jntadr[root_a]], mjJNT_FREE);
  ASSERT_EQ(b.jnt_type[b.body_jntadr[root_b]], mjJNT_FREE);
  const int free_a = a.jnt_qposadr[a.body_jntadr[root_a]];
  const int free_b = b.jnt_qposadr[b.body_jntadr[root_b]];

  // hinge correspondence by name
  std::vector<std::pair<int, int>> hinges;  // (joint id in a, joint id in b)
  for (int j = 0; j < a.njnt; ++j) {
    if (a.jnt_type[j] != mjJNT_HINGE) continue;
    const int k = mj_name2id(&b, mjOBJ_JOINT, mj_id2name(&a, mjOBJ_JOINT, j));
    ASSERT_GE(k, 0) << "joint " << mj_id2name(&a, mjOBJ_JOINT, j) << " missing";
    ASSERT_EQ(b.jnt_type[k], mjJNT_HINGE);
    hinges.emplace_back(j, k);
  }

  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double worst = 0.0;
  for (int s = 0; s < samples; ++s) {
    // random base pose and random joint angles inside the limits
    mjtNum base[7] = {uniform(rng), uniform(rng), 1.0 + uniform(rng), normal(rng),
                      normal(rng),  normal(rng),  normal(rng)};
    mju_normalize4(base + 3);
    mju_copy(da->qpos + free_a, base, 7);
    mju_copy(db->qpos + free_b, base, 7);
    for (const auto& [j, k] : hinges) {
      const double q = drawHinge(a, j, rng);
      da->qpos[a.jnt_qposadr[j]] = q;
      db->qpos[b.jnt_qposadr[k]] = q;
    }
    mj_kinematics(&a, da.get());
    mj_comPos(&a, da.get());
    mj_kinematics(&b, db.get());
    mj_comPos(&b, db.get());

    for (int i = 0; i < 3; ++i) {
      const double err =
          std::abs(da->subtree_com[3 * root_a + i] - db->subtree_com[3 * root_b + i]);
      worst = std::max(worst, err);
      ASSERT_LE(err, tolerance) << "subtree CoM, sample " << s << " axis " << i;
    }
    for (int body = 1; body < a.nbody; ++body) {
      const int other = mj_name2id(&b, mjOBJ_BODY, mj_id2name(&a, mjOBJ_BODY, body));
      if (other < 0) continue;  // fused by the URDF importer (bodies without joints)
      for (int i = 0; i < 3; ++i) {
        ASSERT_NEAR(da->xpos[3 * body + i], db->xpos[3 * other + i], tolerance)
            << mj_id2name(&a, mjOBJ_BODY, body) << " position, sample " << s;
      }
      for (int i = 0; i < 9; ++i) {
        // rotation entries are dimensionless; same tolerance (a 1e-9 rad rotation error)
        ASSERT_NEAR(da->xmat[9 * body + i], db->xmat[9 * other + i], tolerance)
            << mj_id2name(&a, mjOBJ_BODY, body) << " orientation, sample " << s;
      }
    }
  }
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.3g", worst);
  ::testing::Test::RecordProperty("worst_subtree_com_error_m", text.data());
}

}  // namespace ow::models::test
