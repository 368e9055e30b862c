// Hostile and mistaken inputs through the owcomm binary, each made in a scratch folder at test
// time: files that are not regular, empty or too large, trajectory headers that lie about their
// size, XML nested too deep, chains with too many links, out-of-range seeds, non-finite
// configurations, a URDF where the MJCF goes, a sweep scenario given to `run`. Each case once
// crashed, hung, grew to gigabytes or exited with the wrong code (issue 17); every command runs
// under a 3 GB address-space limit and a time limit, so a regression fails instead of taking the
// machine with it.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "captured_command.hpp"
#include "scratch_dir.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using ow::test::readTextFile;

/// A fresh folder under the temp folder, removed at the end of the test.
struct Scratch : ow::test::ScratchDir {
  Scratch() : ScratchDir("owcomm-inputs") {}
};

using Result = ow::test::CommandResult;

/// `owcomm ARGS` with at most 3 GB of address space and 60 s (timeout's exit code is 124).
Result owcomm(const Scratch& scratch, const std::string& args) {
  return ow::test::runCaptured("ulimit -v 3000000; exec timeout 60 '" +
                                   ow::test::owcommUnderTest(OWCOMM_BINARY) + "' " + args,
                               scratch.path());
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// A scenario of 0.1 s without pushes or expectations (the default model of the data folder).
constexpr const char* kTinyScenario = "name: tiny\nduration_s: 0.1\nsettle_s: 0.05\n";

// --- 1. scenario files: regular, not empty, at most 256 KiB, checked before reading ---------

TEST(OwcommInputs, RunRefusesDeviceDirectoryEmptyAndOversizedScenarioFiles) {
  const Scratch s;
  // /dev/zero grew to 7.4 GB in 63 s; a directory and an empty file ran the defaults, exit 0
  Result r = owcomm(s, "run /dev/zero");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("/dev/zero: expected a scenario YAML file, got a character device"),
            std::string::npos)
      << r.err;
  r = owcomm(s, "run " + quoted(s.path()));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("expected a scenario YAML file, got a directory"), std::string::npos)
      << r.err;
  r = owcomm(s, "run " + quoted(s.file("empty.yaml", "")));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("empty.yaml: expected a scenario YAML file, got an empty file"),
            std::string::npos)
      << r.err;
  // 50 MB with one long list under an unknown key peaked at 12.2 GB before its error
  const fs::path big = s.file("big.yaml", "name: big\nbogus: [");
  {
    std::ofstream out(big, std::ios::app);
    const std::string items(1 << 20, '1');
    for (int i = 0; i < 50; ++i) out << items << ",";
    out << "1]\n";
  }
  r = owcomm(s, "run " + quoted(big));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("big.yaml: expected a scenario YAML file of at most 262144 bytes (256 KiB)"),
            std::string::npos)
      << r.err;
}

// --- 2. trajectory.bin: the header's counts against the file's size, before allocating --------

/// A trajectory.bin header (docs/rendering.md) for nq = 1 claiming `samples`, then one record.
std::string lyingTrajectory(std::uint64_t samples) {
  std::string bin = "OWTRAJ01";
  const auto put = [&bin](const auto& v) {
    bin.append(reinterpret_cast<const char*>(&v), sizeof(v));
  };
  put(std::uint32_t{1});             // version
  put(std::uint32_t{1});             // nq
  put(std::uint32_t{1 + 1 + 59});    // record size
  put(samples);                      // sample count
  put(std::uint32_t{0});             // model path length
  bin += std::string(61 * 8, '\0');  // one record
  return bin;
}

TEST(OwcommInputs, RenderRefusesAHeaderClaimingMoreSamplesThanTheFileHolds) {
  const Scratch s;
  // 2^22 samples allocated 2.8 GB before "truncated"; 2^32 ended in std::bad_alloc, exit 4
  for (const std::uint64_t samples : {std::uint64_t{1} << 22, std::uint64_t{1} << 32}) {
    s.file("trajectory.bin", lyingTrajectory(samples));
    const Result r = owcomm(s, "render " + quoted(s.path()));
    EXPECT_EQ(r.code, 3) << samples << ": " << r.err;
    EXPECT_NE(
        r.err.find("trajectory.bin: expected an owcomm trajectory file (docs/rendering.md), " +
                   std::to_string(samples) + " samples of 488 bytes after the header, got " +
                   "488 bytes (a truncated or damaged file)"),
        std::string::npos)
        << r.err;
  }
  fs::remove(s.path() / "trajectory.bin");
  fs::create_directory(s.path() / "trajectory.bin");
  const Result r = owcomm(s, "render " + quoted(s.path()));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("expected an owcomm trajectory file, got a directory"), std::string::npos)
      << r.err;
}

