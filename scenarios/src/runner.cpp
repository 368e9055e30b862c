#include "ow/scenarios/runner.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>

#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "ow/models/mjcf_to_urdf.hpp"
#include "ow/scenarios/butterworth.hpp"
#include "ow/scenarios/lipm.hpp"
#include "ow/scenarios/scenario_loader.hpp"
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

/// The robot-side model of an MJCF: its URDF conversion (what the build generates), loaded once
/// per file and shared read-only.
std::shared_ptr<const ow::RobotModel> robotModelOf(const fs::path& mjcf) {
  static std::map<std::string, std::shared_ptr<const ow::RobotModel>> cache;
  std::lock_guard<std::mutex> lock(modelLoadMutex());
  const std::string key = fs::weakly_canonical(mjcf).string();
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  char error[1000] = "";
  mjModel* m = mj_loadXML(key.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw ScenarioError(key + ": model: MuJoCo cannot load it: " + error);
  std::string urdf;
  try {
    urdf = ow::models::mjcfToUrdf(*m);
  } catch (...) {
    mj_deleteModel(m);
    throw;
  }
  mj_deleteModel(m);
  auto model = std::make_shared<const ow::RobotModel>(ow::loadUrdfString(urdf, key + " (URDF)"));
  cache.emplace(key, model);
  return model;
}

/// The robot-side model with the scenario's mass errors: named factors first, then the noise.
std::shared_ptr<const ow::RobotModel> mismatchedModel(const ScenarioSpec& spec,
                                                      const ow::RobotModel& exact) {
  const ModelMismatchSpec& mm = spec.model_mismatch;
  if (mm.link_mass_scale.empty() && mm.mass_noise_rel == 0.0) return nullptr;
  auto model = std::make_shared<ow::RobotModel>(exact);
  for (const auto& [name, factor] : mm.link_mass_scale) {
    const int k = model->linkIndex(name);
    if (k < 0 || !(model->links[static_cast<std::size_t>(k)].mass > 0.0)) {
      std::string massive;
      for (const Link& l : model->links) {
        if (l.mass > 0.0) massive += (massive.empty() ? "" : ", ") + l.name;
      }
      throw ScenarioError(sourceOf(spec) + ": model_mismatch.link_mass_scale." + name +
                          ": expected a link with mass of the robot-side URDF (" + massive +
                          "), got " + (k < 0 ? "an unknown link" : "a massless link"));
    }
    model->links[static_cast<std::size_t>(k)].mass *= factor;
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
  bool valid = true;  // false if the CoP was undefined (no contact) during the push
  int ticks = 0;      // force steps applied so far
  Eigen::Vector2d xi_unpushed = Eigen::Vector2d::Zero();  // LIPM DCM without the push (W, m)
};

}  // namespace

ow::sim::HarnessConfig toHarnessConfig(const ScenarioSpec& spec, const fs::path& repo_root) {
  const fs::path mjcf = resolveModelPath(spec, repo_root);
  ow::sim::HarnessConfig c = ow::sim::defaultHarnessConfig(mjcf.string(), "");
  c.timestep = spec.timestep_s;
  c.duration = spec.duration_s;
  c.seed = spec.seed;
  c.keyframe = spec.initial.keyframe;
  c.initial_joints = spec.initial.joints;
  c.dcm_source = spec.dcm_source;
  c.controller = spec.controller;
  c.pushes = spec.pushes;
  c.imu = spec.sensors.imu.config;
  c.encoders = spec.sensors.encoders.config;
  c.force_torque = spec.sensors.ft.config;
  c.faults = spec.sensors.faults;
  // the robot side, its estimators with the control period; the model with its mass errors
  c.robot = spec.robot;
  c.robot.comm.estimator = toEstimatorConfig(spec);
  const std::shared_ptr<const ow::RobotModel> exact = robotModelOf(mjcf);
  const std::shared_ptr<const ow::RobotModel> perturbed = mismatchedModel(spec, *exact);
  c.robot_model = perturbed ? perturbed : exact;
  c.stop_on_fall = true;
  return c;
}

RunResult runScenario(const ScenarioSpec& spec, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  const ow::sim::HarnessConfig config = toHarnessConfig(spec, options.repo_root);

  // the harness checks the scenario against the model (bodies, joints, keyframe)
  std::unique_ptr<ow::sim::Harness> harness;
  try {
    std::lock_guard<std::mutex> lock(modelLoadMutex());
    harness = std::make_unique<ow::sim::Harness>(config);
  } catch (const std::exception& e) {
    throw ScenarioError(sourceOf(spec) + ": the model rejects the scenario: " + e.what());
  }
  const double dt = harness->world().timestep();
  const double b = harness->dcmTimeConstant();
  const double omega = 1.0 / b;
  const double mass = harness->world().model()->body_subtreemass[0];
  result.mass = mass;
  result.omega = omega;

  // output files: opened only now that the scenario is known to be runnable
  std::unique_ptr<TimeseriesWriter> csv;
  if (!options.out_dir.empty()) {
    fs::create_directories(options.out_dir);
    fs::remove(options.out_dir / "summary.json");  // never a stale summary beside a new run
    if (options.write_timeseries) {
      csv = std::make_unique<TimeseriesWriter>(options.out_dir / "timeseries.csv");
    }
  }

  // series for the metrics
  std::vector<double> t;
  Vec3Series dcm_true, dcm_est, dcm_raw, dcm_lpf;
  const auto n_expected = static_cast<std::size_t>(std::llround(spec.duration_s / dt));
  for (Vec3Series* s : {&dcm_true, &dcm_est, &dcm_raw, &dcm_lpf}) s->reserve(n_expected);
  t.reserve(n_expected);
  std::array<Butterworth2, 3> lpf{Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt),
                                  Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt),
                                  Butterworth2(spec.lpf_cutoff_hz, 1.0 / dt)};
  std::vector<PushJump> jumps(config.pushes.size());
  bool first = true;
  bool have_pre_push = false;
  const double first_push = config.pushes.empty() ? kNaN : config.pushes.front().start;
  TimeseriesRow row;
  std::int64_t tick = 0;

  const auto on_step = [&](const ow::sim::StepRecord& r) {
    // low-pass baseline: kinematic CoM, its velocity through the Butterworth filter
    Eigen::Vector3d v_lpf;
    for (int a = 0; a < 3; ++a) {
      if (first) lpf[static_cast<std::size_t>(a)].reset(r.raw_com_velocity[a]);
      v_lpf[a] = lpf[static_cast<std::size_t>(a)].step(r.raw_com_velocity[a]);
    }
    first = false;
    const Eigen::Vector3d xi_lpf = r.raw_com + b * v_lpf;
    t.push_back(r.t);
    dcm_true.push_back(r.truth.dcm);
    dcm_est.push_back(r.est_dcm);
    dcm_raw.push_back(r.raw_dcm);
    dcm_lpf.push_back(xi_lpf);

    // the state just before the first push: the initial DCM and support of the capturability check
    if (!have_pre_push && std::isfinite(first_push) && r.t >= first_push - 0.5 * dt) {
      have_pre_push = true;
      result.dcm_before_push = r.truth.dcm;
      for (int i = 0; i < r.truth.support_polygon.size; ++i) {
        result.support_polygon.push_back(
            r.truth.support_polygon.vertices[static_cast<std::size_t>(i)]);
      }
    }

    // LIPM DCM jump of each push: the unpushed LIPM DCM evolves under the measured CoP (exact for
    // a CoP constant over the tick); the push adds (L7) on top
    Eigen::Vector3d xi_lipm = Eigen::Vector3d::Constant(kNaN);
    for (std::size_t i = 0; i < jumps.size(); ++i) {
      PushJump& j = jumps[i];
      const ow::sim::Push& push = config.pushes[i];
      if (j.done) continue;
      const bool active = push.activeAt(r.t);
      if (active && !j.started) {
        j.started = true;
        j.xi_unpushed = r.truth.dcm.head<2>();
      }
      if (!j.started) continue;
      const Eigen::Vector2d lipm_jump =
          ow::lipm::pushDcmJumpFinite(push.force.head<2>(), j.ticks * dt, mass, omega);
      xi_lipm.head<2>() = j.xi_unpushed + lipm_jump;
      if (!active) {  // first state after the push
        j.done = true;
        if (j.valid) {
          const Eigen::Vector2d sim_jump = r.truth.dcm.head<2>() - j.xi_unpushed;
          result.simulated_jumps.emplace_back(sim_jump.x(), sim_jump.y(), 0.0);
          result.lipm_jumps.emplace_back(lipm_jump.x(), lipm_jump.y(), 0.0);
        }
        continue;
      }
      const Eigen::Vector2d p = r.truth.cop.head<2>();
      if (!p.allFinite()) j.valid = false;
      j.xi_unpushed = p + (j.xi_unpushed - p) * std::exp(omega * dt);
      ++j.ticks;
    }

    if (csv) {
      row.t = r.t;
      const std::array<std::pair<Source, std::pair<Eigen::Vector3d, Eigen::Vector3d>>, 5> coms{{
          {Source::kTrue, {r.truth.com, r.truth.com_velocity}},
          {Source::kEst, {r.est_com, r.est_com_velocity}},
          {Source::kRaw, {r.raw_com, r.raw_com_velocity}},
          {Source::kLpf, {r.raw_com, v_lpf}},
          {Source::kCmd, {r.cmd_com, (r.cmd_dcm - r.cmd_com) / b}},
      }};
      for (const auto& [s, cv] : coms) {
        row.comOf(s) = cv.first;
        row.comvelOf(s) = cv.second;
      }
      row.dcmOf(Source::kTrue) = r.truth.dcm;
      row.dcmOf(Source::kEst) = r.est_dcm;
      row.dcmOf(Source::kRaw) = r.raw_dcm;
      row.dcmOf(Source::kLpf) = xi_lpf;
      row.dcmOf(Source::kCmd) = r.cmd_dcm;
      row.dcmOf(Source::kLipm) = xi_lipm;
      row.cop_true = r.truth.cop.head<2>();
      row.push_force = r.push_force;
      row.dcm_est_var = r.est_dcm_covariance.diagonal();
      csv->write(row);
    }
    if (options.on_step) options.on_step(r, harness->world().model(), harness->world().data());
    if (options.progress && ++tick % 200 == 0) options.progress(r.t / spec.duration_s);
  };

  if (options.on_start) options.on_start(harness->world().model(), harness->world().data());
  try {
    result.sim = harness->run(on_step);
  } catch (const ow::sim::MujocoWarningError& e) {
    throw SimulationError(sourceOf(spec) + ": simulation failed at t = " +
                          std::to_string(e.time()) + " s: " + e.what());
  }
  if (options.progress) options.progress(1.0);

  // metrics: three DCMs against the truth
  MetricValues& m = result.summary.metrics;
  const double settle = spec.settle_s;
  const auto errors = [&](const std::string& name, const Vec3Series& signal) {
    m["dcm_" + name + "_rmse_m"] = horizontalErrorRms(t, signal, dcm_true, settle);
    m["dcm_" + name + "_max_m"] = horizontalErrorMax(t, signal, dcm_true, settle);
    m["dcm_" + name + "_lag_s"] = estimateLag(t, signal, dcm_true, settle, spec.max_lag_s).lag_s;
  };
  errors("est", dcm_est);
  errors("raw", dcm_raw);
  errors("lpf", dcm_lpf);
  m["dcm_est_to_lpf_rmse_ratio"] = m["dcm_est_rmse_m"] / m["dcm_lpf_rmse_m"];
  m["dcm_est_to_raw_rmse_ratio"] = m["dcm_est_rmse_m"] / m["dcm_raw_rmse_m"];
  m["dcm_lag_advantage_s"] = m["dcm_lpf_lag_s"] - m["dcm_est_lag_s"];
  m["lipm_dcm_jump_error_rel"] =
      result.simulated_jumps.empty()
          ? kNaN
          : lipmDcmJumpErrorRel(result.simulated_jumps, result.lipm_jumps);
  m["fell"] = result.sim.fell ? 1.0 : 0.0;
  m["max_recovered_impulse_ns"] = kNaN;
  result.summary.expectations = evaluateExpectations(spec.expect, m);

  // summary.json
  Summary& s = result.summary;
  s.scenario = spec.name;
  s.seed = spec.seed;
  s.model = spec.model;
  nlohmann::ordered_json& x = s.extra;
  x["description"] = spec.description;
  x["source"] = spec.source_path.string();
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
    jumps_json.push_back(
        {{"simulated_m", vec(result.simulated_jumps[i])}, {"lipm_m", vec(result.lipm_jumps[i])}});
  }
  x["lipm"] = {{"mass_kg", mass}, {"omega_per_s", omega}, {"dcm_jumps", jumps_json}};
  x["steps"] = result.sim.steps;
  x["fall_time_s"] = result.sim.fell ? number(result.sim.fall_time) : nullptr;
  x["max_com_drift_m"] = result.sim.max_com_drift;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  x["wall_time_s"] = result.wall_time_s;

  if (csv) csv->commit();
  if (!options.out_dir.empty()) writeSummaryJson(options.out_dir / "summary.json", s);
  return result;
}

