// Ground truth of the MuJoCo world at one physics step: CoM state, centroidal angular momentum,
// the true DCM, the centre of pressure and support polygon from the sole contacts, contact state.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>

namespace ow::sim {

/// Convex polygon on the floor (x, y in W, m), counter-clockwise, fixed capacity (no allocation).
struct SupportPolygon {
  static constexpr int kCapacity = 32;
  /// vertices, the first `size` are valid, counter-clockwise
  std::array<Eigen::Vector2d, kCapacity> vertices{};
  /// number of vertices (0: no contact; 1, 2: degenerate polygon)
  int size = 0;

  /// Signed distance of `p` to the boundary (m): > 0 inside, < 0 outside; −inf when size < 3.
  double signedDistance(const Eigen::Vector2d& p) const noexcept;
  /// true if `p` lies inside or on the boundary (within `tolerance`, m).
  bool contains(const Eigen::Vector2d& p, double tolerance = 0.0) const noexcept;
};

/// Velocity of the CoM (m/s) and angular momentum about the CoM (kg m²/s) of the subtree of body
/// `root`, both in W, from the bodies' com-based velocities `cvel` (needs mj_comVel, i.e. the
/// velocity stage of mj_step1/mj_forward). The same values as mj_subtreeVel's root entries
/// (tested against it), at a fraction of its cost.
void rootMomentum(const mjModel* m, const mjData* d, int root, Eigen::Vector3d& com_velocity,
                  Eigen::Vector3d& angular_momentum) noexcept;

/// Convex hull (Andrew's monotone chain) of `n` ≤ SupportPolygon::kCapacity points into `hull`;
/// `points` is sorted in place. Collinear points are dropped.
void convexHull(Eigen::Vector2d* points, int n, SupportPolygon& hull) noexcept;

/// Everything the harness knows for sure at one step. Frames: W (world, z up); units SI.
struct GroundTruth {
  /// time of the state this describes (s)
  double time = 0.0;
  /// whole-body CoM position W_c (m), MuJoCo subtree_com of the root body
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// CoM velocity W_ċ (m/s), subtree_linvel of the root body
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  /// CoM acceleration W_c̈ = Σ external forces / m + g (m/s²), from cfrc_ext (contacts + pushes)
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  /// angular momentum about the CoM, in W (kg m²/s), subtree_angmom of the root body
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
  /// DCM ζ = c + b ċ (m) with the true b = √(Δz/g): Δz the CoM's height above the floor
  /// plane, g the model's |gravity| (the configured b if Δz ≤ 0, which a robot on the floor
  /// cannot reach, or without gravity)
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();
  /// the b of `dcm` (s)
  double dcm_time_constant = 0.0;
  /// centre of pressure on the floor plane from the sole contact forces (m); NaN without contact
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();
  /// total ground reaction force on the robot, in W (N)
  Eigen::Vector3d ground_force = Eigen::Vector3d::Zero();
  /// convex hull of the sole contact points (x, y in W)
  SupportPolygon support_polygon;
  /// any contact between the left / right sole and the floor
  bool left_contact = false;
  bool right_contact = false;
  /// vertical ground reaction force on the left / right sole (N, ≥ 0)
  double left_normal_force = 0.0;
  double right_normal_force = 0.0;
  /// pelvis (root body) origin position in W (m) and orientation W_q_B (w, x, y, z)
  Eigen::Vector3d pelvis_position = Eigen::Vector3d::Zero();
  Eigen::Vector4d pelvis_quaternion = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);
};

/// Names the truth computation needs; defaults match models/owcomm_humanoid.xml.
struct GroundTruthConfig {
  std::string root_body = "pelvis";
  std::string left_sole_geom = "l_sole";
  std::string right_sole_geom = "r_sole";
  std::string floor_geom = "floor";
  /// DCM time constant b (s) of a CoM at or below the floor (no height to take b from); the
  /// harness sets it from the estimator's nominal height
  double dcm_time_constant = 0.3;
};

/// Computes GroundTruth from an mjData whose derived fields are complete (after mj_step2 or
/// mj_forward with acceleration-stage sensors). Ids resolved once; compute() allocates nothing.
class GroundTruthComputer {
 public:
  /// Resolves body and geom ids in `m`; throws std::invalid_argument naming a missing one.
  GroundTruthComputer(const mjModel* m, const GroundTruthConfig& config);

  /// Fills `out` for the state described by d's derived fields at time `time` (s); calls
  /// mj_subtreeVel (which writes d->subtree_linvel / subtree_angmom) and mj_contactForce.
  void compute(const mjModel* m, mjData* d, double time, GroundTruth& out) const noexcept;

  /// Total robot mass (kg).
  double mass() const noexcept { return mass_; }
  int rootBody() const noexcept { return root_; }
  int leftSoleGeom() const noexcept { return left_sole_; }
  int rightSoleGeom() const noexcept { return right_sole_; }
  double floorHeight() const noexcept { return floor_z_; }
  const GroundTruthConfig& config() const noexcept { return config_; }

 private:
  GroundTruthConfig config_;
  int root_ = -1;
  int left_sole_ = -1;
  int right_sole_ = -1;
  int floor_ = -1;
  double floor_z_ = 0.0;
  double gravity_ = 9.81;  // |g| of the model (m/s²)
  double mass_ = 0.0;
};

}  // namespace ow::sim
