// Centroidal DCM jump reference; equation numbers (C1 …) refer to docs/lipm.md.
#include "ow/scenarios/centroidal.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace ow::centroidal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// |r|² 1 − r rᵀ: the parallel-axis term per unit mass.
Eigen::Matrix3d parallelAxis(const Eigen::Vector3d& r) {
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

/// A tilt θ = (θx, θy) about the pivot moves a point r above it horizontally by r_z (θy, −θx).
Eigen::Vector2d horizontalShift(const Eigen::Vector2d& tilt, double height) {
  return height * Eigen::Vector2d(tilt.y(), -tilt.x());
}

/// The horizontal block of the inertia about the pivot (C2); nullopt-like: false if the CoM is
/// not above the pivot or the block is not positive definite.
bool pivotInertia(const PivotPush& p, Eigen::Matrix2d& inertia_hh) {
  const Eigen::Vector3d r = p.body.com - p.pivot;
  if (!(r.z() > 0.0) || !(p.body.mass > 0.0)) return false;
  const Eigen::Matrix3d I_O = p.body.inertia + p.body.mass * parallelAxis(r);
  inertia_hh = I_O.topLeftCorner<2, 2>();
  return inertia_hh.allFinite() && inertia_hh.determinant() > 0.0 && inertia_hh(0, 0) > 0.0;
}

}  // namespace

CentroidalInertia centroidalInertia(const mjModel* m, const mjData* d) noexcept {
  CentroidalInertia out;
  // mass and CoM
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    out.mass += m->body_mass[b];
    moment += m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
  }
  if (!(out.mass > 0.0)) return out;
  out.com = moment / out.mass;
  // (C1): each body's principal inertia rotated into W, moved to the CoM
  for (int b = 1; b < m->nbody; ++b) {
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Vector3d principal = Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b);
    const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b) - out.com;
    out.inertia += R * principal.asDiagonal() * R.transpose();
    out.inertia += m->body_mass[b] * parallelAxis(offset);
  }
  return out;
}

Eigen::Vector2d pivotDcmJump(const PivotPush& p, double duration, double omega) noexcept {
  Eigen::Matrix2d inertia_hh;
  if (!pivotInertia(p, inertia_hh)) return Eigen::Vector2d::Constant(kNaN);
  const double height = p.body.com.z() - p.pivot.z();
  // (C3): I_hh θ̈ = τ_h + m g r_z θ, τ = (a − O) × F; decoupled in I_hh's eigenvectors (C4)
  const Eigen::Vector2d torque = ((p.point - p.pivot).cross(p.force)).head<2>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> modes(inertia_hh);
  const double toppling = p.body.mass * p.gravity * height;  // m g r_z (N·m/rad)
  const Eigen::Vector2d u = modes.eigenvectors().transpose() * torque;
  Eigen::Vector2d phi, phi_rate;
  for (int k = 0; k < 2; ++k) {
    const double lambda = modes.eigenvalues()[k];
    const double w = std::sqrt(toppling / lambda);  // (C5): the mode's toppling rate (1/s)
    const double half = std::sinh(0.5 * w * duration);
    phi[k] = u[k] / toppling * 2.0 * half * half;  // cosh wT − 1 = 2 sinh²(wT/2)
    phi_rate[k] = u[k] / (lambda * w) * std::sinh(w * duration);
  }
  const Eigen::Vector2d tilt = modes.eigenvectors() * phi;
  const Eigen::Vector2d tilt_rate = modes.eigenvectors() * phi_rate;
  // (C6): the CoM's horizontal shift and velocity, then ξ = c + ċ/ω
  return horizontalShift(tilt, height) + horizontalShift(tilt_rate, height) / omega;
}

Eigen::Vector2d pivotVelocityJump(const PivotPush& p, double duration) noexcept {
  Eigen::Matrix2d inertia_hh;
  if (!pivotInertia(p, inertia_hh)) return Eigen::Vector2d::Constant(kNaN);
  const double height = p.body.com.z() - p.pivot.z();
  // (C7): angular impulse about the pivot, I_hh θ̇ = ((a − O) × J)_h
  const Eigen::Vector2d angular_impulse = ((p.point - p.pivot).cross(p.force * duration)).head<2>();
  return horizontalShift(inertia_hh.ldlt().solve(angular_impulse), height);
}

}  // namespace ow::centroidal
