#include "ow/scenarios/runner.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "ow/estimator/input_limits.hpp"
#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/models/mjcf_to_urdf.hpp"
#include "ow/scenarios/butterworth.hpp"
#include "ow/scenarios/centroidal.hpp"
#include "ow/scenarios/footstep_log.hpp"
#include "ow/scenarios/lipm.hpp"
#include "ow/scenarios/online_metrics.hpp"
#include "ow/scenarios/planned_walk.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/scenarios/step_recovery.hpp"
#include "ow/scenarios/walk_metrics.hpp"
#include "ow/sim/sensors/rng.hpp"

namespace ow::scenarios {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// MuJoCo's XML parser keeps global state: every model load of every thread goes through here.
std::mutex& modelLoadMutex() {
  static std::mutex m;
  return m;
}

/// "FILE" of a scenario for error messages.
std::string sourceOf(const ScenarioSpec& spec) {
  return spec.source_path.empty() ? spec.name : spec.source_path.string();
}

/// What a robot description gives the harness besides its names: the robot-side model (the
/// given URDF, or the MJCF's conversion, as the build generates it) and the measured standing CoM
/// height.
struct RobotSide {
  /// the description with the names of what compileRobot added, and those edits
  RobotDescriptionFile file;
  std::vector<ow::models::MjcfEdit> edits;
  std::shared_ptr<const ow::RobotModel> model;
  double measured_com_height = 0.0;
  /// the factor on the controller's gains (RobotFacts::gain_scale)
  double gain_scale = 1.0;
};

/// Every problem of the description as one ScenarioError (one line each).
void requireValid(const RobotDescriptionFile& robot, const std::vector<RobotProblem>& problems) {
  if (problems.empty()) return;
  std::string text = robot.source_path.string() +
                     ": the robot description does not fit its model (" +
                     std::to_string(problems.size()) + " problems; owcomm robot check):";
  for (const RobotProblem& p : problems) text += "\n  " + p.text();
  throw ScenarioError(text);
}

/// The robot side of a description, loaded once per (model, URDF, posture) and shared read-only.
RobotSide robotSideOf(const RobotDescriptionFile& robot) {
  static std::map<std::string, RobotSide> cache;
  std::lock_guard<std::mutex> lock(modelLoadMutex());
  const std::string mjcf = fs::weakly_canonical(robot.modelPath()).string();
  const std::string urdf =
      robot.urdf.empty() ? "" : fs::weakly_canonical(robot.urdfPath()).string();
  const std::string key = robot.source_path.string() + "|" + mjcf + "|" + urdf;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  // the model with what the description adds (size and nesting checked before MuJoCo parses)
  const CompiledRobot compiled = compileRobot(robot);
  const mjModel& m = *compiled.model;
  RobotFacts facts;
  requireValid(robot, checkRobotDescription(compiled.file, m, &facts));
  RobotSide side{compiled.file, compiled.edits, nullptr, facts.measured_com_height,
                 facts.gain_scale};
  side.model = std::make_shared<const ow::RobotModel>(loadRobotSideModel(compiled.file, m));
  requireValid(robot, checkRobotSideModel(compiled.file, *side.model));
  cache.emplace(key, side);
  return side;
}

/// The link of the robot-side model that `what` names, with mass; throws naming the links with
/// mass otherwise.
Link& massiveLink(const ScenarioSpec& spec, ow::RobotModel& model, const std::string& what,
                  const std::string& name) {
  const int k = model.linkIndex(name);
  if (k < 0 || !(model.links[static_cast<std::size_t>(k)].mass > 0.0)) {
    std::string massive;
    for (const Link& l : model.links) {
      if (l.mass > 0.0) massive += (massive.empty() ? "" : ", ") + l.name;
    }
    throw ScenarioError(
        sourceOf(spec) + ": " + what + ": expected a link with mass of the robot-side URDF (" +
        massive + "), got " + (k < 0 ? "an unknown link" : "a massless link") + " '" + name + "'");
  }
  return model.links[static_cast<std::size_t>(k)];
}

/// model_mismatch.com_shift_m: the whole-body CoM moved by moving one link's CoM by
/// shift · M / m_link (its frame; the whole body's shift in W where that frame is W's).
void shiftCom(const ScenarioSpec& spec, ow::RobotModel& model) {
  const ModelMismatchSpec& mm = spec.model_mismatch;
  if (mm.com_shift.isZero()) return;
  Link& l = massiveLink(spec, model, "model_mismatch.com_shift_link", mm.com_shift_link);
  l.L_p_C += mm.com_shift * (model.total_mass / l.mass);
}

/// The robot-side model with the scenario's mass errors: named factors first, then the noise.
std::shared_ptr<const ow::RobotModel> mismatchedModel(const ScenarioSpec& spec,
                                                      const ow::RobotModel& exact) {
  const ModelMismatchSpec& mm = spec.model_mismatch;
  if (mm.link_mass_scale.empty() && mm.mass_noise_rel == 0.0 && mm.com_shift.isZero()) {
    return nullptr;
  }
  auto model = std::make_shared<ow::RobotModel>(exact);
  for (const auto& [name, factor] : mm.link_mass_scale) {
    massiveLink(spec, *model, "model_mismatch.link_mass_scale." + name, name).mass *= factor;
  }
  if (mm.mass_noise_rel > 0.0) {
    ow::sim::Rng rng(ow::sim::streamSeed(mm.seed, "model_mismatch"));
    for (Link& l : model->links) {
      const double g = rng.gaussian();  // drawn for every link, so the streams stay aligned
      // a factor below 0.05 would be a different robot, not a model error: floor it there
      if (l.mass > 0.0) l.mass *= std::max(0.05, 1.0 + mm.mass_noise_rel * g);
    }
  }
  // subtree and total masses (children come after their parents)
  for (Link& l : model->links) l.subtree_mass = l.mass;
  for (std::size_t k = model->links.size(); k-- > 1;) {
    const int parent = model->links[k].parent;
    model->links[static_cast<std::size_t>(parent)].subtree_mass += model->links[k].subtree_mass;
  }
  model->total_mass = model->links.front().subtree_mass;
  shiftCom(spec, *model);
  return model;
}

/// Numbers in summary.json: NaN becomes null.
nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json vec(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({number(v.x()), number(v.y()), number(v.z())});
}

/// Progress of one push through the LIPM jump measurement.
struct PushJump {
  bool started = false;
  bool done = false;
  int ticks = 0;        // force steps applied so far
  int cop_missing = 0;  // of them, ticks without a CoP (no contact force): the last one held
  Eigen::Vector2d xi_unpushed = Eigen::Vector2d::Zero();  // LIPM DCM without the push (W, m)
  ow::centroidal::PivotPush pivot;  // the centroidal reference's state at the push's start
};

/// How well the estimate's reported variance describes its error, per axis (the DCM's two
/// horizontal ones, the CoM's three), over the samples after settle_s: the fractions inside 1σ and
/// 2σ (≈ 68 % and 95 % if the covariance is right) and the mean NEES e²/σ² (≈ 1), written as
/// PREFIX_1sigma_fraction_x, PREFIX_2sigma_fraction_x, PREFIX_nees_x, ….
struct Consistency {
  Consistency(const char* prefix, int axes) : prefix(prefix), axes(axes) {}
  void add(const Eigen::Vector3d& error, const Eigen::Vector3d& variance) {
    if (!error.head(axes).allFinite() || !(variance.head(axes).array() > 0.0).all()) return;
    ++count;
    for (int a = 0; a < axes; ++a) {
      const double nees = error[a] * error[a] / variance[a];
      nees_sum[a] += nees;
      inside_1sigma[a] += nees <= 1.0 ? 1 : 0;
      inside_2sigma[a] += nees <= 4.0 ? 1 : 0;
    }
  }
  void write(MetricValues& m) const {
    const char* axis[3] = {"x", "y", "z"};
    const double n = count == 0 ? kNaN : static_cast<double>(count);
    for (int a = 0; a < axes; ++a) {
      m[prefix + "_1sigma_fraction_" + axis[a]] = inside_1sigma[a] / n;
      m[prefix + "_2sigma_fraction_" + axis[a]] = inside_2sigma[a] / n;
      m[prefix + "_nees_" + axis[a]] = nees_sum[a] / n;
    }
  }
  std::string prefix;
  int axes;
  std::size_t count = 0;
  std::array<double, 3> nees_sum{}, inside_1sigma{}, inside_2sigma{};
};

/// The RMS of a horizontal error per minute of simulated time ([0, 60) s, [60, 120) s, …),
/// over the samples after settle_s; null for a minute without samples (summary.json's
/// *_per_minute_m: the soak's drift check, scripts/soak.sh)
struct PerMinuteRms {
  PerMinuteRms(double settle, double duration_s)
      : settle_s(settle),
        sum(static_cast<std::size_t>(std::ceil(duration_s / 60.0)), 0.0),
        count(sum.size(), 0) {}
  void add(double t, double squared_error) {
    const auto minute = static_cast<std::size_t>(std::max(0.0, t) / 60.0);
    if (t < settle_s || minute >= sum.size()) return;
    sum[minute] += squared_error;
    ++count[minute];
  }
  nlohmann::ordered_json write() const {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < sum.size(); ++k) {
      out.push_back(count[k] == 0 ? nlohmann::ordered_json(nullptr)
                                  : nlohmann::ordered_json(
                                        std::sqrt(sum[k] / static_cast<double>(count[k]))));
    }
    return out;
  }
  double settle_s;
  std::vector<double> sum;
  std::vector<std::size_t> count;
};

