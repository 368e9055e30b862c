// The 2-D parts of a frame drawn over the 3-D view: the DCM inset (lower left) and the time plot
// (lower right).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "ow/renders/offscreen_renderer.hpp"

namespace ow::renders {

namespace {

constexpr double kPi = 3.14159265358979323846;

// the inset's colours: a light map so the pure marker colours stand out
constexpr Rgba kInsetBackground{0.96F, 0.96F, 0.96F, 1.0F};
constexpr Rgba kInsetGrid{0.80F, 0.80F, 0.82F, 1.0F};
constexpr Rgba kInsetInk{0.0F, 0.0F, 0.0F, 1.0F};
constexpr Rgba kTrail{0.45F, 0.6F, 1.0F, 1.0F};

/// A filled w x h px rectangle centred at (x, y) (OpenGL pixels), drawn only where it lies
/// inside clip.
void box(const mjrRect& clip, double x, double y, int w, int h, const Rgba& c) {
  int left = static_cast<int>(std::lround(x - 0.5 * w));
  int bottom = static_cast<int>(std::lround(y - 0.5 * h));
  int right = left + w;
  int top = bottom + h;
  left = std::max(left, clip.left);
  bottom = std::max(bottom, clip.bottom);
  right = std::min(right, clip.left + clip.width);
  top = std::min(top, clip.bottom + clip.height);
  if (right <= left || top <= bottom) return;
  mjr_rectangle({left, bottom, right - left, top - bottom}, c[0], c[1], c[2], c[3]);
}

/// A square ring of outer side `side` and line width w centred at (x, y).
void ring(const mjrRect& clip, double x, double y, int side, int w, const Rgba& c) {
  const double off = 0.5 * (side - w);
  box(clip, x, y - off, side, w, c);
  box(clip, x, y + off, side, w, c);
  box(clip, x - off, y, w, side, c);
  box(clip, x + off, y, w, side, c);
}

/// A "plus" of arm-to-arm length `side` and line width w centred at (x, y).
void cross(const mjrRect& clip, double x, double y, int side, int w, const Rgba& c) {
  box(clip, x, y, side, w, c);
  box(clip, x, y, w, side, c);
}

/// A white frame of width w around viewport.
void frameAround(const mjrRect& v, int w) {
  mjr_rectangle({v.left - w, v.bottom - w, v.width + 2 * w, w}, 1, 1, 1, 1);
  mjr_rectangle({v.left - w, v.bottom + v.height, v.width + 2 * w, w}, 1, 1, 1, 1);
  mjr_rectangle({v.left - w, v.bottom, w, v.height}, 1, 1, 1, 1);
  mjr_rectangle({v.left + v.width, v.bottom, w, v.height}, 1, 1, 1, 1);
}

/// The round step (1, 2 or 5 · 10^n m) nearest above span / 6: grid and scale-bar length.
double gridStep(double span) {
  const double raw = span / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

/// "2 cm", "5 mm", "10 cm": a length in m printed in mm below 1 cm, else in cm.
void formatLength(double metres, char* text, std::size_t size) {
  if (metres < 0.00999) {
    std::snprintf(text, size, "%g mm", 1000.0 * metres);
  } else {
    std::snprintf(text, size, "%g cm", 100.0 * metres);
  }
}

}  // namespace

mjrRect OffscreenRenderer::insetViewport() const {
  if (!settings_.inset) return {0, 0, 0, 0};
  const int side = static_cast<int>(settings_.inset_fraction * settings_.height);
  const int margin = settings_.height / 60;
  return {margin, margin, side, side};
}

Vec2 OffscreenRenderer::insetPixel(const Vec2& centre_W, const Vec2& p_W) const {
  // world-aligned top view: x to the right, y up, inset_span metres across the inset's height
  const mjrRect v = insetViewport();
  const double px_per_m = v.height / settings_.inset_span;
  return {v.left + 0.5 * v.width + px_per_m * (p_W[0] - centre_W[0]),
          v.bottom + 0.5 * v.height + px_per_m * (p_W[1] - centre_W[1])};
}

void OffscreenRenderer::drawInset(const FrameOverlay& overlay) {
  const mjrRect v = insetViewport();
  if (v.width <= 0) return;
  const OverlayStyle& style = settings_.style;
  const int k = std::max(1, static_cast<int>(std::lround(settings_.height / 720.0)));
  mjr_rectangle(v, kInsetBackground[0], kInsetBackground[1], kInsetBackground[2], 1);
  frameAround(v, std::max(1, settings_.height / 360));
  if (!overlay.dcm_true_W) return;  // centred on the true DCM: nothing to show without it
  const Vec2 c = {(*overlay.dcm_true_W)[0], (*overlay.dcm_true_W)[1]};
  auto at = [&](double x, double y) { return insetPixel(c, {x, y}); };

  // world-fixed grid: it moves under the DCM as the robot moves
  const double step = gridStep(settings_.inset_span);
  const double half = 0.5 * settings_.inset_span * v.width / v.height;
  for (double x = std::ceil((c[0] - half) / step) * step; x < c[0] + half; x += step) {
    box(v, at(x, c[1])[0], v.bottom + 0.5 * v.height, k, v.height, kInsetGrid);
  }
  const double half_y = 0.5 * settings_.inset_span;
  for (double y = std::ceil((c[1] - half_y) / step) * step; y < c[1] + half_y; y += step) {
    box(v, v.left + 0.5 * v.width, at(c[0], y)[1], v.width, k, kInsetGrid);
  }

  // recent error trail (estimate − truth, drawn around the true DCM), then the 2σ ellipse
  for (const Vec2& e : overlay.dcm_error_trail_W) {
    const Vec2 p = at(c[0] + e[0], c[1] + e[1]);
    box(v, p[0], p[1], 3 * k, 3 * k, kTrail);
  }
  if (overlay.dcm_est_W && overlay.dcm_est_cov_xy) {
    const Ellipse2 e = covarianceEllipse(*overlay.dcm_est_cov_xy, style.ellipse_sigma);
    const double ca = std::cos(e.angle);
    const double sa = std::sin(e.angle);
    for (int i = 0; i < 48; ++i) {
      const double u = e.major * std::cos(2.0 * kPi * i / 48);
      const double w = e.minor * std::sin(2.0 * kPi * i / 48);
      const Vec2 p =
          at((*overlay.dcm_est_W)[0] + ca * u - sa * w, (*overlay.dcm_est_W)[1] + sa * u + ca * w);
      box(v, p[0], p[1], 2 * k, 2 * k, kTrail);
    }
  }

  // markers, sized in pixels: LIPM point ring, true DCM cross, estimate square on top
  if (overlay.capture_point_W) {
    const Vec2 p = at((*overlay.capture_point_W)[0], (*overlay.capture_point_W)[1]);
    ring(v, p[0], p[1], 18 * k, 3 * k, style.capture_point);
  }
  const Vec2 t = at(c[0], c[1]);
  cross(v, t[0], t[1], 20 * k, 3 * k, style.dcm_true);
  if (overlay.dcm_est_W) {
    const Vec2 p = at((*overlay.dcm_est_W)[0], (*overlay.dcm_est_W)[1]);
    box(v, p[0], p[1], 10 * k, 10 * k, style.dcm_est);
  }

  // scale bar (one grid step) and the title
  char length[32];
  formatLength(step, length, sizeof(length));
  const int bar = static_cast<int>(std::lround(step * v.height / settings_.inset_span));
  const int margin = gl_.charHeight / 2;
  mjr_rectangle({v.left + margin, v.bottom + margin, bar, 4 * k}, kInsetInk[0], kInsetInk[1],
                kInsetInk[2], 1);
  mjr_label({v.left + margin, v.bottom + margin + 5 * k, std::max(bar, 4 * gl_.charHeight),
             gl_.charHeight + 2},
            mjFONT_NORMAL, length, kInsetBackground[0], kInsetBackground[1], kInsetBackground[2], 1,
            0, 0, 0, &gl_);
  mjr_label({v.left + 2, v.bottom + v.height - gl_.charHeight - 4, v.width - 4, gl_.charHeight + 2},
            mjFONT_NORMAL, "DCM top view, x right, y up", kInsetBackground[0], kInsetBackground[1],
            kInsetBackground[2], 1, 0, 0, 0, &gl_);
}

mjrRect OffscreenRenderer::plotViewport() const {
  if (!settings_.plot || plot_points_ == 0) return {0, 0, 0, 0};
  const int margin = settings_.height / 60;
  const mjrRect inset = insetViewport();
  const int left = inset.width > 0 ? inset.left + inset.width + 2 * margin : margin;
  const int height = static_cast<int>(settings_.plot_fraction * settings_.height);
  return {left, margin, std::max(0, settings_.width - left - margin), height};
}

void OffscreenRenderer::setTimePlot(const TimePlot& plot) {
  if (!figure_) figure_ = std::make_unique<mjvFigure>();
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);

