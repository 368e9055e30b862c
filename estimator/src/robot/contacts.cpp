#include "ow/robot/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace ow {

bool footCop(const Wrench& S_wrench, double sensor_height, double min_normal_force,
             Eigen::Vector2d& S_cop) noexcept {
  const double fx = S_wrench[0], fy = S_wrench[1], fz = S_wrench[2];
  const double tx = S_wrench[3], ty = S_wrench[4];
  if (!(std::abs(fz) >= min_normal_force)) return false;
  // foot at rest and light: the sensor wrench balances the ground force at the CoP p, so the
  // moment about the sensor is (p − s) × f with p − s = (x, y, −d)
  S_cop.x() = -(ty + sensor_height * fx) / fz;
  S_cop.y() = (tx - sensor_height * fy) / fz;
  return S_cop.allFinite();
}

double copMargin(const SoleGeometry& sole, const Eigen::Vector2d& p) noexcept {
  return std::min({p.x() - sole.x_min, sole.x_max - p.x(), p.y() - sole.y_min, sole.y_max - p.y()});
}

FootContact footContact(const Wrench& S_wrench, const SoleGeometry& sole, const Wrench& range,
                        double min_normal_force, double edge_margin,
                        const Eigen::Vector2d& sole_compliance) noexcept {
  FootContact out;
  Eigen::Vector2d cop;
  if (!footCop(S_wrench, sole.sensor_height, min_normal_force, cop)) return out;
  out.loaded = true;
  const bool sat_x = std::abs(S_wrench[3]) >= 0.99 * range[3];
  const bool sat_y = std::abs(S_wrench[4]) >= 0.99 * range[4];
  if (sat_x) cop.y() = cop.y() >= 0.5 * (sole.y_min + sole.y_max) ? sole.y_max : sole.y_min;
  if (sat_y) cop.x() = cop.x() >= 0.5 * (sole.x_min + sole.x_max) ? sole.x_max : sole.x_min;
  out.flat = !sat_x && !sat_y && copMargin(sole, cop) >= edge_margin;
  out.F_p_cop = sole.F_p_S + Eigen::Vector3d(cop.x(), cop.y(), -sole.sensor_height);
  // load off the centre sinks that side of a compliant sole: positive pitch (about y) puts the
  // toe down, positive roll (about x) the right edge (−y) down
  const double f_n = std::abs(S_wrench[2]);
  out.F_tilt =
      Eigen::Vector3d(-sole_compliance.x() * f_n * (cop.y() - 0.5 * (sole.y_min + sole.y_max)),
                      sole_compliance.y() * f_n * (cop.x() - 0.5 * (sole.x_min + sole.x_max)), 0.0);
  return out;
}

}  // namespace ow
