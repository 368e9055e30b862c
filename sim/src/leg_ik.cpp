#include "ow/sim/leg_ik.hpp"

#include <algorithm>
#include <cmath>

namespace ow::sim {

namespace {

Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix();
}
Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix();
}
Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix();
}

}  // namespace

void legForwardKinematics(const LegGeometry& leg, const LegAngles& q, Eigen::Vector3d& P_p_ankle,
                          Eigen::Matrix3d& P_R_F) noexcept {
  // hip yaw-roll-pitch at the hip centre, the knee a thigh below, the ankle a shank below it
  const Eigen::Matrix3d R_thigh = rotZ(q[0]) * rotX(q[1]) * rotY(q[2]);
  const Eigen::Matrix3d R_shank = R_thigh * rotY(q[3]);
  P_p_ankle = leg.P_p_hip + R_thigh * Eigen::Vector3d(0.0, 0.0, -leg.thigh) +
              R_shank * Eigen::Vector3d(0.0, 0.0, -leg.shank);
  P_R_F = R_shank * rotY(q[4]) * rotX(q[5]);
}

bool legInverseKinematics(const LegGeometry& leg, const Eigen::Vector3d& P_p_ankle,
                          const Eigen::Matrix3d& P_R_F, LegAngles& q) noexcept {
  // the hip seen from the ankle, in the foot frame (Kajita IK_leg)
  const Eigen::Vector3d r = P_R_F.transpose() * (leg.P_p_hip - P_p_ankle);
  const double a = leg.thigh, b = leg.shank;
  double c = r.norm();
  const bool reachable = c <= a + b && c >= std::abs(a - b);
  c = std::clamp(c, std::abs(a - b) + 1e-9, a + b);
  // knee from the law of cosines
  const double cos_knee = std::clamp((c * c - a * a - b * b) / (2.0 * a * b), -1.0, 1.0);
  q[3] = std::acos(cos_knee);
  // ankle roll and pitch point the shank-thigh triangle at the hip
  const double alpha = std::asin(std::clamp(a * std::sin(q[3]) / c, -1.0, 1.0));
  q[5] = std::atan2(r.y(), r.z());
  q[4] = -std::atan2(r.x(), std::copysign(std::hypot(r.y(), r.z()), r.z())) - alpha;
  // hip yaw, roll, pitch from what remains of the foot orientation
  const Eigen::Matrix3d R = P_R_F * rotX(-q[5]) * rotY(-q[3] - q[4]);
  q[0] = std::atan2(-R(0, 1), R(1, 1));
  const double cz = std::cos(q[0]), sz = std::sin(q[0]);
  q[1] = std::atan2(R(2, 1), -R(0, 1) * sz + R(1, 1) * cz);
  q[2] = std::atan2(-R(2, 0), R(2, 2));
  return reachable;
}

namespace {

/// The chain's frames at `q`: each hinge's origin and axis in P (for the Jacobian), the foot
/// link's pose in P.
void chainFrames(const LegChain& leg, const LegAngles& q, std::array<Eigen::Vector3d, 6>& origin,
                 std::array<Eigen::Vector3d, 6>& axis, Eigen::Isometry3d& foot) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < 6; ++i) {
    T = T * leg.link[i];
    origin[i] = T.translation();
    axis[i] = T.linear() * leg.axis[i];
    T.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], leg.axis[i]));
  }
  foot = T * leg.foot;
}

}  // namespace

void legForwardKinematics(const LegChain& leg, const LegAngles& q, Eigen::Vector3d& P_p_ankle,
                          Eigen::Matrix3d& P_R_F) noexcept {
  std::array<Eigen::Vector3d, 6> origin, axis;
  Eigen::Isometry3d foot;
  chainFrames(leg, q, origin, axis, foot);
  P_p_ankle = foot.translation();
  P_R_F = foot.linear() * leg.foot_neutral.transpose();
}

bool legInverseKinematics(const LegChain& leg, const Eigen::Vector3d& P_p_ankle,
                          const Eigen::Matrix3d& P_R_F, LegAngles& q) noexcept {
  // the foot link's orientation wanted: the sole's times the neutral one
  const Eigen::Matrix3d R_wanted = P_R_F * leg.foot_neutral;
  constexpr double kDamping = 1e-6;  // λ² of (JᵀJ + λ² I) δ = Jᵀ e: well-posed at a straight knee
  std::array<Eigen::Vector3d, 6> origin, axis;
  Eigen::Isometry3d foot;
  for (int it = 0; it < kLegChainIterations; ++it) {
    chainFrames(leg, q, origin, axis, foot);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = P_p_ankle - foot.translation();
    const Eigen::AngleAxisd r(R_wanted * foot.linear().transpose());
    e.tail<3>() = r.angle() * r.axis();
    if (e.norm() < 1e-9) return true;
    Eigen::Matrix<double, 6, 6> J;
    for (std::size_t i = 0; i < 6; ++i) {
      J.col(static_cast<Eigen::Index>(i)) << axis[i].cross(foot.translation() - origin[i]), axis[i];
    }
    const Eigen::Matrix<double, 6, 6> A =
        J.transpose() * J + kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    q += A.ldlt().solve(J.transpose() * e);
    for (std::size_t i = 0; i < 6; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      q[j] = std::clamp(q[j], leg.range[i].x(), leg.range[i].y());
    }
  }
  return false;
}

double quinticBlend(double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

SwingPoint swingFoot(const Eigen::Vector3d& lift, double lift_yaw, const Eigen::Vector3d& land,
                     double land_yaw, double height, double s) noexcept {
  s = std::clamp(s, 0.0, 1.0);
  const double blend = quinticBlend(s);
  // lift bump: 64 s³(1 − s)³ is 1 at s = ½, its slope zero at both ends
  const double u = s * (1.0 - s);
  SwingPoint p;
  p.position = lift + blend * (land - lift);
  p.position.z() += height * 64.0 * u * u * u;
  p.yaw = lift_yaw + blend * (land_yaw - lift_yaw);
  return p;
}

}  // namespace ow::sim