/// The DCM's error relative to the feet that carry the robot, ‖(ξ̂ − ŝ) − (ξ − s)‖ horizontally,
/// after settle_s: s = Σ wᵢ pᵢ over the feet's origins with the robot side's F/T load shares wᵢ,
/// p̂ᵢ from the robot side's kinematics, pᵢ MuJoCo's. What a balance or walking controller acts
/// on (the DCM against its feet); the leg odometry's drift in W (a foot that slipped, a re-anchored
/// foot) is common to ξ̂ and p̂ and cancels. Estimate and low-pass baseline.
struct DcmFeetErrors {
  DcmFeetErrors(double settle, double duration_s)
      : settle_s(settle), per_minute(settle, duration_s) {}
  void add(double t, const ow::sim::StepRecord& r, const Eigen::Vector3d& xi_lpf) {
    const double load = r.foot_load[0] + r.foot_load[1];
    if (t < settle_s || !(load > 0.0)) return;
    Eigen::Vector2d est_support = Eigen::Vector2d::Zero(), true_support = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < 2; ++i) {
      est_support += (r.foot_load[i] / load) * r.est_feet[i].head<2>();
      true_support += (r.foot_load[i] / load) * r.true_feet[i].head<2>();
    }
    const Eigen::Vector2d truth = r.truth.dcm.head<2>() - true_support;
    if (!truth.allFinite() || !est_support.allFinite()) return;
    const double est_error = (r.est_dcm.head<2>() - est_support - truth).squaredNorm();
    est_ss += est_error;
    per_minute.add(t, est_error);
    lpf_ss += (xi_lpf.head<2>() - est_support - truth).squaredNorm();
    ++count;
  }
  void write(MetricValues& m) const {
    const double n = count == 0 ? kNaN : static_cast<double>(count);
    m["dcm_feet_est_rmse_m"] = std::sqrt(est_ss / n);
    m["dcm_feet_lpf_rmse_m"] = std::sqrt(lpf_ss / n);
  }
  double settle_s;
  /// the estimate's error per minute (dcm_feet_est_rmse_per_minute_m)
  PerMinuteRms per_minute;
  std::size_t count = 0;
  double est_ss = 0.0, lpf_ss = 0.0;
};

/// The CoM offset estimate against the robot-side model's true error, over the samples after
/// settle_s: the RMS of ‖δ̂ − δ‖ and the mean ‖δ‖ (m, horizontal).
struct ComOffsetErrors {
  void add(double t, const Eigen::Vector2d& estimate, const Eigen::Vector2d& truth) {
    if (t < settle_s || !estimate.allFinite() || !truth.allFinite()) return;
    ++count;
    error_ss += (estimate - truth).squaredNorm();
    truth_sum += truth.norm();
  }
  void write(MetricValues& m) const {
    const double n = count == 0 ? kNaN : static_cast<double>(count);
    m["com_offset_est_rmse_m"] = std::sqrt(error_ss / n);
    m["com_offset_true_m"] = truth_sum / n;
  }
  double settle_s;
  std::size_t count = 0;
  double error_ss = 0.0, truth_sum = 0.0;
};

/// The metrics of the three DCMs against the truth, accumulated tick by tick in memory bounded by
/// the configuration (online_metrics.hpp), and the estimate's RMS error per minute.
struct DcmErrors {
  DcmErrors(const ScenarioSpec& spec, double dt)
      : est(spec.settle_s, spec.max_lag_s, dt),
        raw(spec.settle_s, spec.max_lag_s, dt),
        lpf(spec.settle_s, spec.max_lag_s, dt),
        settle_s(spec.settle_s),
        feet(spec.settle_s, spec.duration_s),
        per_minute(spec.settle_s, spec.duration_s),
        keep_error_series(!spec.sensors.faults.empty()) {}
  void add(double t, const Eigen::Vector3d& truth, const Eigen::Vector3d& xi_est,
           const Eigen::Vector3d& xi_raw, const Eigen::Vector3d& xi_lpf,
           const Eigen::Vector3d& est_variance) {
    est.add(t, xi_est, truth);
    if (t >= settle_s) consistency.add(xi_est - truth, est_variance);
    raw.add(t, xi_raw, truth);
    lpf.add(t, xi_lpf, truth);
    if (keep_error_series) {
      error_t.push_back(t);
      error.push_back((xi_est - truth).head<2>().norm());
    }
    per_minute.add(t, (xi_est - truth).head<2>().squaredNorm());
  }
  OnlineHorizontalError est, raw, lpf;
  Consistency consistency{"dcm_est", 2};
  double settle_s;
  DcmFeetErrors feet;
  /// the estimate's horizontal error per minute (dcm_est_rmse_per_minute_m)
  PerMinuteRms per_minute;
  /// the estimate's horizontal error per tick, for recovery_time_s: kept only in a run with
  /// sensor faults (16 bytes per tick: 58 MB for an hour)
  bool keep_error_series;
  std::vector<double> error_t, error;
};