// --- 4. XML nesting and link count: refused before the parsers, walked without recursion -----

/// `depth` nested elements in one line, after `head` (which ends with a newline).
std::string nested(const std::string& head, const std::string& tag, int depth,
                   const std::string& tail) {
  std::string xml = head;
  for (int i = 0; i < depth; ++i) xml += "<" + tag + ">";
  for (int i = 0; i < depth; ++i) xml += "</" + tag + ">";
  return xml + tail;
}

TEST(OwcommInputs, InspectRefusesDeeplyNestedUrdfAndMjcfWithLineAndLimit) {
  const Scratch s;
  // 50 000 levels (350 KB) overflowed the stack in TinyXML: SIGSEGV
  const fs::path urdf = s.file("deep.urdf", nested("<robot name=\"deep\">\n<link name=\"a\">\n",
                                                   "origin", 50000, "\n</link>\n</robot>\n"));
  Result r = owcomm(s, "inspect " + quoted(urdf));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("deep.urdf:3: <origin>: elements nested more than 256 deep"),
            std::string::npos)
      << r.err;
  const fs::path mjcf = s.file("deep.xml", nested("<mujoco model=\"deep\">\n<worldbody>\n", "body",
                                                  50000, "\n</worldbody>\n</mujoco>\n"));
  r = owcomm(s, "inspect " + quoted(mjcf));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("deep.xml:3: <body>: elements nested more than 256 deep"), std::string::npos)
      << r.err;
  // the same MJCF as a scenario's model
  r = owcomm(s, "run " + quoted(s.file("deep.yaml", std::string(kTinyScenario) +
                                                        "model: " + mjcf.string() + "\n")));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("deep.xml:3: <body>: elements nested more than 256 deep"), std::string::npos)
      << r.err;
}

/// A URDF chain of `links` links joined by fixed joints, compact (100 000 links in 10 MB).
std::string chainUrdf(int links) {
  std::string xml =
      "<robot name=\"chain\">\n<link name=\"l0\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" "
      "iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  for (int k = 1; k < links; ++k) xml += "<link name=\"l" + std::to_string(k) + "\"/>\n";
  for (int k = 1; k < links; ++k) {
    xml += "<joint name=\"j" + std::to_string(k) + "\" type=\"fixed\"><parent link=\"l" +
           std::to_string(k - 1) + "\"/><child link=\"l" + std::to_string(k) + "\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

TEST(OwcommInputs, InspectPrintsTheLongestChainInLinearSpaceAndRefusesLongerOnes) {
  const Scratch s;
  // 100 000 links crashed in the recursive printTree; 30 000 took 1.17 GB
  Result r = owcomm(s, "inspect " + quoted(s.file("long.urdf", chainUrdf(100000))));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("long.urdf:10002: more than 10000 <link> elements"), std::string::npos)
      << r.err;
  // 10 000 (the limit): every link printed, the indentation bounded (it grew with the depth)
  r = owcomm(s, "inspect " + quoted(s.file("limit.urdf", chainUrdf(10000))));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("links: 10000"), std::string::npos) << r.out.substr(0, 200);
  EXPECT_NE(r.out.find("[depth 9999] l9999  0.000000 kg   <- j9999 [fixed]"), std::string::npos);
  EXPECT_LT(r.out.size(), std::size_t{2} << 20);
}

// --- 5. exit codes ---------------------------------------------------------------------------

