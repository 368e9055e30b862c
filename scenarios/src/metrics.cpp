#include "ow/scenarios/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ow::scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkSizes(const char* what, std::size_t a, std::size_t b, std::size_t c) {
  if (a != b || a != c) {
    throw std::invalid_argument(std::string(what) + ": expected equal lengths, got t " +
                                std::to_string(a) + ", signal " + std::to_string(b) + ", truth " +
                                std::to_string(c));
  }
}

double horizontal2(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().squaredNorm();
}

/// The catalogue's metrics of the estimate, the baselines, the pushes, the fall and the faults.
std::vector<MetricInfo> estimatorMetrics() {
  return {
      {"dcm_est_rmse_m", "m", false, "RMS horizontal error of the estimated DCM after settle_s"},
      {"dcm_est_max_m", "m", false, "largest horizontal error of the estimated DCM after settle_s"},
      {"dcm_est_lag_s", "s", false, "time shift of the estimated DCM behind the true DCM"},
      {"dcm_raw_rmse_m", "m", false, "RMS horizontal error of the raw kinematic DCM"},
      {"dcm_raw_max_m", "m", false, "largest horizontal error of the raw kinematic DCM"},
      {"dcm_raw_lag_s", "s", false, "time shift of the raw kinematic DCM"},
      {"dcm_lpf_rmse_m", "m", false, "RMS horizontal error of the low-pass baseline DCM"},
      {"dcm_lpf_max_m", "m", false, "largest horizontal error of the low-pass baseline DCM"},
      {"dcm_lpf_lag_s", "s", false, "time shift of the low-pass baseline DCM"},
      {"dcm_est_to_lpf_rmse_ratio", "1", false, "dcm_est_rmse_m / dcm_lpf_rmse_m (< 1: better)"},
      {"dcm_est_to_raw_rmse_ratio", "1", false, "dcm_est_rmse_m / dcm_raw_rmse_m (< 1: better)"},
      {"dcm_lag_advantage_s", "s", false,
       "dcm_lpf_lag_s - dcm_est_lag_s (> 0: the estimate is less late than the baseline)"},
      {"com_offset_est_rmse_m", "m", false,
       "RMS of the horizontal distance between the robot side's CoM offset estimate and the "
       "true one (the true CoM minus the robot-side model's CoM at the true state)"},
      {"com_offset_true_m", "m", false,
       "mean horizontal CoM error of the robot-side model at the true state (0 without "
       "model_mismatch: the world's URDF agrees with MuJoCo to rounding)"},
      {"com_est_rmse_m", "m", false, "RMS 3-D error of the estimated CoM position after settle_s"},
      {"com_raw_rmse_m", "m", false, "the same for the raw kinematic CoM"},
      {"com_lpf_rmse_m", "m", false,
       "the same for the low-pass baseline's CoM (the kinematic one: it filters the velocity "
       "only)"},
      {"com_est_z_rmse_m", "m", false, "RMS vertical error of the estimated CoM position"},
      {"com_raw_z_rmse_m", "m", false, "the same for the raw kinematic CoM"},
      {"com_lpf_z_rmse_m", "m", false, "the same for the low-pass baseline's CoM"},
      {"comvel_est_rmse_mps", "m/s", false,
       "RMS 3-D error of the estimated CoM velocity after settle_s"},
      {"comvel_raw_rmse_mps", "m/s", false, "the same for the raw kinematic CoM velocity"},
      {"comvel_lpf_rmse_mps", "m/s", false,
       "the same for the low-pass baseline's CoM velocity (5 Hz Butterworth)"},
      {"comvel_est_z_rmse_mps", "m/s", false, "RMS vertical error of the estimated CoM velocity"},
      {"comvel_raw_z_rmse_mps", "m/s", false, "the same for the raw kinematic CoM velocity"},
      {"comvel_lpf_z_rmse_mps", "m/s", false, "the same for the low-pass baseline's CoM velocity"},
      {"com_est_to_raw_rmse_ratio", "1", false,
       "com_est_rmse_m / com_raw_rmse_m (< 1: the estimated CoM beats the raw kinematics)"},
      {"comvel_est_to_lpf_z_rmse_ratio", "1", false,
       "comvel_est_z_rmse_mps / comvel_lpf_z_rmse_mps (< 1: the estimate's vertical CoM velocity "
       "beats the low-pass baseline's)"},
      {"lipm_dcm_jump_error_rel", "1", false,
       "mean relative error of the analytic LIPM DCM jump vs the simulated one"},
      {"centroidal_dcm_jump_error_rel", "1", false,
       "mean relative error of the centroidal DCM jump (the whole body as one rigid body of its "
       "centroidal inertia pivoting on the CoP, docs/lipm.md) vs the simulated one, over the "
       "pushes lipm_dcm_jump_error_rel scores"},
      {"lipm_pushes_skipped", "1", false,
       "pushes left out of lipm_dcm_jump_error_rel: no CoP for over 10 % of their ticks, or not "
       "over before the run ended"},
      {"fell", "bool", true, "the robot fell (pelvis below the fall height)"},
      {"max_recovered_impulse_ns", "N s", false, "largest impulse recovered in a sweep"},
      {"recovery_time_s", "s", false,
       "worst over the sensor faults of the time from a fault's end until the estimated DCM's "
       "error stays below 2x its fault-free level (null if one never recovers)"},
  };
}

