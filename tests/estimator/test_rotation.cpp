// Rotation vectors and quaternions (the orientation filter's exp and log maps) against Eigen's
// angle-axis conversions, across the small-angle branch's threshold.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "ow/estimator/orientation_filter.hpp"

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// angles from 1e-9 to 3 rad about random axes, straddling the small-angle branch at 1e-8 rad
TEST(RotationVector, SmallAngleBranchAndClosedFormAgreeWithEigen) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst_q = 0.0, worst_v = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double angle = std::pow(10.0, -9.0 + 9.5 * (i / 4000.0));  // 1e-9 … 3.2 rad
    if (angle >= M_PI) continue;
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const Eigen::Vector3d v = angle * axis;
    // reference: Eigen's angle-axis quaternion (sin and cos of the half angle)
    const Eigen::Quaterniond want(Eigen::AngleAxisd(angle, axis));
    const Eigen::Quaterniond got = ow::quaternionFromRotationVector(v);
    worst_q = std::max(worst_q, (got.coeffs() - want.coeffs()).cwiseAbs().maxCoeff());
    // back: the rotation vector of Eigen's quaternion, relative to the angle
    const Eigen::Vector3d back = ow::rotationVector(want);
    worst_v = std::max(worst_v, (back - v).norm() / angle);
  }
  // a few ulp of 1 (the quaternion) and of the angle (the vector): the branch's truncation is
  // below 1e-16 relative by construction, the rest is rounding
  EXPECT_LT(worst_q, 4.0 * kEps);
  EXPECT_LT(worst_v, 8.0 * kEps);
}

TEST(RotationVector, ShortestRotationAndIdentity) {
  // q and −q are one rotation: the vector of the shortest one
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond minus_q(-q.coeffs());
  EXPECT_LT((ow::rotationVector(minus_q) - Eigen::Vector3d(0.0, 0.3, 0.0)).norm(), 4 * kEps);
  EXPECT_EQ(ow::rotationVector(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(ow::quaternionFromRotationVector(Eigen::Vector3d::Zero()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
}

}  // namespace