  // at most mjMAXLINEPNT points: the largest value of each bucket keeps the peaks
  const std::size_t n = std::min(plot.time.size(), plot.value.size());
  const std::size_t buckets = std::min<std::size_t>(n, mjMAXLINEPNT);
  plot_points_ = 0;
  std::vector<double> values;  // for the y range
  for (std::size_t b = 0; b < buckets; ++b) {
    double best = std::nan("");
    for (std::size_t i = b * n / buckets; i < (b + 1) * n / buckets; ++i) {
      if (std::isfinite(plot.value[i]) && !(plot.value[i] <= best)) best = plot.value[i];
    }
    if (!std::isfinite(best)) continue;
    const double t = plot.time[b * n / buckets];
    for (int line = 0; line < 2; ++line) {
      f.linedata[line][2 * plot_points_] = static_cast<float>(t);
      f.linedata[line][2 * plot_points_ + 1] = static_cast<float>(best);
    }
    values.push_back(best);
    ++plot_points_;
  }
  if (plot_points_ == 0) return;
  // y up to 1.2 x the 98th percentile: a start-up transient does not flatten the rest
  std::sort(values.begin(), values.end());
  const double top = 1.2 * values[static_cast<std::size_t>(0.98 * (values.size() - 1))];

  // whole series grey, the part up to the frame's time blue, a cursor at that time
  f.linepnt[0] = static_cast<int>(plot_points_);
  f.linergb[0][0] = f.linergb[0][1] = f.linergb[0][2] = 0.55F;
  f.linergb[1][0] = 0.35F;
  f.linergb[1][1] = 0.55F;
  f.linergb[1][2] = 1.0F;
  f.linewidth = 2.0F;
  f.flg_extend = 0;
  f.flg_selection = 1;
  f.range[0][0] = static_cast<float>(plot.time.front());
  f.range[0][1] = static_cast<float>(std::max(plot.time.back(), plot.time.front() + 1e-3));
  f.range[1][0] = 0.0F;
  f.range[1][1] = static_cast<float>(top > 0.0 ? 1.1 * top : 1.0);
  f.gridsize[0] = 11;
  f.gridsize[1] = 3;
  std::snprintf(f.xformat, sizeof(f.xformat), "%s",
                tickLabelFormat(f.range[0][1] - f.range[0][0], f.gridsize[0]).c_str());
  std::snprintf(f.yformat, sizeof(f.yformat), "%s",
                tickLabelFormat(f.range[1][1] - f.range[1][0], f.gridsize[1]).c_str());
  // the title as the blue line's legend: a figure title takes a third of a short plot's height
  f.flg_legend = 1;
  std::snprintf(f.linename[1], sizeof(f.linename[1]), "%s", plot.title.c_str());
}

void OffscreenRenderer::drawPlot(const FrameOverlay& overlay) {
  const mjrRect v = plotViewport();
  if (v.width <= 0 || v.height <= 0) return;
  mjvFigure& f = *figure_;
  // the blue part: points up to the frame's time
  int shown = 0;
  while (shown < static_cast<int>(plot_points_) && f.linedata[1][2 * shown] <= overlay.time) {
    ++shown;
  }
  f.linepnt[1] = shown;
  f.selection = static_cast<float>(overlay.time);
  mjr_figure(v, &f, &gl_);
}

std::string tickLabelFormat(double range, int grid) {
  const double step = range / std::max(1, grid - 1);
  int decimals = 0;
  while (decimals < 3 && step * std::pow(10.0, decimals) < 0.999) ++decimals;
  return "%." + std::to_string(decimals) + "f";
}

}  // namespace ow::renders