/// The reported covariance's metrics of one estimate (`prefix` "dcm_est", `what` "DCM") over its
/// first `axes` axes, named as runner.cpp's Consistency writes them: the fractions of the samples
/// inside 1 and 2 sigma and the mean NEES per axis.
void addConsistencyMetrics(std::vector<MetricInfo>& c, const std::string& prefix,
                           const std::string& what, int axes) {
  const char* axis[3] = {"x", "y", "z"};
  const std::pair<const char*, std::string> kinds[3] = {
      {"_1sigma_fraction_", "fraction of the samples whose estimated " + what +
                                " x error is within 1 sigma of its reported variance (about "
                                "0.68 for a right covariance)"},
      {"_2sigma_fraction_", "fraction within 2 sigma of the estimated " + what +
                                " in x (about 0.95 for a right covariance)"},
      {"_nees_", "mean normalized estimation error squared of the estimated " + what +
                     " in x, error^2 / variance (about 1 for a right covariance; > 1 "
                     "overconfident)"}};
  for (const auto& [infix, description] : kinds) {
    for (int a = 0; a < axes; ++a) {
      c.push_back({prefix + infix + axis[a], "1", false,
                   a == 0 ? description : std::string("the same for ") + axis[a]});
    }
  }
}

/// The catalogue's metrics of the reported covariances and of the DCM against the feet.
std::vector<MetricInfo> consistencyMetrics() {
  std::vector<MetricInfo> c;
  addConsistencyMetrics(c, "dcm_est", "DCM", 2);
  c.push_back({"dcm_feet_est_rmse_m", "m", false,
               "RMS horizontal error of the estimated DCM relative to the loaded feet (their "
               "origins weighted by the F/T load shares; the robot side's kinematics for the "
               "estimate, MuJoCo's for the truth) after settle_s: the leg odometry's drift in W "
               "cancels"});
  c.push_back({"dcm_feet_lpf_rmse_m", "m", false, "the same for the low-pass baseline DCM"});
  addConsistencyMetrics(c, "com_est", "CoM", 3);
  return c;
}

