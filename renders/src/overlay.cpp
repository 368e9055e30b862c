#include "ow/renders/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ow::renders {
namespace {

// z of each ground marker's centre above the ground (m): smaller discs sit higher, so markers
// that coincide (at rest the CoM, DCM and capture point do) show as nested rings, not z-fighting
constexpr double kEllipseZ = 0.013;  // above the discs: a translucent film over them
constexpr double kPolygonZ = 0.003;
constexpr double kDiscHalfHeight = 0.001;

// a marker geom: no specular highlight, emissive, so lighting and shadows leave its colour exact
mjvGeom* nextGeom(mjvScene* scn) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  return &scn->geoms[scn->ngeom];
}

void finishGeom(mjvScene* scn, mjvGeom* g, float emission) {
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  g->emission = emission;
  g->specular = 0.0F;
  g->shininess = 0.0F;
  g->reflectance = 0.0F;
  g->transparent = g->rgba[3] < 1.0F ? 1 : 0;
  ++scn->ngeom;
}

bool addDisc(mjvScene* scn, const Vec3& p_W, double radius, double z, const Rgba& rgba) {
  mjvGeom* g = nextGeom(scn);
  if (g == nullptr) return false;
  const mjtNum size[3] = {radius, radius, kDiscHalfHeight};
  const mjtNum pos[3] = {p_W[0], p_W[1], z};
  mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, nullptr, rgba.data());
  // mjv_initGeom fills a cylinder's size[2] from size[0] (as a geom with one size); a disc
  // needs its own half-height
  for (int i = 0; i < 3; ++i) g->size[i] = static_cast<float>(size[i]);
  finishGeom(scn, g, 1.0F);
  return true;
}

bool addEllipse(mjvScene* scn, const Vec3& p_W, const Ellipse2& e, double z, const Rgba& rgba) {
  mjvGeom* g = nextGeom(scn);
  if (g == nullptr) return false;
  // flat ellipsoid; a tiny floor keeps a degenerate covariance visible as a line
  const mjtNum size[3] = {std::max(e.major, 1e-4), std::max(e.minor, 1e-4), 0.0005};
  const mjtNum pos[3] = {p_W[0], p_W[1], z};
  const double c = std::cos(e.angle);
  const double s = std::sin(e.angle);
  const mjtNum mat[9] = {c, -s, 0, s, c, 0, 0, 0, 1};  // rotation about z, row-major
  mjv_initGeom(g, mjGEOM_ELLIPSOID, size, pos, mat, rgba.data());
  for (int i = 0; i < 3; ++i) g->size[i] = static_cast<float>(size[i]);
  finishGeom(scn, g, 0.6F);
  return true;
}

bool addConnector(mjvScene* scn, int type, double width, const Vec3& a, const Vec3& b,
                  const Rgba& rgba, float emission) {
  mjvGeom* g = nextGeom(scn);
  if (g == nullptr) return false;
  mjv_initGeom(g, type, nullptr, nullptr, nullptr, rgba.data());
  mjv_makeConnector(g, type, width, a[0], a[1], a[2], b[0], b[1], b[2]);
  finishGeom(scn, g, emission);
  return true;
}

}  // namespace

Ellipse2 covarianceEllipse(const std::array<double, 4>& cov, double n_sigma) {
  // symmetric 2x2 eigenvalues: mean ± sqrt(((a−d)/2)² + b²)
  const double a = cov[0];
  const double b = 0.5 * (cov[1] + cov[2]);
  const double d = cov[3];
  const double mean = 0.5 * (a + d);
  const double radius = std::hypot(0.5 * (a - d), b);
  const double l_major = std::max(mean + radius, 0.0);
  const double l_minor = std::max(mean - radius, 0.0);
  // major-axis direction: angle = ½ atan2(2b, a − d)
  Ellipse2 e;
  e.major = n_sigma * std::sqrt(l_major);
  e.minor = n_sigma * std::sqrt(l_minor);
  e.angle = 0.5 * std::atan2(2.0 * b, a - d);
  return e;
}