std::string formatRunReport(const RunResult& result) {
  std::ostringstream out;
  const Summary& s = result.summary;
  char line[256];
  out << "scenario " << s.scenario << " (seed " << s.seed << ", model " << s.model << ")\n";
  std::snprintf(line, sizeof(line), "  %-28s %14s  %s\n", "metric", "value", "unit");
  out << line;
  for (const MetricInfo& info : metricCatalog()) {
    const auto it = s.metrics.find(info.name);
    const double v = it == s.metrics.end() ? kNaN : it->second;
    if (info.is_bool) {
      std::snprintf(line, sizeof(line), "  %-28s %14s\n", info.name.c_str(),
                    v != 0.0 ? "true" : "false");
    } else if (std::isfinite(v)) {
      std::snprintf(line, sizeof(line), "  %-28s %14.6g  %s\n", info.name.c_str(), v,
                    info.unit.c_str());
    } else {
      std::snprintf(line, sizeof(line), "  %-28s %14s  %s\n", info.name.c_str(), "-",
                    info.unit.c_str());
    }
    out << line;
  }
  if (!s.expectations.empty()) {
    out << "expectations:\n";
    for (const ExpectationResult& e : s.expectations) {
      std::snprintf(line, sizeof(line), "  %-4s %-28s %12.6g %-3s %-12.6g\n",
                    e.pass ? "ok" : "FAIL", e.metric.c_str(), e.value, toString(e.op), e.threshold);
      out << line;
    }
  }
  return out.str();
}

}  // namespace ow::scenarios
