// The run folder end to end through the owcomm binary (issue 17): a run killed with SIGKILL
// leaves the previous run whole and nothing that looks complete; a finished run leaves none of an
// earlier run's files; an output path that cannot be written is a usage error (exit 2) found
// before simulating; a scenario file whose name is not UTF-8 still gets its summary.json; and the
// peak memory of a run does not grow with its duration (the series are streamed to disk).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "captured_command.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using ow::test::readTextFile;

/// A fresh folder under the temporary folder, removed at the end.
struct Scratch : ow::test::ScratchDir {
  explicit Scratch(const std::string& name) : ScratchDir("owcomm-run-outputs-" + name) {}
};

/// Exit code (-1 if killed), stderr and peak RSS (kB) of `owcomm ARGS...`, run without a shell.
struct Result {
  int code = -1;
  std::string err;
  long max_rss_kb = 0;
};

pid_t spawn(const std::vector<std::string>& args, const fs::path& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(OWCOMM_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen(err_file.c_str(), "w", stderr);
    ::execv(OWCOMM_BINARY, argv.data());
    std::_Exit(127);
  }
  return pid;
}

Result owcomm(const fs::path& scratch, const std::vector<std::string>& args) {
  const fs::path err = scratch / "stderr.txt";
  const pid_t pid = spawn(args, err);
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readTextFile(err);
  r.max_rss_kb = usage.ru_maxrss;
  return r;
}

