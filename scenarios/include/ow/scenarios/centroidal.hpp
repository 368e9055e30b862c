// Angular-momentum-aware DCM jump reference: the whole body as one rigid body of its centroidal
// inertia, pivoting about a ground point (the CoP at the push's start), pushed at a point. The
// point-mass LIPM jump (lipm.hpp, (L7)) is its limit for a zero inertia pushed at the CoM height.
//
// Frames: W (world, z up), SI units. Equations (C1 …) refer to docs/lipm.md, *Centroidal
// reference*. Nothing here allocates.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

namespace ow::centroidal {

/// Mass, CoM and centroidal inertia of a set of rigid bodies.
struct CentroidalInertia {
  /// total mass (kg)
  double mass = 0.0;
  /// CoM position in W (m)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// inertia about the CoM, axes of W (kg·m²)  (C1)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// The centroidal inertia of every body of `m` but the world (C1), from d's xipos and ximat (the
/// position stage of mj_step1/mj_forward must have run): body inertias rotated into W and moved
/// to the whole-body CoM by the parallel-axis theorem.
CentroidalInertia centroidalInertia(const mjModel* m, const mjData* d) noexcept;

/// A push on a rigid body that pivots about a ground point, everything in W.
struct PivotPush {
  /// the pushed body: mass, CoM, inertia about the CoM
  CentroidalInertia body;
  /// the pivot (m): the CoP at the push's start; it must lie below the CoM
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  /// point of application of the push (m)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// push force (N), constant over the push
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// gravitational acceleration magnitude (m/s²)
  double gravity = 9.81;
};

/// Horizontal DCM jump ξ = c + ċ/ω (W, m) after `duration` (s) of the push: the pushed minus the
/// unpushed motion of the pivoting rigid body, linearized about its state at the push's start
/// (C3–C6). `omega` (1/s) is the DCM's ω (the one of the simulated DCM it is compared with).
/// NaN when the CoM is not above the pivot or the inertia about the pivot is not positive
/// definite.
Eigen::Vector2d pivotDcmJump(const PivotPush& push, double duration, double omega) noexcept;

/// Horizontal CoM velocity jump (W, m/s) of the impulse J = force · duration in the limit of a
/// short push (C7): r_z E (I_O,hh)⁻¹ ((a − O) × J)_h. NaN as for pivotDcmJump.
Eigen::Vector2d pivotVelocityJump(const PivotPush& push, double duration) noexcept;

}  // namespace ow::centroidal