TEST(OwcommInputs, SeedOnTheCommandLineAndInTheScenarioHaveOneRange) {
  const Scratch s;
  const fs::path tiny = s.file("tiny.yaml", kTinyScenario);
  // 2^64 - 1 is a seed in both; --seed saturated at 2^63 - 1 silently
  Result r = owcomm(s, "run " + quoted(tiny) + " --json --seed 18446744073709551615");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 18446744073709551615"), std::string::npos) << r.out;
  // 2^64 is refused by both: a usage error for the option, an input error for the key
  r = owcomm(s, "run " + quoted(tiny) + " --seed 18446744073709551616");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--seed: expected an integer in [0, 18446744073709551615], got "
                       "'18446744073709551616'"),
            std::string::npos)
      << r.err;
  r = owcomm(s, "run " + quoted(tiny) + " --seed -1");
  EXPECT_EQ(r.code, 2) << r.err;
  r = owcomm(s, "run " + quoted(tiny) + " --set seed=18446744073709551616");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("seed: expected an integer in [0, 18446744073709551615]"), std::string::npos)
      << r.err;
  r = owcomm(s, "sweep " + quoted(tiny) + " --grid seed=[1] --sweep-seed 18446744073709551616");
  EXPECT_EQ(r.code, 2) << r.err;
}

// A URDF is a model now (MuJoCo's URDF importer); one that is not the robot the description
// names is an input error listing what it lacks (was 4, as if the simulation had failed); a file
// that is neither MJCF nor URDF is refused by its root element.
TEST(OwcommInputs, AUrdfOrOtherXmlThatIsNotTheDescribedRobotIsAnInputError) {
  const Scratch s;
  const fs::path urdf = s.file("robot.urdf", chainUrdf(2));
  Result r =
      owcomm(s, "run " + quoted(s.file("urdf_model.yaml", std::string(kTinyScenario) +
                                                              "model: " + urdf.string() + "\n")));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("the robot description does not fit its model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("base_body: expected a body with a free joint, got 'pelvis'"),
            std::string::npos)
      << r.err;
  const fs::path other = s.file("other.xml", "<?xml version=\"1.0\"?>\n<svg/>\n");
  r = owcomm(s, "run " + quoted(s.file("svg_model.yaml", std::string(kTinyScenario) +
                                                             "model: " + other.string() + "\n")));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("other.xml:2: expected the root element <mujoco> or <robot> of an MJCF or "
                       "URDF file, found <svg>"),
            std::string::npos)
      << r.err;
}

/// chainUrdf(2) with j1 revolute about z, limited to [lower, upper].
std::string revoluteUrdf(const std::string& lower, const std::string& upper) {
  std::string xml = chainUrdf(2);
  xml.replace(xml.find("type=\"fixed\""), 12,
              "type=\"revolute\"><axis xyz=\"0 0 1\"/><limit lower=\"" + lower + "\" upper=\"" +
                  upper + "\" effort=\"1\" velocity=\"1\"/");
  return xml;
}

TEST(OwcommInputs, InspectRefusesNonFiniteConfigurations) {
  const Scratch s;
  const fs::path urdf = s.file("robot.urdf", revoluteUrdf("-1", "1"));
  // a NaN CoM was printed with exit 0
  Result r = owcomm(s, "inspect " + quoted(urdf) + " --joint j1=nan");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("--joint: 'nan' is not finite"), std::string::npos) << r.err;
  r = owcomm(s, "inspect " + quoted(urdf) + " --base nan,0,0,1,0,0,0");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("--base: 'nan' is not finite"), std::string::npos) << r.err;
  r = owcomm(s, "inspect " + quoted(urdf) + " --base 0,0,0,inf,0,0,0");
  EXPECT_EQ(r.code, 2) << r.out;
}

TEST(OwcommInputs, InspectWarnsAboutNegativeInertiaAndInvertedLimitsByName) {
  const Scratch s;
  std::string xml = revoluteUrdf("0.5", "-0.5");
  xml.replace(xml.find("ixx=\"1\""), 7, "ixx=\"-1\"");
  const Result r = owcomm(s, "inspect " + quoted(s.file("bad.urdf", xml)));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("WARNING 1 links have an inertia no rigid body has (a negative principal "
                       "moment, or one larger than the sum of the other two): l0 (principal "
                       "moments -1, 1, 1)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("WARNING 1 joints have inverted position limits: j1 (lower 0.5 > upper "
                       "-0.5)"),
            std::string::npos)
      << r.out;
}

TEST(OwcommInputs, RunOfASweepScenarioSaysToUseSweep) {
  const Scratch s;
  // scenarios/capturability.yaml ran once at its file impulse, its sweep: block ignored
  const Result r = owcomm(s, "run '" OWCOMM_SOURCE_DIR "/scenarios/capturability.yaml'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("capturability.yaml: has a sweep: block, a bisection over many runs: use "
                       "`owcomm sweep "),
            std::string::npos)
      << r.err;
}

}  // namespace
