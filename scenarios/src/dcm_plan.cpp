// DCM walking pattern generator (Englsberger, Ott, Albu-Schäffer, IEEE T-RO 2015); equation
// numbers (W1 …) refer to docs/walking.md, which maps them to the paper's sections.
#include "ow/scenarios/dcm_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ow::walking {

namespace {

using Eigen::Vector3d;
using Segment = DcmPlan::Segment;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ow::walking::plan: " + what);
}

bool positiveFinite(double v) {
  return v > 0.0 && std::isfinite(v);
}

// the inputs the math needs: positive finite times and parameters, finite poses and start
void checkInputs(const Stance& stance, const std::vector<Footstep>& steps, const DcmStart& start,
                 const DcmPlanParams& params) {
  require(positiveFinite(params.com_height), "expected com_height > 0 and finite");
  require(positiveFinite(params.gravity), "expected gravity > 0 and finite");
  require(params.double_support_split >= 0.0 && params.double_support_split <= 1.0,
          "expected double_support_split in [0, 1]");
  require(positiveFinite(params.final_double_support_time),
          "expected final_double_support_time > 0 and finite");
  require(stance.left.position.allFinite() && std::isfinite(stance.left.yaw) &&
              stance.right.position.allFinite() && std::isfinite(stance.right.yaw),
          "expected a finite stance");
  require(start.com.allFinite() && start.com_velocity.allFinite() && start.dcm_velocity.allFinite(),
          "expected a finite start state");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Footstep& s = steps[k];
    const std::string at = "steps[" + std::to_string(k) + "]";
    require(s.position.allFinite() && std::isfinite(s.yaw), at + ": expected a finite pose");
    require(positiveFinite(s.step_time), at + ": expected step_time > 0 and finite");
    require(positiveFinite(s.double_support_time),
            at + ": expected double_support_time > 0 and finite");
  }
}

Vector3d lift(const Eigen::Vector2d& ground, double height) {
  return {ground.x(), ground.y(), height};
}

// VRP waypoints (W4): z₀ above the support foot of each footstep (the latest pose of the other
// foot), then z₀ above the final mid-feet point
std::vector<Vector3d> vrpWaypoints(const Stance& stance, const std::vector<Footstep>& steps,
                                   double z0) {
  std::vector<Vector3d> vrp;
  vrp.reserve(steps.size() + 1);
  Eigen::Vector2d left = stance.left.position;
  Eigen::Vector2d right = stance.right.position;
  for (const Footstep& step : steps) {
    vrp.push_back(lift(step.foot == Side::kLeft ? right : left, z0));
    (step.foot == Side::kLeft ? left : right) = step.position;
  }
  vrp.push_back(lift(0.5 * (left + right), z0));
  return vrp;
}

// phase timing (W6): double support k of D_k split α_k / (1 − α_k) about the nominal switch into
// VRP k, then the single support of footstep k; the start shift has α_0 = 0
struct Timeline {
  std::vector<double> ds_begin;     // start of double support k (s)
  std::vector<double> ds_duration;  // D_k (s)
  std::vector<double> split;        // α_k
  std::vector<double> switch_time;  // t_k = ds_begin_k + α_k D_k (s)
};

Timeline timeline(const std::vector<Footstep>& steps, const DcmPlanParams& params) {
  const std::size_t n = steps.size();
  Timeline tl;
  double t = 0.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const double d = k < n ? steps[k].double_support_time : params.final_double_support_time;
    const double a = k == 0 ? 0.0 : params.double_support_split;
    tl.ds_begin.push_back(t);
    tl.ds_duration.push_back(d);
    tl.split.push_back(a);
    tl.switch_time.push_back(t + a * d);
    if (k < n) t += d + steps[k].step_time;  // footstep k lands here: double support k + 1
  }
  return tl;
}

// backward recursion (W7), from rest at the final VRP: ξ_ini,N = r_N and
// ξ_ini,k = r_k + e^{−ω T_k} (ξ_ini,k+1 − r_k) with T_k = t_{k+1} − t_k; ξ_eos,k = ξ_ini,k+1
void backwardRecursion(const std::vector<Vector3d>& vrp, const Timeline& tl, double omega,
                       std::vector<Vector3d>& ini, std::vector<Vector3d>& eos) {
  const std::size_t n = vrp.size() - 1;
  ini.assign(n + 1, vrp[n]);
  eos.assign(n + 1, vrp[n]);
  for (std::size_t k = n; k-- > 0;) {
    const double duration = tl.switch_time[k + 1] - tl.switch_time[k];
    eos[k] = ini[k + 1];
    ini[k] = vrp[k] + std::exp(-omega * duration) * (eos[k] - vrp[k]);
  }
}

