// The harness side of the installed owcomm (tests/install): links ow::scenarios and ow::renders
// (hence ow::sim, the MuJoCo, yaml-cpp and nlohmann_json they need), runs the installed
// push_forward_small scenario shortened to 2 s with the installed data folder as its model root,
// writes its files and report, and prints the CoMM's DCM error.
// Usage: my_harness DATA_DIR OUT_DIR. Exit codes: 0 ok, 1 an error (said on stderr), 2 usage.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "ow/renders/render_error.hpp"
#include "ow/renders/report.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"

namespace {

int run(const std::filesystem::path& data, const std::filesystem::path& out) {
  const ow::scenarios::ScenarioSpec spec = ow::scenarios::loadScenarioFile(
      data / "scenarios" / "push_forward_small.yaml", {"duration_s=2.0"});
  ow::scenarios::RunOptions options;
  options.repo_root = data;  // the default model, models/owcomm_humanoid.xml, resolves here
  options.out_dir = out;
  const ow::scenarios::RunResult r = ow::scenarios::runScenario(spec, options);
  std::printf("mass %.4f\n", r.mass);
  std::printf("dcm_est_rmse_m %.6f\n", r.summary.metrics.at("dcm_est_rmse_m"));
  try {
    const ow::renders::RunReport report = ow::renders::writeRunReport(out);
    std::printf("report %s\n", report.html.c_str());
  } catch (const ow::renders::RenderError& e) {
    std::printf("report none (%s)\n", e.what());  // gnuplot missing: still linked and called
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DATA_DIR OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    return run(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "my_harness: %s\n", e.what());
    return 1;
  }
}
