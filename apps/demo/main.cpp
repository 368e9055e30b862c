// owcomm-demo: the CoM estimator on a synthetic LIPM push (no MuJoCo), printing its DCM error
// against the true DCM next to the DCM computed from raw kinematics.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ow/estimator/com_estimator.hpp"
#include "synthetic_lipm.hpp"

namespace {

void usage() {
  std::puts(
      "usage: owcomm-demo [--seed N] [--check] [--csv FILE]\n"
      "  Runs the CoM estimator on a synthetic 6 s LIPM with three pushes at 1 kHz (BMI088-grade\n"
      "  IMU, encoder-grade kinematics) and prints the horizontal DCM error of the estimate and\n"
      "  of the raw-kinematics DCM against the truth (RMS after 0.5 s, max, lag).\n"
      "  --check  exit 1 unless the estimate is >= 3x better than raw and lags <= 5 ms\n"
      "  --csv    write t, true, estimated and raw DCM (x, y) per tick to FILE\n"
      "exit codes: 0 ok, 1 check failed, 2 usage error");
}

/// The command line: the scenario's seed, --check and --csv.
struct Arguments {
  ow::synthetic::LipmScenario scenario;
  bool check = false;
  std::string csv;
};

/// Parses the command line; returns an exit code (after --help or a usage error) or -1 to run.
int parseArguments(int argc, char** argv, Arguments& args) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      args.scenario.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--check")) {
      args.check = true;
    } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      args.csv = argv[++i];
    } else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      usage();
      return 0;
    } else {
      std::fprintf(stderr, "owcomm-demo: unknown argument '%s'\n", argv[i]);
      usage();
      return 2;
    }
  }
  return -1;
}

/// The estimator's model for the scenario's robot and sensors.
ow::ComEstimatorModel estimatorModel(const ow::synthetic::LipmScenario& scenario) {
  ow::ComEstimatorConfig config;
  config.nominal_com_height = scenario.com_height;
  config.gravity = scenario.gravity;
  config.M_p_I = scenario.M_p_I;
  config.accel_noise_density = scenario.accel_noise_density;
  config.gyro_noise_density = scenario.gyro_noise_density;
  return ow::ComEstimatorModel(config);
}

/// The horizontal DCM per tick: true, estimated and from raw kinematics.
struct DcmTracks {
  std::vector<Eigen::Vector2d> truth, estimated, raw;
  int flagged = 0;  ///< ticks with a status flag
};

/// Runs the estimator over the samples and tracks the DCM (b = sqrt(z/g)).
DcmTracks trackDcm(const std::vector<ow::synthetic::LipmSample>& run,
                   const ow::synthetic::LipmScenario& scenario) {
  const ow::ComEstimatorModel model = estimatorModel(scenario);
  ow::ComEstimator estimator(model);
  const double b = std::sqrt(scenario.com_height / scenario.gravity);
  DcmTracks tracks;
  for (const auto& s : run) {
    const ow::UpdateStatus st = estimator.update(s.input);
    if (!st.clean()) ++tracks.flagged;
    tracks.truth.push_back((s.com + b * s.com_velocity).head<2>());
    tracks.estimated.push_back(estimator.estimate().dcm.head<2>());
    const Eigen::Vector3d raw_dcm =
        s.input.W_T_M.topRightCorner<3, 1>() + b * s.input.W_v_M.head<3>();
    tracks.raw.push_back(raw_dcm.head<2>());
  }
  return tracks;
}

/// Prints the errors of the estimate and of raw kinematics, their ratio and the flagged ticks.
void printErrors(const ow::synthetic::LipmScenario& scenario, std::size_t ticks,
                 const ow::synthetic::DcmErrorStats& est, const ow::synthetic::DcmErrorStats& rawe,
                 double ratio, int flagged) {
  std::printf("synthetic LIPM push, %zu ticks at %.0f Hz, seed %llu\n", ticks,
              1.0 / scenario.period, static_cast<unsigned long long>(scenario.seed));
  std::printf("  %-22s %10s %10s %9s\n", "DCM (horizontal)", "RMS [mm]", "max [mm]", "lag [ms]");
  std::printf("  %-22s %10.3f %10.3f %9.1f\n", "estimated (CoMM)", est.rmse * 1e3, est.max * 1e3,
              est.lag * 1e3);
  std::printf("  %-22s %10.3f %10.3f %9.1f\n", "raw kinematics", rawe.rmse * 1e3, rawe.max * 1e3,
              rawe.lag * 1e3);
  std::printf("  raw/estimated RMS ratio: %.2f (target >= 3), estimate lag %.1f ms (target <= 5)\n",
              ratio, est.lag * 1e3);
  std::printf("  ticks with a status flag: %d\n", flagged);
}

/// Writes t and the three DCM tracks per tick to `csv` (through csv.partial); false, having
/// said so, if it cannot.
bool writeCsv(const std::string& csv, const std::vector<ow::synthetic::LipmSample>& run,
              const DcmTracks& tracks) {
  const std::string tmp = csv + ".partial";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "owcomm-demo: cannot write %s\n", tmp.c_str());
    return false;
  }
  std::fprintf(f, "t,dcm_true_x,dcm_true_y,dcm_est_x,dcm_est_y,dcm_raw_x,dcm_raw_y\n");
  for (std::size_t k = 0; k < run.size(); ++k) {
    const Eigen::Vector2d& truth = tracks.truth[k];
    const Eigen::Vector2d& est = tracks.estimated[k];
    const Eigen::Vector2d& raw = tracks.raw[k];
    std::fprintf(f, "%.4f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", run[k].t, truth.x(), truth.y(), est.x(),
                 est.y(), raw.x(), raw.y());
  }
  std::fclose(f);
  std::rename(tmp.c_str(), csv.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  if (const int exit_code = parseArguments(argc, argv, args); exit_code >= 0) return exit_code;
  const ow::synthetic::LipmScenario& scenario = args.scenario;
  // the synthetic run, and the estimator over it
  const std::vector<ow::synthetic::LipmSample> run = ow::synthetic::simulate(scenario);
  const DcmTracks tracks = trackDcm(run, scenario);
  // DCM errors after the settling time: RMS, max, lag
  const std::size_t settle = static_cast<std::size_t>(0.5 / scenario.period);
  const auto est = ow::synthetic::dcmError(tracks.estimated, tracks.truth, scenario.period, settle);
  const auto rawe = ow::synthetic::dcmError(tracks.raw, tracks.truth, scenario.period, settle);
  const double ratio = rawe.rmse / est.rmse;
  printErrors(scenario, run.size(), est, rawe, ratio, tracks.flagged);
  // the tracks to --csv, then the --check verdict
  if (!args.csv.empty() && !writeCsv(args.csv, run, tracks)) return 2;
  if (args.check && !(ratio >= 3.0 && std::abs(est.lag) <= 0.005)) {
    std::fprintf(stderr, "owcomm-demo: check failed (ratio %.2f, lag %.1f ms)\n", ratio,
                 est.lag * 1e3);
    return 1;
  }
  return 0;
}