/// The CoM's position and velocity errors of the estimate, the raw kinematics and the low-pass
/// baseline (the kinematic position, the filtered velocity) against the truth, 3-D and vertical,
/// over the samples after settle_s (the DCM metrics' window), and the CoM offset estimate's.
struct ComErrors {
  explicit ComErrors(double settle_s)
      : position{OnlineErrorRms(settle_s), OnlineErrorRms(settle_s)},
        velocity{OnlineErrorRms(settle_s), OnlineErrorRms(settle_s), OnlineErrorRms(settle_s)},
        offset{settle_s},
        settle_s(settle_s) {}
  void add(const ow::sim::StepRecord& r, const Eigen::Vector3d& v_lpf) {
    position[0].add(r.t, r.est_com, r.truth.com);
    if (r.t >= settle_s) consistency.add(r.est_com - r.truth.com, r.est_com_covariance.diagonal());
    position[1].add(r.t, r.raw_com, r.truth.com);
    velocity[0].add(r.t, r.est_com_velocity, r.truth.com_velocity);
    velocity[1].add(r.t, r.raw_com_velocity, r.truth.com_velocity);
    velocity[2].add(r.t, v_lpf, r.truth.com_velocity);
    offset.add(r.t, r.est_com_offset, r.model_com_offset);
  }
  /// com_S_rmse_m, com_S_z_rmse_m, comvel_S_rmse_mps, comvel_S_z_rmse_mps for S = est, raw,
  /// lpf, and the ratios of the targets (3-D position vs raw, vertical velocity vs lpf)
  void write(MetricValues& m) const {
    const char* source[3] = {"est", "raw", "lpf"};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string s = source[k];
      const OnlineErrorRms& p = position[std::min<std::size_t>(k, 1)];  // lpf: the raw CoM
      m["com_" + s + "_rmse_m"] = p.rms();
      m["com_" + s + "_z_rmse_m"] = p.verticalRms();
      m["comvel_" + s + "_rmse_mps"] = velocity[k].rms();
      m["comvel_" + s + "_z_rmse_mps"] = velocity[k].verticalRms();
    }
    m["com_est_to_raw_rmse_ratio"] = m["com_est_rmse_m"] / m["com_raw_rmse_m"];
    m["comvel_est_to_lpf_z_rmse_ratio"] = m["comvel_est_z_rmse_mps"] / m["comvel_lpf_z_rmse_mps"];
    offset.write(m);
    consistency.write(m);
  }
  std::array<OnlineErrorRms, 2> position;  // est, raw (the low-pass baseline's CoM is the raw one)
  std::array<OnlineErrorRms, 3> velocity;  // est, raw, lpf
  ComOffsetErrors offset;
  double settle_s;
  Consistency consistency{"com_est", 3};
};

/// What a run records at every tick: the series for the metrics, the low-pass baseline, the
/// state before the first push, the LIPM DCM jump of each push, and the timeseries.csv row.
class TickRecorder {
 public:
  /// For a run of `spec` with `pushes`, physics step `dt` (s), DCM time constant `b` (s) and
  /// robot mass `mass` (kg); writes the jumps and the pre-push state into `result`, the rows
  /// into `csv` when it is not null and to `on_row` when it is not empty.
  TickRecorder(const ScenarioSpec& spec, const std::vector<ow::sim::Push>& pushes, double dt,
               double b, double mass, RunResult& result, TimeseriesWriter* csv,
               std::function<void(const TimeseriesRow&)> on_row)
      : pushes_(pushes),
        dt_(dt),
        b_(b),
        mass_(mass),
        omega_(1.0 / b),
        result_(result),
        csv_(csv),
        on_row_(std::move(on_row)),
        lpf_{Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt), Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt),
             Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt)},
        jumps_(pushes.size()),
        first_push_(pushes.empty() ? kNaN : pushes.front().start),
        errors_(spec, dt),
        com_errors_(spec.settle_s) {}

  /// Records tick `r`; `m`, `d` hold its state (the kinematics of time r.t).
  void record(const ow::sim::StepRecord& r, const mjModel* m, const mjData* d) {
    const Eigen::Vector3d v_lpf = lowPassVelocity(r);
    const Eigen::Vector3d xi_lpf = r.raw_com + b_ * v_lpf;
    xi_lpf_ = xi_lpf;
    errors_.add(r.t, r.truth.dcm, r.est_dcm, r.raw_dcm, xi_lpf, r.est_dcm_covariance.diagonal());
    errors_.feet.add(r.t, r, xi_lpf);
    com_errors_.add(r, v_lpf);
    recordPrePush(r);
    const Eigen::Vector3d xi_lipm = trackJumps(r, m, d);
    if (csv_ != nullptr || on_row_) writeRow(r, v_lpf, xi_lpf, xi_lipm);
  }

  const DcmErrors& errors() const { return errors_; }
  const ComErrors& comErrors() const { return com_errors_; }
  /// the low-pass baseline DCM of the last tick recorded (W, m)
  const Eigen::Vector3d& lpfDcm() const { return xi_lpf_; }

 private:
  /// The low-pass baseline: the kinematic CoM velocity through the Butterworth filter.
  Eigen::Vector3d lowPassVelocity(const ow::sim::StepRecord& r) {
    Eigen::Vector3d v_lpf;
    for (int a = 0; a < 3; ++a) {
      if (first_) lpf_[static_cast<std::size_t>(a)].reset(r.raw_com_velocity[a]);
      v_lpf[a] = lpf_[static_cast<std::size_t>(a)].step(r.raw_com_velocity[a]);
    }
    first_ = false;
    return v_lpf;
  }

  /// The state just before the first push: the initial DCM and support of the capturability
  /// check.
  void recordPrePush(const ow::sim::StepRecord& r) {
    if (have_pre_push_ || !std::isfinite(first_push_) || r.t < first_push_ - 0.5 * dt_) return;
    have_pre_push_ = true;
    result_.dcm_before_push = r.truth.dcm;
    for (int i = 0; i < r.truth.support_polygon.size; ++i) {
      result_.support_polygon.push_back(
          r.truth.support_polygon.vertices[static_cast<std::size_t>(i)]);
    }
  }

  /// LIPM DCM jump of each push: the unpushed LIPM DCM evolves under the measured CoP (exact for
  /// a CoP constant over the tick); the push adds (L7) on top. Returns the LIPM DCM (NaN outside
  /// the pushes).
  Eigen::Vector3d trackJumps(const ow::sim::StepRecord& r, const mjModel* m, const mjData* d) {
    Eigen::Vector3d xi_lipm = Eigen::Vector3d::Constant(kNaN);
    const bool cop_measured = r.truth.cop.allFinite();
    if (cop_measured) last_cop_ = r.truth.cop;
    for (std::size_t i = 0; i < jumps_.size(); ++i) {
      PushJump& j = jumps_[i];
      const ow::sim::Push& push = pushes_[i];
      if (j.done) continue;
      const bool active = push.activeAt(r.t);
      if (active && !j.started) {
        j.started = true;
        j.xi_unpushed = r.truth.dcm.head<2>();
        j.pivot = pivotPushAt(push, m, d);
      }
      if (!j.started) continue;
      const Eigen::Vector2d lipm_jump =
          ow::lipm::pushDcmJumpFinite(push.force.head<2>(), j.ticks * dt_, mass_, omega_);
      xi_lipm.head<2>() = j.xi_unpushed + lipm_jump;
      if (!active) {  // first state after the push
        j.done = true;
        if (jumpDefined(j)) {
          const Eigen::Vector2d sim_jump = r.truth.dcm.head<2>() - j.xi_unpushed;
          result_.simulated_jumps.emplace_back(sim_jump.x(), sim_jump.y(), 0.0);
          result_.lipm_jumps.emplace_back(lipm_jump.x(), lipm_jump.y(), 0.0);
          const Eigen::Vector2d centroidal_jump =
              ow::centroidal::pivotDcmJump(j.pivot, j.ticks * dt_, omega_);
          result_.centroidal_jumps.emplace_back(centroidal_jump.x(), centroidal_jump.y(), 0.0);
        }
        continue;
      }
      if (!cop_measured) ++j.cop_missing;
      const Eigen::Vector2d p = last_cop_.head<2>();
      j.xi_unpushed = p + (j.xi_unpushed - p) * std::exp(omega_ * dt_);
      ++j.ticks;
    }
    return xi_lipm;
  }

  /// The centroidal reference's state at the start of `push` (centroidal.hpp): the whole body's
  /// centroidal inertia, pivoting on the last measured CoP, pushed at the push's point.
  ow::centroidal::PivotPush pivotPushAt(const ow::sim::Push& push, const mjModel* m,
                                        const mjData* d) const {
    ow::centroidal::PivotPush p;
    p.body = ow::centroidal::centroidalInertia(m, d);
    p.pivot = last_cop_;
    const int b = mj_name2id(m, mjOBJ_BODY, push.body.c_str());  // checked by the harness
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
    p.point = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + R * push.point;
    p.force = push.force;
    p.gravity = -m->opt.gravity[2];
    return p;
  }

  /// The unpushed LIPM DCM of push `j` is defined: it evolved under a measured CoP, a tick without
  /// one (a foot lifting for a tick, a bounce) under the last measured CoP, for at most
  /// kMaxCopMissingFraction of the push's ticks.
  bool jumpDefined(const PushJump& j) const {
    return last_cop_.allFinite() &&
           j.cop_missing <= static_cast<int>(kMaxCopMissingFraction * j.ticks);
  }

  /// One timeseries.csv row.
  void writeRow(const ow::sim::StepRecord& r, const Eigen::Vector3d& v_lpf,
                const Eigen::Vector3d& xi_lpf, const Eigen::Vector3d& xi_lipm) {
    row_.t = r.t;
    const std::array<std::pair<Source, std::pair<Eigen::Vector3d, Eigen::Vector3d>>, 5> coms{{
        {Source::kTrue, {r.truth.com, r.truth.com_velocity}},
        {Source::kEst, {r.est_com, r.est_com_velocity}},
        {Source::kRaw, {r.raw_com, r.raw_com_velocity}},
        {Source::kLpf, {r.raw_com, v_lpf}},
        {Source::kCmd, {r.cmd_com, r.cmd_com_velocity}},
    }};
    for (const auto& [s, cv] : coms) {
      row_.comOf(s) = cv.first;
      row_.comvelOf(s) = cv.second;
    }
    row_.dcmOf(Source::kTrue) = r.truth.dcm;
    row_.dcmOf(Source::kEst) = r.est_dcm;
    row_.dcmOf(Source::kRaw) = r.raw_dcm;
    row_.dcmOf(Source::kLpf) = xi_lpf;
    row_.dcmOf(Source::kCmd) = r.cmd_dcm;
    row_.dcmOf(Source::kLipm) = xi_lipm;
    row_.dcmOf(Source::kPlan) = r.plan_dcm;
    row_.cop_true = r.truth.cop.head<2>();
    row_.push_force = r.push_force;
    row_.dcm_est_var = r.est_dcm_covariance.diagonal();
    row_.com_offset_est = r.est_com_offset;
    row_.com_offset_est_var = r.est_com_offset_variance;
    row_.com_offset_true = r.model_com_offset;
    row_.status_est = r.real_status;
    row_.status_cmd = r.commanded_status;
    if (csv_ != nullptr) csv_->write(row_);
    if (on_row_) on_row_(row_);
  }

  const std::vector<ow::sim::Push>& pushes_;
  double dt_, b_, mass_, omega_;
  RunResult& result_;
  TimeseriesWriter* csv_;
  std::function<void(const TimeseriesRow&)> on_row_;
  std::array<Butterworth2, 3> lpf_;
  bool first_ = true;
  std::vector<PushJump> jumps_;
  static constexpr double kMaxCopMissingFraction = 0.1;
  Eigen::Vector3d last_cop_ = Eigen::Vector3d::Constant(kNaN);  // last measured true CoP (W, m)
  bool have_pre_push_ = false;
  double first_push_;
  DcmErrors errors_;
  ComErrors com_errors_;
  Eigen::Vector3d xi_lpf_ = Eigen::Vector3d::Constant(kNaN);
  TimeseriesRow row_;
};

