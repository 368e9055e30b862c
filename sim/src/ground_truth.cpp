#include "ow/sim/ground_truth.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ow::sim {

namespace {

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int requireId(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::invalid_argument(std::string("GroundTruthComputer: expected a ") + what +
                                " named '" + name + "' in the model");
  }
  return id;
}

}  // namespace

void rootMomentum(const mjModel* m, const mjData* d, int root, Eigen::Vector3d& com_velocity,
                  Eigen::Vector3d& angular_momentum) noexcept {
  // cvel[b] = [ω; v] of body b at the point subtree_com[body_rootid[b]] (the root's CoM c), and
  // cinert[b] its inertia about that point (mj_comPos): [I_c (xx, yy, zz, xy, xz, yz); m·d; m]
  // with d = xipos − c. Its momentum there: angular I_c ω + (m d) × v, linear m v − (m d) × ω
  double px = 0.0, py = 0.0, pz = 0.0;  // linear momentum
  double hx = 0.0, hy = 0.0, hz = 0.0;  // angular momentum about c
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != root) continue;
    const mjtNum* I = d->cinert + 10 * b;
    const mjtNum* cv = d->cvel + 6 * b;
    const double wx = cv[0], wy = cv[1], wz = cv[2], vx = cv[3], vy = cv[4], vz = cv[5];
    const double dx = I[6], dy = I[7], dz = I[8], mb = I[9];  // m d and m
    hx += I[0] * wx + I[3] * wy + I[4] * wz + (dy * vz - dz * vy);
    hy += I[3] * wx + I[1] * wy + I[5] * wz + (dz * vx - dx * vz);
    hz += I[4] * wx + I[5] * wy + I[2] * wz + (dx * vy - dy * vx);
    px += mb * vx - (dy * wz - dz * wy);
    py += mb * vy - (dz * wx - dx * wz);
    pz += mb * vz - (dx * wy - dy * wx);
    mass += mb;
  }
  const Eigen::Vector3d p(px, py, pz);
  const Eigen::Vector3d h(hx, hy, hz);
  com_velocity = mass > 0.0 ? Eigen::Vector3d(p / mass) : Eigen::Vector3d::Zero();
  angular_momentum = h;
}

void convexHull(Eigen::Vector2d* points, int n, SupportPolygon& hull) noexcept {
  n = std::min(n, SupportPolygon::kCapacity);
  // lexicographic order by insertion (a handful of points: std::sort's setup costs more)
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d p = points[i];
    int j = i;
    for (; j > 0 &&
           (p.x() < points[j - 1].x() || (p.x() == points[j - 1].x() && p.y() < points[j - 1].y()));
         --j) {
      points[j] = points[j - 1];
    }
    points[j] = p;
  }
  // drop exact duplicates (several contacts at one point)
  n = static_cast<int>(std::unique(points, points + n) - points);
  if (n < 3) {
    for (int i = 0; i < n; ++i) hull.vertices[static_cast<std::size_t>(i)] = points[i];
    hull.size = n;
    return;
  }
  // Andrew's monotone chain: lower hull, then upper hull; 2n slots are enough for the chain
  std::array<Eigen::Vector2d, 2 * SupportPolygon::kCapacity> chain;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross2(chain[k - 2], chain[k - 1], points[i]) <= 0.0) --k;
    chain[k++] = points[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross2(chain[k - 2], chain[k - 1], points[i]) <= 0.0) --k;
    chain[k++] = points[i];
  }
  hull.size = std::min(k - 1, SupportPolygon::kCapacity);  // the last point repeats the first
  for (int i = 0; i < hull.size; ++i) hull.vertices[static_cast<std::size_t>(i)] = chain[i];
}

double SupportPolygon::signedDistance(const Eigen::Vector2d& p) const noexcept {
  if (size < 3) return -std::numeric_limits<double>::infinity();
  // inside a counter-clockwise convex polygon every edge has p on its left; the distance to the
  // boundary is the smallest edge distance (for points outside, the most violated edge)
  double inside = std::numeric_limits<double>::infinity();
  double outside = 0.0;
  bool is_outside = false;
  for (int i = 0; i < size; ++i) {
    const Eigen::Vector2d& a = vertices[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = vertices[static_cast<std::size_t>((i + 1) % size)];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len == 0.0) continue;
    const double d = cross2(a, b, p) / len;  // > 0 left of the edge
    if (d < 0.0) {
      is_outside = true;
      // distance to the segment, the true distance for the nearest violated edge
      const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
      outside = std::max(outside, (p - (a + t * e)).norm());
    }
    inside = std::min(inside, d);
  }
  return is_outside ? -outside : inside;
}

