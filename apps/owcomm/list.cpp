// `owcomm list [DIR]`: the scenarios of a folder (default: the data folder's scenarios/), one
// line each: name, duration, pushes, faults, expectations, sweep, description.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "inspect.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {
namespace {

namespace sc = ow::scenarios;
namespace fs = std::filesystem;

int listMain(const std::string& dir_arg) {
  const fs::path dir = dir_arg.empty() ? dataDir() / "scenarios" : fs::path(dir_arg);
  if (!fs::is_directory(dir)) throw UsageError("not a folder: " + dir.string());
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  char line[512];
  std::snprintf(line, sizeof(line), "%-30s %6s %6s %6s %6s %5s  %s\n", "scenario", "dur_s",
                "pushes", "faults", "expect", "sweep", "description");
  std::cout << line;
  for (const fs::path& f : files) {
    const sc::ScenarioSpec s = sc::loadScenarioFile(f);  // a malformed file is an error (exit 3)
    std::snprintf(line, sizeof(line), "%-30s %6.1f %6zu %6zu %6zu %5s  %s\n", s.name.c_str(),
                  s.duration_s, s.pushes.size(), s.sensors.faults.size(), s.expect.size(),
                  s.sweep ? "yes" : "no", s.description.c_str());
    std::cout << line;
  }
  return kScenarioOk;
}

}  // namespace

void addListCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "list", "List the scenarios of a folder (default: the data folder's scenarios/).");
  cmd->add_option("dir", *dir, "folder of scenario YAML files");
  cmd->footer("Exit codes: 0 ok, 2 usage error, 3 a scenario file is malformed.");
  cmd->callback([dir]() { runCommand("list", [&] { return listMain(*dir); }); });
}

}  // namespace ow::cli
