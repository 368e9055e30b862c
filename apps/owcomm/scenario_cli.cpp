// Exit codes, data folder, progress bar and error mapping of the scenario subcommands.
#include "scenario_cli.hpp"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <system_error>

#include "inspect.hpp"
#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/runner.hpp"
#include "ow/scenarios/scenario_loader.hpp"

namespace ow::cli {

const char* const kExitCodeHelp =
    "Exit codes: 0 ok (every expectation passed), 1 an expectation failed (named on stderr),\n"
    "2 usage error (an --out path that cannot be written included, found before simulating),\n"
    "3 scenario file or --set malformed, or a file refused by an input limit\n"
    "(docs/scenarios.md \"Input limits\"; nothing written), 4 simulation error (a MuJoCo\n"
    "warning; a fall is the metric 'fell', not an error).";

std::filesystem::path dataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("OWCOMM_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  // the data folder sits at a fixed place relative to the executable: installed, <prefix>/bin →
  // <prefix>/share/owcomm; in the build tree CMake mirrors that layout with links into the
  // sources (apps/owcomm/CMakeLists.txt). Nothing absolute is compiled in.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};  // no /proc: relative model paths resolve against the working folder
  return (exe.parent_path() / OWCOMM_DATA_RELPATH).lexically_normal();
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_),
      tty_(isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(double fraction) {
  if (!tty_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  // only for work longer than a couple of seconds, at most 10 redraws a second
  if (now - start_ < std::chrono::seconds(2) || now - last_draw_ < std::chrono::milliseconds(100)) {
    return;
  }
  last_draw_ = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth + 0.5);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  %.0f s", label_.c_str(), filled,
               "##############################", kWidth - filled, "", 100.0 * fraction, elapsed);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }
}

std::uint64_t parseSeed(const std::string& text, const char* option) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw UsageError(std::string(option) + ": expected an integer in [0, " +
                     std::to_string(std::numeric_limits<std::uint64_t>::max()) + "], got '" + text +
                     "'");
  }
  return seed;
}

void runCommand(const char* name, const std::function<int()>& body) {
  int code = kScenarioOk;
  try {
    code = body();
  } catch (const UsageError& e) {
    std::cerr << "owcomm " << name << ": " << e.what() << "\n";
    code = kScenarioUsageError;
  } catch (const ow::scenarios::OutputError& e) {
    std::cerr << "owcomm " << name << ": --out: " << e.what() << "\n";
    code = kScenarioUsageError;
  } catch (const ow::scenarios::ScenarioError& e) {
    std::cerr << "owcomm " << name << ": " << e.what() << "\n";
    code = kScenarioInputError;
  } catch (const ow::scenarios::SimulationError& e) {
    std::cerr << "owcomm " << name << ": " << e.what() << "\n";
    code = kSimulationFailed;
  } catch (const std::exception& e) {
    std::cerr << "owcomm " << name << ": " << e.what() << "\n";
    code = kSimulationFailed;
  }
  if (code != kScenarioOk) throw CLI::RuntimeError(code);
}

}  // namespace ow::cli