/// The harness of `config`; the model checks the scenario (bodies, joints, keyframe).
std::unique_ptr<ow::sim::Harness> buildHarness(const ScenarioSpec& spec,
                                               const ow::sim::HarnessConfig& config) {
  try {
    std::lock_guard<std::mutex> lock(modelLoadMutex());
    return std::make_unique<ow::sim::Harness>(config);
  } catch (const std::exception& e) {
    throw ScenarioError(sourceOf(spec) + ": the model rejects the scenario: " + e.what());
  }
}

/// The run's folder and timeseries.csv (null without a folder or without timeseries): opened
/// only once the scenario is known to be runnable.
std::unique_ptr<TimeseriesWriter> openOutputs(const RunOptions& options) {
  if (options.out_dir.empty()) return nullptr;
  fs::create_directories(options.out_dir);
  fs::remove(options.out_dir / "summary.json");  // never a stale summary beside a new run
  if (!options.write_timeseries) return nullptr;
  return std::make_unique<TimeseriesWriter>(options.out_dir / "timeseries.csv");
}

/// The end of fault f (s): a fault lasting to the end acts from its start, a one-tick fault ends
/// one tick after it.
double faultEnd(const ow::sim::SensorFault& f, double dt) {
  if (std::isinf(f.duration)) return f.start;
  return f.start + (f.duration > 0.0 ? f.duration : dt);
}

/// recovery_time_s: per fault, the estimate's horizontal error against the RMS error over
/// [settle_s, first fault), observed until the next fault starts or the run ends; the worst.
void computeRecovery(const ScenarioSpec& spec, const DcmErrors& d, RunResult& result) {
  const std::vector<ow::sim::SensorFault>& faults = spec.sensors.faults;
  double worst = kNaN;
  if (!faults.empty() && !d.error_t.empty()) {
    const std::vector<double>& error = d.error;
    const double dt = spec.timestep_s;
    double first = INFINITY;
    for (const ow::sim::SensorFault& f : faults) first = std::min(first, f.start);
    worst = 0.0;
    for (const ow::sim::SensorFault& f : faults) {
      const double end = faultEnd(f, dt);
      double until = d.error_t.back() + dt;
      for (const ow::sim::SensorFault& g : faults) {
        if (&g != &f && g.start >= end) until = std::min(until, g.start);
      }
      result.recoveries.push_back(recoveryTime(d.error_t, error, spec.settle_s, first, end, until));
      worst = std::max(worst, result.recoveries.back().recovery_time_s);
    }
    for (const RecoveryResult& r : result.recoveries) {
      if (std::isnan(r.recovery_time_s)) worst = kNaN;
    }
  }
  result.summary.metrics["recovery_time_s"] = worst;
}