// cubic Hermite DCM (W9) from (p0, v0) at s = 0 to (p1, v1) at s = T
Eigen::Matrix<double, 3, 4> hermite(const Vector3d& p0, const Vector3d& v0, const Vector3d& p1,
                                    const Vector3d& v1, double T) {
  Eigen::Matrix<double, 3, 4> c;
  c.col(0) = p0;
  c.col(1) = v0;
  c.col(2) = (3.0 * (p1 - p0) / T - 2.0 * v0 - v1) / T;
  c.col(3) = (2.0 * (p0 - p1) / T + v0 + v1) / (T * T);
  return c;
}

// the DCM and its derivatives ξ, ξ', ξ'', ξ''' of a cubic at s
void cubicAt(const Eigen::Matrix<double, 3, 4>& c, double s, Vector3d& d0, Vector3d& d1,
             Vector3d& d2, Vector3d& d3) {
  d0 = c.col(0) + s * (c.col(1) + s * (c.col(2) + s * c.col(3)));
  d1 = c.col(1) + s * (2.0 * c.col(2) + 3.0 * s * c.col(3));
  d2 = 2.0 * c.col(2) + 6.0 * s * c.col(3);
  d3 = 6.0 * c.col(3);
}

// DCM, DCM velocity and CoM of `seg` at s = t − begin (W5, W10–W12)
void evaluate(const Segment& seg, double s, double omega, Vector3d& xi, Vector3d& xi_dot,
              Vector3d& com) {
  const double decay = std::exp(-omega * s);
  switch (seg.kind) {
    case Segment::Kind::kExponential: {
      // ξ = r + (ξ_b − r) e^{ωs} (W5); x = r + e^{−ωs}(x_b − r) + (ξ_b − r) sinh ωs (W10)
      const Vector3d offset = seg.dcm_begin - seg.vrp;
      const double grow = std::exp(omega * s);
      xi = seg.vrp + offset * grow;
      xi_dot = omega * offset * grow;
      com = seg.vrp + decay * (seg.com_begin - seg.vrp) + offset * std::sinh(omega * s);
      return;
    }
    case Segment::Kind::kCubic: {
      // x = p(s) + (x_b − p(0)) e^{−ωs}, p = ξ − ξ'/ω + ξ''/ω² − ξ'''/ω³ (W11)
      Vector3d d1, d2, d3;
      cubicAt(seg.cubic, s, xi, d1, d2, d3);
      xi_dot = d1;
      const Eigen::Matrix<double, 3, 4>& c = seg.cubic;
      const double w2 = omega * omega;
      const Vector3d p = xi - d1 / omega + d2 / w2 - d3 / (w2 * omega);
      const Vector3d p0 =
          c.col(0) - c.col(1) / omega + 2.0 * c.col(2) / w2 - 6.0 * c.col(3) / (w2 * omega);
      com = p + decay * (seg.com_begin - p0);
      return;
    }
    case Segment::Kind::kRest:
      // ξ = r, x = r + e^{−ωs}(x_b − r) (W12)
      xi = seg.vrp;
      xi_dot.setZero();
      com = seg.vrp + decay * (seg.com_begin - seg.vrp);
      return;
  }
}

// double support k (W8, W9): from ξ_iniDS,k (or the start state for k = 0) to ξ_eoDS,k, both
// with the exponential's velocity ω (ξ − r)
Segment doubleSupport(std::size_t k, const std::vector<Vector3d>& vrp,
                      const std::vector<Vector3d>& ini, const Timeline& tl, double omega,
                      const Vector3d& xi0, const Vector3d& xi0_dot) {
  const double d = tl.ds_duration[k];
  const double a = tl.split[k];
  Vector3d p0 = xi0, v0 = xi0_dot;
  if (k > 0) {
    // ξ_iniDS,k = r_k−1 + e^{−ω α D_k} (ξ_ini,k − r_k−1), on VRP k − 1's exponential
    p0 = vrp[k - 1] + std::exp(-omega * a * d) * (ini[k] - vrp[k - 1]);
    v0 = omega * (p0 - vrp[k - 1]);
  }
  // ξ_eoDS,k = r_k + e^{ω (1 − α) D_k} (ξ_ini,k − r_k), on VRP k's exponential
  const Vector3d p1 = vrp[k] + std::exp(omega * (1.0 - a) * d) * (ini[k] - vrp[k]);
  const Vector3d v1 = omega * (p1 - vrp[k]);
  Segment seg;
  seg.kind = Segment::Kind::kCubic;
  seg.begin = tl.ds_begin[k];
  seg.cubic = hermite(p0, v0, p1, v1, d);
  seg.phase = Phase::kDoubleSupport;
  seg.step_index = static_cast<int>(k);
  return seg;
}