/// The catalogue's metrics through the gait (walk_metrics.hpp, runner.cpp's WalkTally).
std::vector<MetricInfo> walkMetrics() {
  return {
      {"walk_dcm_est_rmse_m", "m", false,
       "RMS horizontal error of the estimated DCM over the walk (from the plan's start to its "
       "end, after settle_s; null if the scenario does not walk)"},
      {"walk_dcm_est_rmse_ds_m", "m", false,
       "the same over the plan's double supports (initial and final included)"},
      {"walk_dcm_est_rmse_ss_m", "m", false, "the same over the plan's single supports"},
      {"walk_dcm_est_rmse_touchdown_m", "m", false,
       "the same over the 50 ms after each touchdown (the swing foot's true sole contact "
       "beginning again after it left the ground, before it swings again)"},
      {"walk_dcm_lpf_rmse_m", "m", false,
       "RMS horizontal error of the low-pass baseline DCM over the walk"},
      {"walk_dcm_lpf_rmse_ds_m", "m", false, "the same over the double supports"},
      {"walk_dcm_lpf_rmse_ss_m", "m", false, "the same over the single supports"},
      {"walk_dcm_lpf_rmse_touchdown_m", "m", false, "the same over the 50 ms after touchdowns"},
      {"walk_dcm_est_to_lpf_rmse_ratio", "1", false,
       "walk_dcm_est_rmse_m / walk_dcm_lpf_rmse_m (< 1: the estimate beats the baseline)"},
      {"walk_com_est_rmse_m", "m", false,
       "RMS 3-D error of the estimated CoM position over the walk"},
      {"walk_com_est_rmse_ds_m", "m", false, "the same over the double supports"},
      {"walk_com_est_rmse_ss_m", "m", false, "the same over the single supports"},
      {"walk_com_est_rmse_touchdown_m", "m", false, "the same over the 50 ms after touchdowns"},
      {"walk_comvel_est_rmse_mps", "m/s", false,
       "RMS 3-D error of the estimated CoM velocity over the walk"},
      {"walk_comvel_est_rmse_ds_mps", "m/s", false, "the same over the double supports"},
      {"walk_comvel_est_rmse_ss_mps", "m/s", false, "the same over the single supports"},
      {"walk_comvel_est_rmse_touchdown_mps", "m/s", false,
       "the same over the 50 ms after touchdowns"},
      {"walk_dcm_real_vs_cmd_rmse_m", "m", false,
       "RMS horizontal difference between the real robot's estimated DCM and the commanded "
       "robot's DCM over the walk"},
      {"walk_foot_slip_max_m", "m", false,
       "largest horizontal displacement of a stance foot's sole centre (true pose) from where "
       "it entered stance (planned stance and true contact) while it stays in stance"},
      {"walk_steps_missed", "1", false,
       "footsteps planned minus footsteps landed by the plan's timing (> 0 only if the run "
       "stopped before the plan's last landing: a fall)"},
      {"walk_touchdowns_missed", "1", false,
       "footsteps planned minus touchdowns found (a swing foot that never left the ground, or "
       "never came back to it before it swung again)"},
      {"walk_landing_error_max_m", "m", false,
       "largest horizontal distance of a landed sole centre from its planned footstep, at the "
       "plan's landing time"},
      {"walk_landing_error_mean_m", "m", false, "the mean of the same over the landed footsteps"},
  };
}

/// The catalogue's metrics of the recovery step (step_recovery.hpp, runner.cpp's StepTally).
std::vector<MetricInfo> steppingMetrics() {
  return {
      {"steps_taken", "1", false,
       "recovery steps taken, 0 ... stepping.max_steps (null if the scenario has no "
       "`stepping`)"},
      {"step_trigger_time_s", "s", false,
       "when the ICP (the controller's DCM source) first left the support polygon"},
      {"step_in_capture_region", "1", false,
       "1 if every footstep was placed inside the one-step capture region computed at its "
       "last choice (the landing is re-chosen while the foot swings), 0 if one such region was "
       "empty (the landing then the reachable point nearest the touchdown ICP)"},
      {"step_landing_error_m", "m", false,
       "the largest horizontal distance of a landed sole centre (true pose) from its chosen "
       "footstep, at the landing time"},
  };
}

}  // namespace

const std::vector<MetricInfo>& metricCatalog() {
  static const std::vector<MetricInfo> catalog = [] {
    std::vector<MetricInfo> c = estimatorMetrics();
    for (MetricInfo& m : consistencyMetrics()) c.push_back(std::move(m));
    for (MetricInfo& m : walkMetrics()) c.push_back(std::move(m));
    for (MetricInfo& m : steppingMetrics()) c.push_back(std::move(m));
    return c;
  }();
  return catalog;
}