/// Every metric of the run: three DCMs and CoMs against the truth, the LIPM jump, the fall; then
/// the expectations.
void computeMetrics(const ScenarioSpec& spec, const DcmErrors& d, const ComErrors& com,
                    RunResult& result) {
  MetricValues& m = result.summary.metrics;
  const auto errors = [&](const std::string& name, const OnlineHorizontalError& signal) {
    m["dcm_" + name + "_rmse_m"] = signal.rms();
    m["dcm_" + name + "_max_m"] = signal.max();
    m["dcm_" + name + "_lag_s"] = signal.lag().lag_s;
  };
  errors("est", d.est);
  errors("raw", d.raw);
  errors("lpf", d.lpf);
  m["dcm_est_to_lpf_rmse_ratio"] = m["dcm_est_rmse_m"] / m["dcm_lpf_rmse_m"];
  m["dcm_est_to_raw_rmse_ratio"] = m["dcm_est_rmse_m"] / m["dcm_raw_rmse_m"];
  m["dcm_lag_advantage_s"] = m["dcm_lpf_lag_s"] - m["dcm_est_lag_s"];
  d.consistency.write(m);
  d.feet.write(m);
  com.write(m);
  m["lipm_dcm_jump_error_rel"] =
      result.simulated_jumps.empty()
          ? kNaN
          : lipmDcmJumpErrorRel(result.simulated_jumps, result.lipm_jumps);
  m["centroidal_dcm_jump_error_rel"] =
      result.simulated_jumps.empty()
          ? kNaN
          : dcmJumpErrorRel(result.simulated_jumps, result.centroidal_jumps);
  m["lipm_pushes_skipped"] =
      static_cast<double>(spec.pushes.size() - result.simulated_jumps.size());
  m["fell"] = result.sim.fell ? 1.0 : 0.0;
  m["max_recovered_impulse_ns"] = kNaN;
  computeRecovery(spec, d, result);
  // the mean bounds over seeds are owcomm check's (scenario_spec.hpp, ExpectOp)
  result.summary.expectations = evaluateExpectations(perRunExpectations(spec.expect), m);
}

/// `path` relative to `root` when it lies under it (models/owcomm_humanoid.xml), else as is.
std::string underRoot(const fs::path& path, const fs::path& root) {
  const fs::path rel = fs::absolute(path).lexically_normal().lexically_relative(
      fs::absolute(root).lexically_normal());
  return !rel.empty() && *rel.begin() != ".." ? rel.string() : path.string();
}

/// summary.json's fields besides metrics and expectations (wall_time_s last, by the caller).
void fillSummary(const ScenarioSpec& spec, const ow::sim::HarnessConfig& config,
                 const fs::path& repo_root, RunResult& result) {
  Summary& s = result.summary;
  s.scenario = spec.name;
  s.seed = spec.seed;
  s.model = underRoot(config.model_path, repo_root);
  nlohmann::ordered_json& x = s.extra;
  x["description"] = spec.description;
  x["source"] = spec.source_path.string();
  x["robot"] = config.robot_spec.name;
  x["overrides"] = spec.overrides;
  x["duration_s"] = spec.duration_s;
  x["dcm_source"] = toString(spec.dcm_source);
  x["fkm_base_orientation"] = toString(spec.robot.base_orientation);
  x["imu"] = config.imu.name;
  x["encoders"] = config.encoders.name;
  x["force_torque"] = config.force_torque.name;
  x["lpf_cutoff_hz"] = spec.lpf_cutoff_hz;
  nlohmann::ordered_json pushes = nlohmann::ordered_json::array();
  for (const ow::sim::Push& p : config.pushes) {
    pushes.push_back({{"body", p.body},
                      {"start_s", p.start},
                      {"duration_s", p.duration},
                      {"impulse_ns", vec(p.impulse())}});
  }
  x["pushes"] = pushes;
  nlohmann::ordered_json jumps_json = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < result.simulated_jumps.size(); ++i) {
    jumps_json.push_back({{"simulated_m", vec(result.simulated_jumps[i])},
                          {"lipm_m", vec(result.lipm_jumps[i])},
                          {"centroidal_m", vec(result.centroidal_jumps[i])}});
  }
  x["lipm"] = {{"mass_kg", result.mass}, {"omega_per_s", result.omega}, {"dcm_jumps", jumps_json}};
  x["steps"] = result.sim.steps;
  x["fall_time_s"] = result.sim.fell ? number(result.sim.fall_time) : nullptr;
  x["max_com_drift_m"] = result.sim.max_com_drift;
  if (spec.sensors.faults.empty()) return;
  nlohmann::ordered_json recovery = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < result.recoveries.size(); ++i) {
    const ow::sim::SensorFault& f = spec.sensors.faults[i];
    const RecoveryResult& r = result.recoveries[i];
    recovery.push_back({{"type", toString(f.type)},
                        {"start_s", f.start},
                        {"end_s", faultEnd(f, spec.timestep_s)},
                        {"nominal_m", number(r.nominal_m)},
                        {"threshold_m", number(r.threshold_m)},
                        {"recovery_time_s", number(r.recovery_time_s)},
                        {"reason", r.reason}});
  }
  x["recovery"] = recovery;
}

/// The sole centre (x, y, W) and yaw of a foot's sole geom now.
ow::walking::FootPose solePose(const mjModel* m, const mjData* d, const std::string& geom) {
  const int g = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
  const mjtNum* R = d->geom_xmat + 9 * g;
  return {Eigen::Vector2d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]), std::atan2(R[3], R[0])};
}

/// The walk of `spec` planned from where the world stands now (the keyframe's soles and CoM),
/// handed to the harness; null if the scenario does not walk.
std::shared_ptr<const ow::walking::PlannedWalk> startWalk(const ScenarioSpec& spec,
                                                          ow::sim::Harness& harness) {
  if (!spec.walk) return nullptr;
  const mjModel* m = harness.world().model();
  const mjData* d = harness.world().data();
  const ow::sim::RobotSpec& robot = harness.config().robot_spec;
  ow::walking::Stance stance;
  stance.left = solePose(m, d, robot.feet[0].sole_geom);
  stance.right = solePose(m, d, robot.feet[1].sole_geom);
  ow::walking::DcmStart start;
  const int base = mj_name2id(m, mjOBJ_BODY, robot.base_body.c_str());
  start.com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * base);
  ow::walking::DcmPlanParams params;
  params.com_height = start.com.z();
  params.gravity = harness.config().robot.comm.estimator.gravity;
  params.final_double_support_time = spec.walk->final_double_support_s;
  std::vector<ow::walking::Footstep> steps;
  try {
    steps = spec.walk->generator.generate(stance);
    const std::vector<ow::walking::FootstepProblem> problems = ow::walking::validate(stance, steps);
    if (!problems.empty()) throw std::invalid_argument(problems.front().toString());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(sourceOf(spec) + ": walk: " + e.what());
  }
  auto walk = std::make_shared<const ow::walking::PlannedWalk>(stance, std::move(steps), start,
                                                               params, spec.walk->start_s);
  harness.setWalk(walk, spec.walk->controller);
  return walk;
}

/// The half length and half width of each sole box {left, right} (m).
std::array<ow::walking::SoleHalfSize, 2> soleHalfSizes(const ow::sim::Harness& h) {
  const mjModel* m = h.world().model();
  std::array<ow::walking::SoleHalfSize, 2> half{};
  for (std::size_t f = 0; f < 2; ++f) {
    const int g = mj_name2id(m, mjOBJ_GEOM, h.config().robot_spec.feet[f].sole_geom.c_str());
    half[f] = Eigen::Vector2d(m->geom_size[3 * g], m->geom_size[3 * g + 1]);
  }
  return half;
}