std::string scenario(const std::string& name) {
  return std::string(OWCOMM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

std::set<std::string> filesIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// A finished earlier run in `dir`: summary, timeseries, trajectory, polygon (and report).
void earlierRun(const fs::path& scratch, const fs::path& dir) {
  const Result r = owcomm(scratch, {"run", scenario("push_forward_small"), "--set",
                                    "duration_s=1.2", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "summary.json"));
  ASSERT_TRUE(fs::exists(dir / "trajectory.bin"));
}

TEST(RunOutputs, KilledRunLeavesThePreviousRunWholeAndNothingThatLooksComplete) {
  Scratch s("killed");
  const fs::path dir = s.path() / "run";
  earlierRun(s.path(), dir);
  const std::set<std::string> before = filesIn(dir);
  const std::string summary_before = readTextFile(dir / "summary.json");

  // a long run into the same folder, killed once it has streamed some rows
  const pid_t pid = spawn({"run", scenario("standing"), "--set", "expect={}", "--set",
                           "duration_s=300", "--out", dir.string()},
                          s.path() / "killed.stderr");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  bool streaming = false;
  while (!streaming && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const auto& e : fs::recursive_directory_iterator(s.path())) {
      if (e.path().filename() == "timeseries.csv.partial" && e.file_size() > 100000) {
        streaming = true;
      }
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(streaming) << "the run never started writing";

  // the folder is the earlier run, unchanged; whatever the killed run left is partial
  EXPECT_EQ(filesIn(dir), before);
  EXPECT_EQ(readTextFile(dir / "summary.json"), summary_before);
  for (const auto& e : fs::recursive_directory_iterator(s.path())) {
    const std::string path = e.path().string();
    if (!e.is_regular_file() || path.rfind(dir.string() + "/", 0) == 0) continue;  // the old run
    const std::string name = e.path().filename().string();
    if (name == "stderr.txt" || name == "killed.stderr") continue;
    EXPECT_TRUE(name.ends_with(".partial")) << e.path() << " looks complete";
  }

  // the next run replaces the folder and clears the dead run's leftovers
  const Result r = owcomm(s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set",
                                     "duration_s=0.6", "--no-trajectory", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(readTextFile(dir / "summary.json"), summary_before);
  std::set<std::string> left = filesIn(s.path());
  left.erase("stderr.txt");
  left.erase("killed.stderr");
  EXPECT_EQ(left, std::set<std::string>{"run"});
}

TEST(RunOutputs, FinishedRunLeavesNoFileOfAnEarlierRun) {
  Scratch s("stale");
  const fs::path dir = s.path() / "run";
  earlierRun(s.path(), dir);
  std::ofstream(dir / "video.mp4") << "an old video";
  std::ofstream(dir / "report.html") << "an old report";
  std::ofstream(dir / "footsteps.csv") << "an old walk's footsteps";  // a standing run has none
  // neither trajectory nor timeseries: only summary.json belongs to the new run
  const Result r = owcomm(
      s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set", "duration_s=0.6",
                 "--no-trajectory", "--no-timeseries", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(filesIn(dir), std::set<std::string>{"summary.json"});
  // and `owcomm render` finds no trajectory instead of rendering the old one
  EXPECT_EQ(owcomm(s.path(), {"render", dir.string()}).code, 3);
}

TEST(RunOutputs, FolderHoldingOtherFilesIsRefusedBeforeSimulating) {
  Scratch s("foreign");
  const fs::path dir = s.path() / "mine";
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "not a run's";
  const auto start = std::chrono::steady_clock::now();
  const Result r = owcomm(s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set",
                                     "duration_s=600", "--out", dir.string()});
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_LT(wall, 5.0) << "simulated before refusing";
  EXPECT_EQ(filesIn(dir), std::set<std::string>{"notes.txt"});
  EXPECT_EQ(filesIn(s.path()), (std::set<std::string>{"mine", "stderr.txt"}));
}

TEST(RunOutputs, UnwritableOutIsAUsageErrorBeforeSimulating) {
  Scratch s("unwritable");
  const fs::path file = s.path() / "a_file";
  std::ofstream(file) << "x";
  const std::vector<std::pair<std::string, std::string>> cases{
      {file.string(), "expected an output folder"},
      {"/dev/null", "expected an output folder"},
      {(file / "sub").string(), "cannot create the folder"},
  };
  for (const auto& [out, message] : cases) {
    const auto start = std::chrono::steady_clock::now();
    const Result r = owcomm(s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set",
                                       "duration_s=600", "--out", out});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.code, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << out << ": " << r.err;
    EXPECT_LT(wall, 5.0) << out << ": simulated before refusing";
  }
  if (::geteuid() != 0) {  // root writes into a read-only folder anyway
    const fs::path ro = s.path() / "read_only";
    fs::create_directories(ro);
    ::chmod(ro.c_str(), 0555);
    const Result r = owcomm(s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set",
                                       "duration_s=600", "--out", (ro / "run").string()});
    EXPECT_EQ(r.code, 2) << r.err;
    ::chmod(ro.c_str(), 0755);
  }
  // a sweep's --out file likewise
  const Result r = owcomm(s.path(), {"sweep", scenario("standing"), "--grid", "seed=1..2", "--out",
                                     (file / "points.jsonl").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(readTextFile(file), "x");
}

TEST(RunOutputs, ScenarioFileNameNotUtf8GetsItsSummary) {
  Scratch s("utf8");
  const fs::path yaml = s.path() / "caf\xe9-\xff.yaml";  // Latin-1 é and a stray byte
  // standing.yaml without its name: line, so the name is the file's (docs/scenarios.md)
  std::string text = readTextFile(scenario("standing"));
  text.erase(0, text.find('\n') + 1);
  ASSERT_EQ(text.rfind("description:", 0), 0u) << text;
  std::ofstream(yaml) << text;
  const fs::path dir = s.path() / "run";
  const Result r = owcomm(
      s.path(), {"run", yaml.string(), "--set", "duration_s=0.6", "--set", "expect={}", "--set",
                 "model=" + std::string(OWCOMM_SOURCE_DIR) + "/models/owcomm_humanoid.xml",
                 "--no-trajectory", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = readTextFile(dir / "summary.json");
  // the name, each invalid byte replaced by U+FFFD (EF BF BD)
  EXPECT_NE(summary.find("\"scenario\": \"caf\xef\xbf\xbd-\xef\xbf\xbd\""), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("caf\xef\xbf\xbd-\xef\xbf\xbd.yaml\""), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
}

TEST(RunOutputs, PeakMemoryDoesNotGrowWithDuration) {
  Scratch s("memory");
  // trajectory.bin and the metrics, without timeseries.csv and so without the report, whose
  // plot table grows up to its 20 000-row maximum (ReportOptions::max_plot_rows)
  const auto peak = [&](const std::string& duration) {
    const Result r = owcomm(s.path(), {"run", scenario("standing"), "--set", "expect={}", "--set",
                                       "duration_s=" + duration, "--no-timeseries", "--out",
                                       (s.path() / ("run" + duration)).string()});
    EXPECT_EQ(r.code, 0) << r.err;
    return r.max_rss_kb;
  };
  // held in memory, 30 s more of trajectory and series would be 30 000 · (688 + 104) B = 24 MB
  // (measured before the streaming: 20.3 MB at 5 s, 36.8 MB at 30 s; after: 14.3 and 14.2 MB).
  // The margin is absolute, 4 MB: in a fresh-clone build the peak of a run of any length from
  // 5 s to 300 s is either about 13.8-14.1 MB or 16.4-17.1 MB from run to run (not with the
  // duration; a 10 % margin failed on it), far below what holding the 30 s would add
  const long short_kb = peak("10");
  const long long_kb = peak("40");
  EXPECT_LT(long_kb, short_kb + 4096) << "10 s: " << short_kb << " kB, 40 s: " << long_kb << " kB";
}

}  // namespace