// the pieces in time order: DS 0, SS 0, DS 1, …, SS N−1, DS N, rest
std::vector<Segment> buildSegments(const std::vector<Footstep>& steps,
                                   const std::vector<Vector3d>& vrp,
                                   const std::vector<Vector3d>& ini, const Timeline& tl,
                                   double omega, const Vector3d& xi0, const Vector3d& xi0_dot) {
  const std::size_t n = steps.size();
  std::vector<Segment> segments;
  segments.reserve(2 * n + 2);
  for (std::size_t k = 0; k <= n; ++k) {
    const Segment ds = doubleSupport(k, vrp, ini, tl, omega, xi0, xi0_dot);
    Vector3d p1, v1, d2, d3;
    cubicAt(ds.cubic, tl.ds_duration[k], p1, v1, d2, d3);
    segments.push_back(ds);
    // then single support on VRP k (W5), or the rest over the final VRP
    Segment next;
    next.kind = k < n ? Segment::Kind::kExponential : Segment::Kind::kRest;
    next.begin = tl.ds_begin[k] + tl.ds_duration[k];
    next.vrp = vrp[k];
    next.dcm_begin = k < n ? p1 : vrp[k];
    next.phase = k < n ? Phase::kSingleSupport : Phase::kStanding;
    if (k < n) next.support_foot = opposite(steps[k].foot);
    next.step_index = static_cast<int>(k);
    segments.push_back(next);
  }
  return segments;
}

// the CoM at each piece's start, forward from the start CoM by the closed forms (W10–W12)
void integrateCom(std::vector<Segment>& segments, double omega, const Vector3d& com0) {
  segments.front().com_begin = com0;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    Vector3d xi, xi_dot, com;
    evaluate(segments[i], segments[i + 1].begin - segments[i].begin, omega, xi, xi_dot, com);
    segments[i + 1].com_begin = com;
  }
}

}  // namespace

DcmPlan plan(const Stance& stance, const std::vector<Footstep>& steps, const DcmStart& start,
             const DcmPlanParams& params) {
  checkInputs(stance, steps, start, params);
  DcmPlan out;
  // ω (W1) and the start DCM ξ₀ = x₀ + ẋ₀/ω (W2)
  out.omega_ = std::sqrt(params.gravity / params.com_height);
  out.com_height_ = params.com_height;
  const Vector3d xi0 = start.com + start.com_velocity / out.omega_;
  // VRP waypoints (W4), timeline (W6), end-of-step DCMs backwards from rest (W7)
  out.vrp_ = vrpWaypoints(stance, steps, params.com_height);
  const Timeline tl = timeline(steps, params);
  out.switch_ = tl.switch_time;
  backwardRecursion(out.vrp_, tl, out.omega_, out.ini_, out.eos_);
  // the pieces (W5, W8, W9), then the CoM through them (W10–W12)
  out.segments_ = buildSegments(steps, out.vrp_, out.ini_, tl, out.omega_, xi0, start.dcm_velocity);
  integrateCom(out.segments_, out.omega_, start.com);
  out.begins_.reserve(out.segments_.size());
  for (const Segment& seg : out.segments_) out.begins_.push_back(seg.begin);
  return out;
}

double DcmPlan::duration() const noexcept {
  return segments_.empty() ? 0.0 : segments_.back().begin;
}

std::vector<double> DcmPlan::phaseBoundaries() const {
  return {begins_.begin() + (begins_.empty() ? 0 : 1), begins_.end()};
}

DcmSample DcmPlan::sample(double t) const noexcept {
  DcmSample out;
  if (segments_.empty()) return out;
  // t < 0 or NaN at the start, then the piece holding t
  if (!(t >= 0.0)) t = 0.0;
  const auto it = std::upper_bound(begins_.begin(), begins_.end(), t);
  const std::size_t i =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::distance(begins_.begin(), it) - 1));
  const Segment& seg = segments_[i];
  evaluate(seg, t - seg.begin, omega_, out.dcm, out.dcm_velocity, out.com);
  // VRP and eCMP from the DCM (W2), CoM velocity from the CoM dynamics (W2)
  out.time = t;
  out.vrp = out.dcm - out.dcm_velocity / omega_;
  out.ecmp = out.vrp - Eigen::Vector3d(0.0, 0.0, com_height_);
  out.com_velocity = -omega_ * (out.com - out.dcm);
  out.phase = seg.phase;
  out.support_foot = seg.support_foot;
  out.step_index = seg.step_index;
  return out;
}

}  // namespace ow::walking