/// A footsteps.csv row of kind `kind` for `foot`, planned at `plan`, its sole `half`.
FootstepRecord footstepRecord(const char* kind, int index, ow::walking::Side foot,
                              const ow::walking::FootPose& plan,
                              const ow::walking::SoleHalfSize& half) {
  FootstepRecord r;
  r.kind = kind;
  r.index = index;
  r.foot = foot;
  r.plan = plan;
  r.sole_half_length = half.x();
  r.sole_half_width = half.y();
  return r;
}

/// The two soles of `stance` as footsteps.csv's stance rows (landed where they stand, at `t`).
void appendStance(const ow::walking::Stance& stance,
                  const std::array<ow::walking::SoleHalfSize, 2>& half, double t,
                  std::vector<FootstepRecord>& out) {
  for (const ow::walking::Side side : {ow::walking::Side::kLeft, ow::walking::Side::kRight}) {
    const std::size_t f = ow::walking::footIndex(side);
    FootstepRecord r =
        footstepRecord("stance", static_cast<int>(f), side, stance.foot(side), half[f]);
    r.landed = true;
    r.landed_s = t;
    r.actual = r.plan;
    out.push_back(r);
  }
}

/// footsteps.csv's rows of `walk` before it is walked: its stance, then its footsteps as planned.
std::vector<FootstepRecord> plannedFootsteps(const ow::walking::PlannedWalk& walk,
                                             const std::array<ow::walking::SoleHalfSize, 2>& half) {
  std::vector<FootstepRecord> out;
  appendStance(walk.stance(), half, walk.startTime(), out);
  for (std::size_t k = 0; k < walk.footsteps().size(); ++k) {
    const ow::walking::Footstep& step = walk.footsteps()[k];
    FootstepRecord r =
        footstepRecord("walk", static_cast<int>(k), step.foot, {step.position, step.yaw},
                       half[ow::walking::footIndex(step.foot)]);
    r.lift_s = walk.liftTime(k);
    r.land_s = r.lift_s + step.step_time;
    out.push_back(r);
  }
  return out;
}

/// What a walk did: footsteps landed, each landing's sole error against the plan, the pelvis
/// drift from the start, the metrics through the gait (true poses; for the report, not for the
/// controller). For a run that does not walk (walk null) every walk_* metric is NaN.
struct WalkTally {
  WalkTally(const ow::walking::PlannedWalk* walk, const ow::sim::Harness& h, double settle_s)
      : walk(walk), gait(walk, settle_s, h.world().timestep()) {
    const mjModel* m = h.world().model();
    for (std::size_t f = 0; f < 2; ++f) {
      sole_geoms[f] = mj_name2id(m, mjOBJ_GEOM, h.config().robot_spec.feet[f].sole_geom.c_str());
    }
    if (walk) footsteps = plannedFootsteps(*walk, soleHalfSizes(h));
  }

  /// Records the harness's tick; `xi_lpf` its low-pass baseline DCM.
  void record(const ow::sim::Harness& h, const Eigen::Vector3d& xi_lpf) {
    const mjModel* m = h.world().model();
    const mjData* d = h.world().data();
    const ow::sim::StepRecord& r = h.record();
    if (!pelvis_start.allFinite()) pelvis_start = r.truth.pelvis_position.head<2>();
    pelvis_end = r.truth.pelvis_position.head<2>();
    gait.add(tickOf(r, xi_lpf, d));
    const int now = h.walkReference().steps_landed;
    if (now <= landed) return;
    // the footstep just landed: its sole against the plan
    const ow::walking::Footstep& step = walk->footsteps()[static_cast<std::size_t>(now - 1)];
    const std::string& geom =
        h.config().robot_spec.feet[ow::walking::footIndex(step.foot)].sole_geom;
    const ow::walking::FootPose sole = solePose(m, d, geom);
    const double e = (sole.position - step.position).norm();
    max_landing_error = std::max(max_landing_error, e);
    sum_landing_error += e;
    landed = now;
    FootstepRecord& record = footsteps[2 + static_cast<std::size_t>(now - 1)];
    record.landed = true;
    record.landed_s = r.t;
    record.actual = sole;
  }

  /// The gait metrics and the footstep counts (walk_steps_missed, …) into `m`.
  void write(MetricValues& m) const {
    gait.write(m);
    const double planned = walk ? static_cast<double>(walk->footsteps().size()) : kNaN;
    m["walk_steps_missed"] = planned - landed;
    m["walk_touchdowns_missed"] = planned - gait.touchdowns();
    m["walk_landing_error_max_m"] = landed > 0 ? max_landing_error : kNaN;
    m["walk_landing_error_mean_m"] = landed > 0 ? sum_landing_error / landed : kNaN;
  }

  const ow::walking::PlannedWalk* walk;
  WalkMetrics gait;
  std::array<int, 2> sole_geoms{};
  int landed = 0;
  double max_landing_error = 0.0;
  double sum_landing_error = 0.0;
  Eigen::Vector2d pelvis_start = Eigen::Vector2d::Constant(kNaN);
  Eigen::Vector2d pelvis_end = Eigen::Vector2d::Zero();
  /// footsteps.csv's rows: the two stance soles, then the plan's footsteps
  std::vector<FootstepRecord> footsteps;

 private:
  WalkTick tickOf(const ow::sim::StepRecord& r, const Eigen::Vector3d& xi_lpf,
                  const mjData* d) const {
    WalkTick k;
    k.t = r.t;
    k.dcm_true = r.truth.dcm;
    k.dcm_est = r.est_dcm;
    k.dcm_lpf = xi_lpf;
    k.dcm_cmd = r.cmd_dcm;
    k.com_true = r.truth.com;
    k.com_est = r.est_com;
    k.comvel_true = r.truth.com_velocity;
    k.comvel_est = r.est_com_velocity;
    k.contact = {r.truth.left_contact, r.truth.right_contact};
    for (std::size_t f = 0; f < 2; ++f) {
      const mjtNum* p = d->geom_xpos + 3 * sole_geoms[f];
      k.sole[f] = Eigen::Vector2d(p[0], p[1]);
    }
    return k;
  }
};

/// The recovery steps of a standing scenario with `stepping:` (step_recovery.hpp): watches the
/// ICP of the controller's DCM source each tick and, when it leaves the two soles' support, plans
/// one footstep from the source's CoM and DCM and hands it to the harness (the walking controller
/// then replaces the balancer); re-chooses the landing while the foot swings. Once the foot has
/// landed the watch begins again on the new stance, up to max_steps steps. The stance is the
/// soles' poses at the decision (MuJoCo's, as a walk's plan starts from them; the feedback
/// relative to the feet absorbs the odometry's few mm).
class StepTally {
 public:
  StepTally(const ScenarioSpec& spec, const ow::sim::Harness& h)
      : spec_(spec), soles_(soleHalfSizes(h)) {
    for (std::size_t f = 0; f < 2; ++f) geoms_[f] = h.config().robot_spec.feet[f].sole_geom;
  }