bool SupportPolygon::contains(const Eigen::Vector2d& p, double tolerance) const noexcept {
  return signedDistance(p) >= -tolerance;
}

GroundTruthComputer::GroundTruthComputer(const mjModel* m, const GroundTruthConfig& config)
    : config_(config) {
  root_ = requireId(m, mjOBJ_BODY, config.root_body, "body");
  left_sole_ = requireId(m, mjOBJ_GEOM, config.left_sole_geom, "geom");
  right_sole_ = requireId(m, mjOBJ_GEOM, config.right_sole_geom, "geom");
  floor_ = requireId(m, mjOBJ_GEOM, config.floor_geom, "geom");
  floor_z_ = m->geom_pos[3 * floor_ + 2];
  gravity_ = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm();
  // the robot is the subtree of the root body
  for (int b = 0; b < m->nbody; ++b) {
    int p = b;
    while (p > 0 && p != root_) p = m->body_parentid[p];
    if (p == root_) mass_ += m->body_mass[b];
  }
}

void GroundTruthComputer::compute(const mjModel* m, mjData* d, double time,
                                  GroundTruth& out) const noexcept {
  out.time = time;

  // CoM, CoM velocity and centroidal angular momentum of the root subtree
  const int r = root_;
  out.com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * r);
  rootMomentum(m, d, r, out.com_velocity, out.angular_momentum);
  // the true DCM: b = √(Δz/g) from the CoM's height above the floor, not a nominal height
  const double height = out.com.z() - floor_z_;
  out.dcm_time_constant =
      height > 0.0 && gravity_ > 0.0 ? std::sqrt(height / gravity_) : config_.dcm_time_constant;
  out.dcm = out.com + out.dcm_time_constant * out.com_velocity;
  out.pelvis_position = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * r);
  out.pelvis_quaternion = Eigen::Map<const Eigen::Vector4d>(d->xquat + 4 * r);

  // CoM acceleration from the external forces on the robot (cfrc_ext: contacts and xfrc_applied,
  // filled by mj_rnePostConstraint in the acceleration stage): m c̈ = Σ f_ext + m g
  Eigen::Vector3d f_ext = Eigen::Vector3d::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != r) continue;
    f_ext += Eigen::Map<const Eigen::Vector3d>(d->cfrc_ext + 6 * b + 3);
  }
  out.com_acceleration = f_ext / mass_ + Eigen::Map<const Eigen::Vector3d>(m->opt.gravity);

  // sole contacts: force on the robot in W, contact state, CoP about the floor plane
  std::array<Eigen::Vector2d, SupportPolygon::kCapacity> points;
  int n_points = 0;
  out.left_contact = out.right_contact = false;
  out.left_normal_force = out.right_normal_force = 0.0;
  out.ground_force.setZero();
  double sum_fz = 0.0, sum_x = 0.0, sum_y = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool g1_robot = c.geom1 == left_sole_ || c.geom1 == right_sole_;
    const bool g2_robot = c.geom2 == left_sole_ || c.geom2 == right_sole_;
    if (g1_robot == g2_robot) continue;  // not a sole-floor pair
    const int sole = g1_robot ? c.geom1 : c.geom2;
    mjtNum f_contact[6];
    mj_contactForce(m, d, i, f_contact);
    // contact frame rows: normal (geom1 → geom2), two tangents; the force acts on geom2
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(c.frame);
    Eigen::Vector3d f =
        frame.transpose() * Eigen::Vector3d(f_contact[0], f_contact[1], f_contact[2]);
    if (g1_robot) f = -f;
    const Eigen::Vector3d p(c.pos[0], c.pos[1], c.pos[2]);
    out.ground_force += f;
    (sole == left_sole_ ? out.left_normal_force : out.right_normal_force) += f.z();
    (sole == left_sole_ ? out.left_contact : out.right_contact) = true;
    // CoP on the plane z = h: moments about (p_x, p_y, h) vanish in x and y
    const double dz = p.z() - floor_z_;
    sum_fz += f.z();
    sum_x += p.x() * f.z() - dz * f.x();
    sum_y += p.y() * f.z() - dz * f.y();
    if (n_points < SupportPolygon::kCapacity)
      points[static_cast<std::size_t>(n_points++)] = p.head<2>();
  }
  if (sum_fz > 0.0) {
    out.cop = Eigen::Vector3d(sum_x / sum_fz, sum_y / sum_fz, floor_z_);
  } else {
    out.cop.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  convexHull(points.data(), n_points, out.support_polygon);
}

}  // namespace ow::sim
