#pragma once
// Per-frame overlay data (plain values, no harness types) and the 3-D marker geoms it becomes.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "ow/renders/footprints.hpp"

namespace ow::renders {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using Rgba = std::array<float, 4>;

/// A push acting on the robot: drawn as an arrow whose head touches the point of application.
struct PushArrow {
  bool active = false;  ///< true while the push acts
  Vec3 point_W{};       ///< point of application in world frame W (m)
  Vec3 force_W{};       ///< force in world frame W (N)
};

/// What one video frame shows besides the robot. Every point is in world frame W; a point is
/// drawn at its ground projection (x, y, ground height) and only when present.
struct FrameOverlay {
  double time = 0.0;                                    ///< simulation time (s), printed top-left
  std::optional<Vec3> com_W;                            ///< true centre of mass (m)
  std::optional<Vec3> dcm_true_W;                       ///< true divergent component of motion (m)
  std::optional<Vec3> dcm_est_W;                        ///< estimated DCM (m)
  std::optional<std::array<double, 4>> dcm_est_cov_xy;  ///< estimated DCM x-y covariance, 2x2
                                                        ///< row-major (m²); drawn as a 2σ ellipse
  std::optional<Vec3> capture_point_W;                  ///< LIPM capture point ξ = x + ẋ/ω (m)
  std::optional<Vec3> cop_W;                            ///< centre of pressure (m)
  std::vector<Vec2> support_polygon_W;  ///< support polygon vertices (x, y) in order (m)
  PushArrow push;                       ///< push force, drawn while active
  std::optional<double> dcm_error;      ///< |estimated − true DCM| (m), printed in mm
  /// estimated − true DCM (x, y in W, m) at recent times, oldest first: the DCM inset draws it
  /// around the true DCM as the recent error trail
  std::vector<Vec2> dcm_error_trail_W;
  /// the run's footsteps (footsteps.csv; the same for every frame, so shared): the planned ones
  /// (walk and recovery rows) are drawn as sole outlines on the ground; null or empty: none
  std::shared_ptr<const std::vector<Footprint>> footsteps;
};

/// A time series for the plot under the video (e.g. the DCM error over the whole clip).
struct TimePlot {
  std::vector<double> time;   ///< ascending (s)
  std::vector<double> value;  ///< one per time, in the plot's unit; NaN: no value
  std::string title;          ///< e.g. "DCM error (mm)"
};

/// Colours and sizes of the markers. Colours are pure channel mixes (0 or 1) and markers are
/// drawn emissive without specular light, so a marker pixel has exactly its colour (the pixel
/// test relies on that); the covariance ellipse and the arrow are the exceptions.
struct OverlayStyle {
  Rgba com{1, 1, 0, 1};                        ///< true CoM: yellow
  Rgba dcm_true{1, 0, 0, 1};                   ///< true DCM: red
  Rgba dcm_est{0, 0, 1, 1};                    ///< estimated DCM: blue
  Rgba dcm_est_ellipse{0.2F, 0.4F, 1, 0.35F};  ///< its 2σ ellipse: translucent blue
  Rgba capture_point{1, 0, 1, 1};              ///< LIPM capture point: magenta
  Rgba cop{0, 1, 0, 1};                        ///< CoP: green
  Rgba support_polygon{0, 1, 1, 1};            ///< support polygon edges: cyan
  Rgba push{1, 0.45F, 0, 1};                   ///< push arrow: orange
  Rgba footstep{0, 0, 0, 1};                   ///< planned footstep outlines: black
  double ground_height = 0.0;                  ///< z of the ground the points are projected on (m)
  double marker_radius = 0.045;   ///< CoM disc radius (m); the others are nested inside it
  double ellipse_sigma = 2.0;     ///< covariance ellipse half-axes in standard deviations
  double line_width = 0.006;      ///< support polygon edge diameter (m)
  double push_scale = 0.004;      ///< arrow length per newton (m/N), clamped below
  double push_min_length = 0.15;  ///< shortest drawn arrow (m)
  double push_max_length = 1.0;   ///< longest drawn arrow (m)
  double push_width = 0.03;       ///< arrow shaft width (m)
};

/// Half-axes and orientation of the n-σ ellipse of a 2x2 covariance.
struct Ellipse2 {
  double major = 0.0;  ///< semi-major axis (m)
  double minor = 0.0;  ///< semi-minor axis (m)
  double angle = 0.0;  ///< angle of the major axis from +x, counter-clockwise (rad)
};

/// Eigen-decomposes the symmetric 2x2 covariance cov (row-major, m²) into the n_sigma ellipse;
/// negative eigenvalues (round-off) are clamped to zero.
Ellipse2 covarianceEllipse(const std::array<double, 4>& cov, double n_sigma);

/// Appends the overlay's marker geoms to scn (after mjv_updateScene), stopping silently at
/// scn->maxgeom; returns how many geoms it added.
int addOverlayGeoms(const FrameOverlay& overlay, const OverlayStyle& style, mjvScene* scn);

/// One legend line: label and colour of a marker kind.
struct LegendEntry {
  std::string label;
  Rgba rgba;
};

/// Legend lines for the markers of style, in the order they are drawn.
std::vector<LegendEntry> legendEntries(const OverlayStyle& style);

/// printf format of a plot axis's tick labels ("%.Nf"): as many decimals N (0 … 3) as its tick
/// step, `range` over `grid` − 1 intervals, needs, so that a 3 s axis reads 0, 0.3, 0.6 … (not
/// 0, 0, 1 …).
std::string tickLabelFormat(double range, int grid);

}  // namespace ow::renders
