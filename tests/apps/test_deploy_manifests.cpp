// The batch-engine recipes of docs/sweeps.md, validated by parsing (no Slurm or Kubernetes here):
// deploy/k8s/sweep-job.yaml is an Indexed Job whose completions are the shard count of its
// command and whose pods take their shard from $JOB_COMPLETION_INDEX; deploy/slurm/sweep.sbatch's
// --array covers exactly the shards its command uses, through $SLURM_ARRAY_TASK_ID. Each checker
// is also run on a broken copy of its manifest, so a check that cannot fail shows up here.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "captured_command.hpp"

namespace {

namespace fs = std::filesystem;

using ow::test::readTextFile;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// What is wrong with an Indexed Job manifest running owcomm sweep shards (empty: nothing).
std::vector<std::string> k8sJobProblems(const std::string& yaml) {
  std::vector<std::string> problems;
  const YAML::Node job = YAML::Load(yaml);
  if (job["apiVersion"].as<std::string>("") != "batch/v1") problems.push_back("apiVersion");
  if (job["kind"].as<std::string>("") != "Job") problems.push_back("kind");
  const YAML::Node spec = job["spec"];
  if (spec["completionMode"].as<std::string>("") != "Indexed") problems.push_back("completionMode");
  const int completions = spec["completions"].as<int>(0);
  const int parallelism = spec["parallelism"].as<int>(1);  // Kubernetes' default
  if (completions < 1) problems.push_back("completions");
  if (parallelism < 1 || parallelism > completions) problems.push_back("parallelism");
  const YAML::Node pod = spec["template"]["spec"];
  const std::string restart = pod["restartPolicy"].as<std::string>("");
  if (restart != "Never" && restart != "OnFailure") problems.push_back("restartPolicy");
  const YAML::Node containers = pod["containers"];
  if (!containers.IsSequence() || containers.size() != 1) {
    problems.push_back("containers");
    return problems;
  }
  // the command: a shell (it expands $JOB_COMPLETION_INDEX), running owcomm sweep
  std::vector<std::string> argv;
  for (const char* key : {"command", "args"}) {
    for (const YAML::Node& a : containers[0][key]) argv.push_back(a.as<std::string>());
  }
  if (argv.size() != 3 || argv[0] != "/bin/sh" || argv[1] != "-c") {
    problems.push_back("command: expected [/bin/sh, -c] and one args string");
    return problems;
  }
  const std::string& script = argv[2];
  std::smatch m;
  if (script.find("owcomm sweep ") == std::string::npos) problems.push_back("owcomm sweep");
  const std::regex shard(R"re(--shard "\$JOB_COMPLETION_INDEX/(\d+)")re");
  if (!std::regex_search(script, m, shard)) {
    problems.push_back("--shard \"$JOB_COMPLETION_INDEX/N\"");
  } else if (std::stoi(m[1]) != completions) {
    problems.push_back("--shard N != completions");
  }
  if (!std::regex_search(script, std::regex(R"re(--out "[^"]*\$JOB_COMPLETION_INDEX[^"]*")re"))) {
    problems.push_back("--out per index");
  }
  return problems;
}

/// What is wrong with a Slurm job-array script running owcomm sweep shards (empty: nothing).
std::vector<std::string> sbatchProblems(const std::string& script) {
  std::vector<std::string> problems;
  if (script.rfind("#!/bin/bash\n", 0) != 0) problems.push_back("#!/bin/bash");
  std::smatch m;
  // --array=0-(N-1), optionally throttled (%K)
  const std::regex array(R"(\n#SBATCH --array=(\d+)-(\d+)(%\d+)?\n)");
  int tasks = 0;
  if (!std::regex_search(script, m, array)) {
    problems.push_back("#SBATCH --array=A-B");
  } else {
    if (std::stoi(m[1]) != 0) problems.push_back("--array starts at 0 (shard indices)");
    tasks = std::stoi(m[2]) - std::stoi(m[1]) + 1;
    if (std::regex_search(m.suffix().str(), std::regex(R"(\n#SBATCH --array)"))) {
      problems.push_back("one --array");
    }
  }
  const std::regex shards(R"(\nSHARDS=(\d+)\b)");
  if (!std::regex_search(script, m, shards)) {
    problems.push_back("SHARDS=N");
  } else if (std::stoi(m[1]) != tasks) {
    problems.push_back("SHARDS != the --array's task count");
  }
  if (script.find("\"$OWCOMM\" sweep ") == std::string::npos) problems.push_back("owcomm sweep");
  if (script.find(R"re(--shard "$SLURM_ARRAY_TASK_ID/$SHARDS")re") == std::string::npos) {
    problems.push_back("--shard \"$SLURM_ARRAY_TASK_ID/$SHARDS\"");
  }
  if (!std::regex_search(script, std::regex(R"re(--out "[^"]*\$SLURM_ARRAY_TASK_ID[^"]*")re"))) {
    problems.push_back("--out per task");
  }
  return problems;
}

const fs::path kRoot = OWCOMM_SOURCE_DIR;

TEST(DeployManifests, KubernetesIndexedJobRunsOneShardPerCompletionIndex) {
  const std::string yaml = readTextFile(kRoot / "deploy" / "k8s" / "sweep-job.yaml");
  ASSERT_FALSE(yaml.empty());
  EXPECT_EQ(k8sJobProblems(yaml), std::vector<std::string>{});
  // the checks bite: a shard count that is not the completions', a non-indexed job, a fixed shard
  EXPECT_EQ(k8sJobProblems(replaced(yaml, "completions: 8", "completions: 7")),
            std::vector<std::string>{"--shard N != completions"});
  EXPECT_EQ(k8sJobProblems(replaced(yaml, "completionMode: Indexed", "completionMode: NonIndexed")),
            std::vector<std::string>{"completionMode"});
  EXPECT_EQ(k8sJobProblems(replaced(yaml, "$JOB_COMPLETION_INDEX/8", "0/8")),
            std::vector<std::string>{"--shard \"$JOB_COMPLETION_INDEX/N\""});
}

TEST(DeployManifests, SlurmArrayCoversExactlyTheShardsOfItsCommand) {
  const fs::path path = kRoot / "deploy" / "slurm" / "sweep.sbatch";
  const std::string script = readTextFile(path);
  ASSERT_FALSE(script.empty());
  EXPECT_EQ(sbatchProblems(script), std::vector<std::string>{});
  EXPECT_EQ(std::system(("bash -n '" + path.string() + "'").c_str()), 0) << "bash syntax";
  EXPECT_EQ(sbatchProblems(replaced(script, "--array=0-7", "--array=0-6")),
            std::vector<std::string>{"SHARDS != the --array's task count"});
  EXPECT_EQ(sbatchProblems(replaced(script, "--array=0-7", "--array=1-8")),
            std::vector<std::string>{"--array starts at 0 (shard indices)"});
  EXPECT_EQ(sbatchProblems(replaced(script, "$SLURM_ARRAY_TASK_ID/$SHARDS", "0/$SHARDS")),
            std::vector<std::string>{"--shard \"$SLURM_ARRAY_TASK_ID/$SHARDS\""});
}

}  // namespace
