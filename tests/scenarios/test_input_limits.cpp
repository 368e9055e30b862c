// Scenario-side input limits: a scenario file is refused before it is read when it is not a
// regular file, is empty or is larger than kMaxScenarioFileBytes; the capturability bisection
// ends at any resolution the schema allows.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ow/scenarios/capturability.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using ow::scenarios::loadScenarioFile;
using ow::scenarios::ScenarioError;

/// what() of the ScenarioError that loading `path` throws ("" if none)
std::string loadError(const fs::path& path) {
  try {
    loadScenarioFile(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

/// A fresh folder under the temp folder, removed at the end of the test.
struct Scratch : ow::test::ScratchDir {
  Scratch() : ScratchDir("owcomm-scenario-limits") {}
};

TEST(ScenarioFileLimits, DeviceDirectoryAndEmptyFilesAreInputErrorsNamingTheFile) {
  const Scratch scratch;
  // /dev/zero never ends: it grew the process to 7.4 GB in a minute
  EXPECT_EQ(loadError("/dev/zero"),
            "/dev/zero: expected a scenario YAML file, got a character device");
  EXPECT_EQ(loadError(scratch.path()),
            scratch.path().string() + ": expected a scenario YAML file, got a directory");
  EXPECT_EQ(loadError(scratch.file("empty.yaml", "")),
            (scratch.path() / "empty.yaml").string() +
                ": expected a scenario YAML file, got an empty file (0 bytes)");
  EXPECT_NE(loadError(scratch.file("comments.yaml", "# nothing but a comment\n\n"))
                .find("comments.yaml:1:1: (document): expected a map of scenario keys, got an "
                      "empty document"),
            std::string::npos);
  EXPECT_EQ(loadError(scratch.path() / "missing.yaml"),
            (scratch.path() / "missing.yaml").string() +
                ": expected a scenario YAML file, got no such file");
  // a non-empty one is still a scenario
  EXPECT_EQ(loadError(scratch.file("idle.yaml", "name: idle\n")), "");
}

TEST(ScenarioFileLimits, TooLargeIsRefusedBySizeBeforeItIsRead) {
  const Scratch scratch;
  // 50 MB (sparse: never written, and never read): as large as the list that took 12.2 GB
  const fs::path big = scratch.file("big.yaml", "name: big\n");
  fs::resize_file(big, 50'000'000);
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = loadError(big);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
  EXPECT_EQ(msg, big.string() +
                     ": expected a scenario YAML file of at most 262144 bytes (256 KiB) (the "
                     "limit, docs/scenarios.md \"Input limits\"), got 50000000 bytes");
  // exactly at the limit it is read (and judged by its content: here a comment and padding)
  const fs::path at_limit = scratch.file("at_limit.yaml", "name: padded\n#");
  {
    std::ofstream(at_limit, std::ios::app)
        << std::string(ow::scenarios::kMaxScenarioFileBytes - 14, 'x');
  }
  ASSERT_EQ(fs::file_size(at_limit), ow::scenarios::kMaxScenarioFileBytes);
  EXPECT_EQ(loadError(at_limit), "");
}

TEST(CapturabilityBisection, EndsAtAResolutionBelowTheSpacingOfDoubles) {
  // 1e-300 N·s (the schema allows (0, 1e4]): once lo and hi are adjacent doubles their midpoint
  // is one of them and the bracket stops shrinking; the bisection must end anyway
  int calls = 0;
  const double limit = 36.6;
  const auto recovered = [&](double j) {
    if (++calls > 10000) throw std::runtime_error("bisection does not end");
    return j <= limit;
  };
  const ow::scenarios::Bracket b = ow::scenarios::bisect(0.0, 80.0, 1e-300, recovered);
  EXPECT_LE(b.lo, limit);
  EXPECT_GT(b.hi, limit);
  // at double precision: a few spacings of the doubles near the limit (7.1e-15 at 36.6), the
  // midpoints being rounded to them
  EXPECT_LE(b.hi - b.lo, 4 * 80.0 * std::ldexp(1.0, -52));
  EXPECT_LE(calls, 53);
  // an ordinary resolution needs ceil(log2(range / resolution)) trials
  calls = 0;
  const ow::scenarios::Bracket coarse = ow::scenarios::bisect(0.0, 80.0, 0.5, recovered);
  EXPECT_EQ(calls, 8);  // 80 / 2^8 = 0.3125 <= 0.5 < 80 / 2^7
  EXPECT_LE(coarse.hi - coarse.lo, 0.5);
  EXPECT_LE(coarse.lo, limit);
  EXPECT_GT(coarse.hi, limit);
}

}  // namespace