double horizontalErrorRms(const std::vector<double>& t, const Vec3Series& signal,
                          const Vec3Series& truth, double settle_s) {
  checkSizes("horizontalErrorRms", t.size(), signal.size(), truth.size());
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < settle_s) continue;
    sum += horizontal2(signal[i], truth[i]);
    ++n;
  }
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

double horizontalErrorMax(const std::vector<double>& t, const Vec3Series& signal,
                          const Vec3Series& truth, double settle_s) {
  checkSizes("horizontalErrorMax", t.size(), signal.size(), truth.size());
  double worst = -1.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= settle_s) worst = std::max(worst, horizontal2(signal[i], truth[i]));
  }
  return worst < 0.0 ? kNaN : std::sqrt(worst);
}

double errorRms(const std::vector<double>& t, const Vec3Series& signal, const Vec3Series& truth,
                double settle_s) {
  checkSizes("errorRms", t.size(), signal.size(), truth.size());
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < settle_s) continue;
    sum += (signal[i] - truth[i]).squaredNorm();
    ++n;
  }
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

double verticalErrorRms(const std::vector<double>& t, const Vec3Series& signal,
                        const Vec3Series& truth, double settle_s) {
  checkSizes("verticalErrorRms", t.size(), signal.size(), truth.size());
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < settle_s) continue;
    const double e = signal[i].z() - truth[i].z();
    sum += e * e;
    ++n;
  }
  return n == 0 ? kNaN : std::sqrt(sum / static_cast<double>(n));
}

LagResult estimateLag(const std::vector<double>& t, const Vec3Series& signal,
                      const Vec3Series& truth, double settle_s, double max_lag_s, bool subsample) {
  checkSizes("estimateLag", t.size(), signal.size(), truth.size());
  LagResult result{kNaN, kNaN, 0};
  if (t.size() < 3) return result;

  // uniform sampling: every step within 1e-6 of the mean step (relative), i.e. float rounding
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0)) throw std::invalid_argument("estimateLag: expected increasing time stamps");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (std::abs((t[i] - t[i - 1]) - dt) > 1e-6 * dt) {
      throw std::invalid_argument("estimateLag: expected uniform sampling, sample " +
                                  std::to_string(i) + " breaks it");
    }
  }
  const int max_shift = static_cast<int>(std::floor(max_lag_s / dt + 1e-9));

  // a fixed window of indices i with i − k valid for every shift k in [−max_shift, max_shift]
  std::size_t first = 0;
  while (first < t.size() && t[first] < settle_s) ++first;
  first += static_cast<std::size_t>(max_shift);
  if (t.size() < static_cast<std::size_t>(max_shift) + 1) return result;
  const std::size_t last = t.size() - static_cast<std::size_t>(max_shift);  // exclusive
  if (first >= last) return result;

  // mean square difference for each integer shift: signal[i] vs truth[i − k]
  std::vector<double> ms(static_cast<std::size_t>(2 * max_shift + 1));
  for (int k = -max_shift; k <= max_shift; ++k) {
    double sum = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      sum += horizontal2(signal[i], truth[static_cast<std::size_t>(static_cast<long>(i) - k)]);
    }
    ms[static_cast<std::size_t>(k + max_shift)] = sum / static_cast<double>(last - first);
  }
  return lagFromMeanSquares(ms, max_shift, dt, subsample);
}

LagResult lagFromMeanSquares(const std::vector<double>& ms, int max_shift, double dt,
                             bool subsample) {
  LagResult result{kNaN, kNaN, 0};
  const auto best_it = std::min_element(ms.begin(), ms.end());
  const int best = static_cast<int>(best_it - ms.begin()) - max_shift;
  result.shift_samples = best;
  result.rms_at_lag_m = std::sqrt(*best_it);
  double shift = best;

  // parabolic refinement through (best − 1, best, best + 1) on the mean square
  if (subsample && best > -max_shift && best < max_shift) {
    const std::size_t j = static_cast<std::size_t>(best + max_shift);
    const double ym = ms[j - 1], y0 = ms[j], yp = ms[j + 1];
    const double curvature = ym - 2.0 * y0 + yp;
    if (curvature > 0.0) shift += 0.5 * (ym - yp) / curvature;
  }
  result.lag_s = shift * dt;
  return result;
}