  /// After each tick: steps when the ICP has left the support, adjusts the landing while the
  /// foot swings, checks the landing.
  void record(ow::sim::Harness& h) {
    if (!spec_.stepping) return;
    const ow::sim::StepRecord& r = h.record();
    const Eigen::Vector2d icp = r.controller_dcm.head<2>();
    if (!steps_.empty() && !steps_.back().landed) {
      if (h.walkReference().steps_landed < 1) {
        adjust(h, icp);
      } else {
        land(h);
      }
      return;
    }
    if (static_cast<int>(steps_.size()) >= spec_.stepping->max_steps || declined_) return;
    const ow::walking::Stance stance = stanceNow(h);
    if (std::isnan(trigger_time_) &&
        ow::walking::needsStep(ow::walking::supportPolygon(stance, soles_), icp, *spec_.stepping)) {
      trigger_time_ = r.t;
    }
    if (r.t >= trigger_time_ + spec_.stepping->decision_delay - 0.5 * h.world().timestep()) {
      step(h, stance, icp);
    }
  }

  /// steps_taken, step_trigger_time_s (the first step's), step_in_capture_region (every step's),
  /// step_landing_error_m (the largest) into `m`, each step's details into `extra`
  /// ("recovery_steps")
  void write(MetricValues& m, nlohmann::ordered_json& extra) const {
    if (!spec_.stepping) return;
    m["steps_taken"] = static_cast<double>(steps_.size());
    if (declined_)
      extra["recovery_declined"] = {{"t", declined_time_}, {"status", declined_status_}};
    if (steps_.empty()) return;
    m["step_trigger_time_s"] = steps_.front().trigger_time;
    double in_region = 1.0, landing_error = kNaN;
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const Step& k : steps_) {
      in_region = std::min(in_region, k.choice.in_region ? 1.0 : 0.0);
      if (k.landed && !(k.landing_error <= landing_error)) landing_error = k.landing_error;
      all.push_back(k.json());
    }
    m["step_in_capture_region"] = in_region;
    m["step_landing_error_m"] = landing_error;
    extra["recovery_steps"] = all;
  }

  /// footsteps.csv's rows: the soles where the first step was decided, then each step, its
  /// landing as last chosen
  void appendFootsteps(std::vector<FootstepRecord>& out) const {
    if (steps_.empty()) return;
    appendStance(steps_.front().stance, soles_, steps_.front().walk->startTime(), out);
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      const Step& k = steps_[i];
      const ow::walking::Footstep& f = k.choice.footstep;
      FootstepRecord r =
          footstepRecord("recovery", static_cast<int>(i), f.foot, {f.position, f.yaw},
                         soles_[ow::walking::footIndex(f.foot)]);
      // the times are the walk's (a re-chosen landing's step_time is the swing time left)
      r.lift_s = k.walk->startTime() + k.walk->footstep().double_support_time;
      r.land_s = k.walk->landingTime();
      r.landed = k.landed;
      r.landed_s = k.landed_s;
      r.actual = k.actual;
      out.push_back(r);
    }
  }

 private:
  /// One recovery step: its walk, its choice (the last), what the runner saw.
  struct Step {
    std::shared_ptr<ow::walking::RecoveryWalk> walk;
    ow::walking::Stance stance;
    ow::walking::RecoveryStep choice;
    Eigen::Vector2d icp = Eigen::Vector2d::Zero();
    Eigen::Vector2d first_position = Eigen::Vector2d::Zero();
    double trigger_time = kNaN;
    bool landed = false;
    double landing_error = kNaN;
    /// when it landed and the true sole then
    double landed_s = kNaN;
    ow::walking::FootPose actual;

    nlohmann::ordered_json json() const {
      const auto point = [](const Eigen::Vector2d& v) {
        return nlohmann::ordered_json{v.x(), v.y()};
      };
      nlohmann::ordered_json region = nlohmann::ordered_json::array();
      for (const Eigen::Vector2d& v : choice.region.region) region.push_back(point(v));
      const ow::walking::Footstep& f = choice.footstep;
      return {{"foot", ow::walking::sideName(f.foot)},
              {"trigger_s", trigger_time},
              {"decided_s", walk->startTime()},
              {"icp_at_decision", point(icp)},
              {"first_position", point(first_position)},
              {"position", point(f.position)},
              {"yaw", f.yaw},
              {"icp_at_touchdown", point(choice.icp_at_touchdown)},
              {"capture_region_status", ow::lipm::statusName(choice.region.status)},
              {"capture_region", region},
              {"landing_error_m", landed ? nlohmann::ordered_json(landing_error) : nullptr}};
    }
  };

  ow::walking::Stance stanceNow(const ow::sim::Harness& h) const {
    ow::walking::Stance stance;
    stance.left = solePose(h.world().model(), h.world().data(), geoms_[0]);
    stance.right = solePose(h.world().model(), h.world().data(), geoms_[1]);
    return stance;
  }

  /// Plans the recovery footstep for the ICP `icp` and hands it to the harness.
  void step(ow::sim::Harness& h, const ow::walking::Stance& stance, const Eigen::Vector2d& icp) {
    const ow::sim::StepRecord& r = h.record();
    const double b = h.dcmTimeConstant();
    const double omega = 1.0 / b;
    Step k;
    k.choice =
        ow::walking::chooseRecoveryStep(stance, soles_, icp, omega, r.foot_load, *spec_.stepping);
    if (k.choice.region.empty()) {
      // no step captures this ICP: the balancer's ankles go on (a step sideways from the far
      // foot, out of reach, fell at 42 N s where the ankles alone stood: docs/walking.md)
      declined_ = true;
      declined_status_ = ow::lipm::statusName(k.choice.region.status);
      declined_time_ = r.t;
      return;
    }
    // the reference starts from the source's CoM and DCM (the ones the controller is fed)
    const Eigen::Vector3d& com = *h.controllerFeedback().com;
    k.walk = std::make_shared<ow::walking::RecoveryWalk>(
        stance, k.choice.footstep, icp, com, k.choice.cop, omega,
        spec_.stepping->final_double_support_time, r.t);
    h.setWalk(k.walk, spec_.stepping->controller);
    k.stance = stance;
    k.icp = icp;
    k.first_position = k.choice.footstep.position;
    k.trigger_time = trigger_time_;
    trigger_time_ = kNaN;
    steps_.push_back(std::move(k));
  }

  /// While the foot swings, until freeze_time before touchdown: the landing for the ICP now.
  void adjust(const ow::sim::Harness& h, const Eigen::Vector2d& icp) {
    Step& k = steps_.back();
    const double left = k.walk->landingTime() - h.record().t;
    if (left < spec_.stepping->freeze_time || !icp.allFinite()) return;
    k.choice = ow::walking::landingFor(k.stance, soles_, icp, 1.0 / h.dcmTimeConstant(),
                                       k.choice.footstep.foot,
                                       std::min(left, spec_.stepping->swing_time), *spec_.stepping);
    // the reference's landing moves when the choice moved by more than a millimetre
    if ((k.choice.footstep.position - k.walk->footstep().position).norm() > 1e-3) {
      k.walk->moveLanding(k.choice.footstep.position);
    }
  }

  /// The step's landing: its sole against the chosen footstep.
  void land(const ow::sim::Harness& h) {
    Step& k = steps_.back();
    k.landed = true;
    const std::string& geom = geoms_[ow::walking::footIndex(k.choice.footstep.foot)];
    k.actual = solePose(h.world().model(), h.world().data(), geom);
    k.landed_s = h.record().t;
    k.landing_error = (k.actual.position - k.choice.footstep.position).norm();
  }

  const ScenarioSpec& spec_;
  std::array<std::string, 2> geoms_;
  std::array<ow::walking::SoleHalfSize, 2> soles_{};
  std::vector<Step> steps_;
  double trigger_time_ = kNaN;
  /// a step that no capture region allowed (the first such ends the watch)
  bool declined_ = false;
  std::string declined_status_;
  double declined_time_ = kNaN;
};

}  // namespace