/// The closed loop through `points` on the ground as thin capsules; false once the scene is full.
template <typename Points>
bool addLoop(mjvScene* scn, const Points& points, double z, const OverlayStyle& style,
             const Rgba& rgba) {
  for (std::size_t i = 0; i < points.size() && points.size() >= 2; ++i) {
    const Vec2& p = points[i];
    const Vec2& q = points[(i + 1) % points.size()];
    if (!addConnector(scn, mjGEOM_CAPSULE, 0.5 * style.line_width, {p[0], p[1], z}, {q[0], q[1], z},
                      rgba, 1.0F)) {
      return false;
    }
  }
  return true;
}

int addOverlayGeoms(const FrameOverlay& overlay, const OverlayStyle& style, mjvScene* scn) {
  const int before = scn->ngeom;
  const double z0 = style.ground_height;
  const double r0 = style.marker_radius;

  // planned footsteps: sole outlines (the stance rows are where the feet stood: not drawn)
  if (overlay.footsteps) {
    for (const Footprint& f : *overlay.footsteps) {
      if (f.kind == "stance") continue;
      const auto corners = footprintCorners(f.plan, f.plan_yaw, f.half_length, f.half_width);
      if (!addLoop(scn, corners, z0 + kPolygonZ, style, style.footstep)) {
        return scn->ngeom - before;
      }
    }
  }

  // support polygon edges (closed loop)
  if (!addLoop(scn, overlay.support_polygon_W, z0 + kPolygonZ, style, style.support_polygon)) {
    return scn->ngeom - before;
  }

  // estimated DCM covariance ellipse
  if (overlay.dcm_est_W && overlay.dcm_est_cov_xy) {
    addEllipse(scn, *overlay.dcm_est_W,
               covarianceEllipse(*overlay.dcm_est_cov_xy, style.ellipse_sigma), z0 + kEllipseZ,
               style.dcm_est_ellipse);
  }

  // ground discs, largest lowest: CoM, true DCM, estimated DCM, capture point, CoP
  struct Disc {
    const std::optional<Vec3>* point;
    double radius_fraction;
    const Rgba* rgba;
  };
  const Disc discs[] = {{&overlay.com_W, 1.0, &style.com},
                        {&overlay.dcm_true_W, 0.8, &style.dcm_true},
                        {&overlay.dcm_est_W, 0.62, &style.dcm_est},
                        {&overlay.capture_point_W, 0.45, &style.capture_point},
                        {&overlay.cop_W, 0.3, &style.cop}};
  int layer = 1;
  for (const Disc& disc : discs) {
    if (disc.point->has_value()) {
      const double z = z0 + 2.0 * kDiscHalfHeight * layer;  // top face at z + half height
      if (!addDisc(scn, **disc.point, disc.radius_fraction * r0, z, *disc.rgba)) break;
    }
    ++layer;
  }

  // push arrow: head at the point of application, tail up-force
  if (overlay.push.active) {
    const Vec3& f = overlay.push.force_W;
    const double norm = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (norm > 0.0) {
      const double length =
          std::clamp(style.push_scale * norm, style.push_min_length, style.push_max_length);
      const Vec3& head = overlay.push.point_W;
      const Vec3 tail = {head[0] - length * f[0] / norm, head[1] - length * f[1] / norm,
                         head[2] - length * f[2] / norm};
      addConnector(scn, mjGEOM_ARROW, style.push_width, tail, head, style.push, 0.5F);
    }
  }
  return scn->ngeom - before;
}

std::vector<LegendEntry> legendEntries(const OverlayStyle& style) {
  char sigma[48];
  std::snprintf(sigma, sizeof(sigma), "DCM estimated, %g-sigma", style.ellipse_sigma);
  return {{"CoM true", style.com},    {"DCM true", style.dcm_true},
          {sigma, style.dcm_est},     {"LIPM capture point", style.capture_point},
          {"CoP", style.cop},         {"support polygon", style.support_polygon},
          {"push force", style.push}, {"planned footsteps", style.footstep}};
}

}  // namespace ow::renders