double dcmJumpErrorRel(const Vec3Series& simulated_jumps, const Vec3Series& reference_jumps) {
  if (simulated_jumps.size() != reference_jumps.size()) {
    throw std::invalid_argument(
        "dcmJumpErrorRel: expected as many simulated as reference jumps, got " +
        std::to_string(simulated_jumps.size()) + " and " + std::to_string(reference_jumps.size()));
  }
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < reference_jumps.size(); ++i) {
    const double reference = reference_jumps[i].head<2>().norm();
    if (reference < 1e-12) continue;  // a vertical push has no horizontal jump to compare
    sum += (simulated_jumps[i] - reference_jumps[i]).head<2>().norm() / reference;
    ++n;
  }
  return n == 0 ? kNaN : sum / static_cast<double>(n);
}

double lipmDcmJumpErrorRel(const Vec3Series& simulated_jumps, const Vec3Series& lipm_jumps) {
  return dcmJumpErrorRel(simulated_jumps, lipm_jumps);
}

std::vector<ExpectationResult> evaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const MetricValues& values) {
  std::vector<ExpectationResult> out;
  out.reserve(expectations.size());
  for (const Expectation& e : expectations) {
    ExpectationResult r{e.metric, e.op, e.threshold, kNaN, false};
    const auto it = values.find(e.metric);
    if (it != values.end()) r.value = it->second;
    if (!std::isnan(r.value)) {
      switch (e.op) {
        case ExpectOp::kMax:
        case ExpectOp::kMeanMax:
          r.pass = r.value <= e.threshold;
          break;
        case ExpectOp::kMin:
        case ExpectOp::kMeanMin:
          r.pass = r.value >= e.threshold;
          break;
        case ExpectOp::kEquals:
          r.pass = r.value == e.threshold;
          break;
      }
    }
    out.push_back(r);
  }
  return out;
}

std::vector<Expectation> perRunExpectations(const std::vector<Expectation>& expectations) {
  std::vector<Expectation> out;
  for (const Expectation& e : expectations) {
    if (!isMeanOp(e.op)) out.push_back(e);
  }
  return out;
}

namespace {

/// true if `candidate` is further on the failing side of its threshold than `current`.
bool worse(const ExpectationResult& candidate, const ExpectationResult& current) {
  if (std::isnan(current.value)) return false;
  if (std::isnan(candidate.value)) return true;
  if (candidate.pass != current.pass) return !candidate.pass;
  if (candidate.op == ExpectOp::kMin || candidate.op == ExpectOp::kMeanMin) {
    return candidate.value < current.value;
  }
  return candidate.value > current.value;
}

}  // namespace

SeedGate gateOverSeeds(const std::vector<ExpectationResult>& per_seed) {
  SeedGate g;
  if (per_seed.empty()) return g;
  double sum = 0.0;
  for (const ExpectationResult& e : per_seed) {
    if (g.seeds == 0 || worse(e, g.worst)) g.worst = e;
    sum += e.value;
    ++g.seeds;
    if (!e.pass) ++g.failed_seeds;
  }
  g.mean = sum / g.seeds;  // NaN if a seed did not compute the metric
  if (isMeanOp(g.worst.op)) {
    const Expectation e{g.worst.metric, g.worst.op, g.worst.threshold};
    g.pass = evaluateExpectations({e}, {{e.metric, g.mean}}).front().pass;
  } else {
    g.pass = g.failed_seeds == 0;
  }
  return g;
}

bool allPassed(const std::vector<ExpectationResult>& results) {
  return std::all_of(results.begin(), results.end(),
                     [](const ExpectationResult& r) { return r.pass; });
}

}  // namespace ow::scenarios