ow::sim::HarnessConfig toHarnessConfig(const ScenarioSpec& spec, const fs::path& repo_root) {
  const RobotSide side = robotSideOf(resolveRobot(spec, repo_root));
  const RobotDescriptionFile& robot = side.file;
  ow::sim::HarnessConfig c = ow::sim::defaultHarnessConfig(robot.modelPath().string(), "");
  c.robot_spec = robot.spec;
  c.model_edits = side.edits;
  c.timestep = spec.timestep_s;
  c.duration = spec.duration_s;
  c.seed = spec.seed;
  c.keyframe = spec.initial.keyframe.empty() ? robot.spec.keyframe : spec.initial.keyframe;
  c.initial_joints = spec.initial.joints;
  c.dcm_source = spec.dcm_source;
  c.controller = spec.controller;
  for (double* gain : {&c.controller.leg_kp, &c.controller.leg_kd, &c.controller.ankle_kp,
                       &c.controller.ankle_kd, &c.controller.arm_kp, &c.controller.arm_kd}) {
    *gain *= side.gain_scale;
  }
  c.pushes = spec.pushes;
  c.imu = spec.sensors.imu.config;
  c.encoders = spec.sensors.encoders.config;
  c.force_torque = spec.sensors.ft.config;
  c.faults = spec.sensors.faults;
  // the robot side, its estimators with the control period; the model with its mass errors
  c.robot = spec.robot;
  c.robot.comm.estimator = toEstimatorConfig(spec);
  if (!spec.nominal_com_height_given) {
    c.robot.comm.estimator.nominal_com_height =
        std::isnan(robot.spec.com_height) ? side.measured_com_height : robot.spec.com_height;
  }
  const std::shared_ptr<const ow::RobotModel>& exact = side.model;
  const std::shared_ptr<const ow::RobotModel> perturbed = mismatchedModel(spec, *exact);
  c.robot_model = perturbed ? perturbed : exact;
  c.model_differs = perturbed != nullptr;
  c.stop_on_fall = true;
  return c;
}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  const ow::sim::HarnessConfig config = toHarnessConfig(spec, options.repo_root);

  // build the harness (ScenarioError if the model rejects the scenario)
  const std::unique_ptr<ow::sim::Harness> harness = buildHarness(spec, config);
  const double b = harness->dcmTimeConstant();
  const std::shared_ptr<const ow::walking::PlannedWalk> walk = startWalk(spec, *harness);
  WalkTally walk_tally(walk.get(), *harness, spec.settle_s);
  StepTally step_tally(spec, *harness);
  result.mass = harness->world().model()->body_subtreemass[0];
  result.omega = 1.0 / b;

  // open the outputs, now that the scenario is known to be runnable
  const std::unique_ptr<TimeseriesWriter> csv = openOutputs(options);

  // per-tick recording: the baselines, LIPM jump tracking, the CSV row, the caller's hooks
  TickRecorder recorder(spec, config.pushes, harness->world().timestep(), b, result.mass, result,
                        csv.get(), options.on_row);
  std::int64_t tick = 0;
  const auto on_step = [&](const ow::sim::StepRecord& r) {
    recorder.record(r, harness->world().model(), harness->world().data());
    if (walk) walk_tally.record(*harness, recorder.lpfDcm());
    step_tally.record(*harness);
    if (options.on_step) options.on_step(r, harness->world().model(), harness->world().data());
    if (options.progress && ++tick % 200 == 0) options.progress(r.t / spec.duration_s);
  };

  // run
  if (options.on_start) {
    options.on_start(harness->world().model(), harness->world().data(),
                     harness->world().modelText());
  }
  try {
    result.sim = harness->run(on_step);
  } catch (const ow::sim::MujocoWarningError& e) {
    throw SimulationError(sourceOf(spec) + ": simulation failed at t = " +
                          std::to_string(e.time()) + " s: " + e.what());
  }
  if (options.progress) options.progress(1.0);

  // metrics (the walk's first: computeMetrics evaluates the expectations), then the summary (the
  // wall time last)
  walk_tally.write(result.summary.metrics);
  step_tally.write(result.summary.metrics, result.summary.extra);
  computeMetrics(spec, recorder.errors(), recorder.comErrors(), result);
  fillSummary(spec, config, options.repo_root, result);
  result.summary.extra["dcm_est_rmse_per_minute_m"] = recorder.errors().per_minute.write();
  result.summary.extra["dcm_feet_est_rmse_per_minute_m"] =
      recorder.errors().feet.per_minute.write();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.summary.extra["wall_time_s"] = result.wall_time_s;
  if (walk) {
    auto& w = result.summary.extra["walk"];
    w["footsteps_planned"] = walk->footsteps().size();
    w["footsteps_landed"] = walk_tally.landed;
    w["landing_error_max_m"] = walk_tally.max_landing_error;
    w["landing_error_mean_m"] =
        walk_tally.landed > 0 ? walk_tally.sum_landing_error / walk_tally.landed : 0.0;
    w["pelvis_drift_m"] = (walk_tally.pelvis_end - walk_tally.pelvis_start).norm();
    w["plan_end_s"] = walk->endTime();
    w["touchdowns"] = walk_tally.gait.touchdowns();
  }

  // write (footsteps.csv only for a run that stepped)
  result.footsteps = std::move(walk_tally.footsteps);
  step_tally.appendFootsteps(result.footsteps);
  if (csv) csv->commit();
  if (!options.out_dir.empty() && !result.footsteps.empty()) {
    writeFootstepsCsv(options.out_dir / "footsteps.csv", result.footsteps);
  }
  if (!options.out_dir.empty()) writeSummaryJson(options.out_dir / "summary.json", result.summary);
  return result;
}

std::string formatRunReport(const RunResult& result) {
  std::ostringstream out;
  const Summary& s = result.summary;
  char line[256];
  out << "scenario " << s.scenario << " (seed " << s.seed << ", model " << s.model << ")\n";
  std::snprintf(line, sizeof(line), "  %-34s %14s  %s\n", "metric", "value", "unit");
  out << line;
  for (const MetricInfo& info : metricCatalog()) {
    const auto it = s.metrics.find(info.name);
    const double v = it == s.metrics.end() ? kNaN : it->second;
    if (info.is_bool) {
      std::snprintf(line, sizeof(line), "  %-34s %14s\n", info.name.c_str(),
                    v != 0.0 ? "true" : "false");
    } else if (std::isfinite(v)) {
      std::snprintf(line, sizeof(line), "  %-34s %14.6g  %s\n", info.name.c_str(), v,
                    info.unit.c_str());
    } else {
      std::snprintf(line, sizeof(line), "  %-34s %14s  %s\n", info.name.c_str(), "-",
                    info.unit.c_str());
    }
    out << line;
  }
  if (!s.expectations.empty()) {
    out << "expectations:\n";
    for (const ExpectationResult& e : s.expectations) {
      std::snprintf(line, sizeof(line), "  %-4s %-34s %12.6g %-3s %-12.6g\n",
                    e.pass ? "ok" : "FAIL", e.metric.c_str(), e.value, toString(e.op), e.threshold);
      out << line;
    }
  }
  return out.str();
}

}  // namespace ow::scenarios
