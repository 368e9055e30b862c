// Shared pieces of the scenario subcommands (run, sweep, check, list): exit codes, the data
// folder, the progress bar and the error → exit-code mapping.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>

namespace ow::cli {

/// exit codes of run, sweep and check (inspect uses 0, 2, 3 with the same meaning)
enum ScenarioExitCode : int {
  kScenarioOk = 0,          ///< ran; every expectation passed
  kExpectationFailed = 1,   ///< an expectation failed (check: a regression), named on stderr
  kScenarioUsageError = 2,  ///< bad command line
  kScenarioInputError = 3,  ///< a scenario file (or --set) is malformed or does not fit the model
  kSimulationFailed = 4,  ///< MuJoCo raised a warning (instability …); a fall is a metric, not this
};

/// The exit-code paragraph every scenario subcommand's --help ends with.
extern const char* const kExitCodeHelp;

/// The data folder (scenarios/, models/): $OWCOMM_DATA_DIR if set and not empty, otherwise
/// <folder of the executable>/OWCOMM_DATA_RELPATH (installed: <prefix>/share/owcomm; build tree:
/// build/apps/share/owcomm, links into the sources). Relative scenario model paths resolve here.
std::filesystem::path dataDir();

/// A one-line progress bar on stderr: drawn only when stderr is a terminal and the work has taken
/// longer than 2 s, redrawn at most 10 times a second, erased by finish(). Thread-safe.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  /// Sets the fraction done (0 … 1).
  void update(double fraction);
  /// Erases the bar if it was drawn.
  void finish();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool tty_ = false;
  bool drawn_ = false;
  std::mutex mutex_;
};

/// A seed given on the command line (`option` names it in the error): an integer in
/// [0, 2⁶⁴ − 1], the range of the scenario key `seed`; throws UsageError otherwise.
std::uint64_t parseSeed(const std::string& text, const char* option);

/// Runs `body`, mapping exceptions to exit codes with one line "owcomm NAME: message" on stderr:
/// ScenarioError → 3, SimulationError → 4, std::invalid_argument from a usage check → 2 (thrown
/// as UsageError), anything else → 4. Throws CLI::RuntimeError(code) when the code is not 0.
void runCommand(const char* name, const std::function<int()>& body);

void addRunCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addListCommand(CLI::App& app);

}  // namespace ow::cli
