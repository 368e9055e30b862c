// `owcomm robot check FILE`: a robot description against its model, every problem at once;
// `owcomm robot new MODEL`: a first description of a model, guessed where it can be
// (robot_new.cpp).
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "ow/estimator/input_limits.hpp"
#include "ow/models/mjcf_compat.hpp"
#include "ow/scenarios/robot_description.hpp"
#include "ow/scenarios/scenario_loader.hpp"
#include "ow/sim/world.hpp"
#include "robot_cli.hpp"
#include "scenario_cli.hpp"

namespace ow::cli {

namespace sc = ow::scenarios;
namespace fs = std::filesystem;

ow::models::MjModelPtr loadModelForRobot(const fs::path& mjcf, const std::string& where) {
  try {
    ow::sim::readSimulationModelFile(mjcf);
  } catch (const ow::InputFileError& e) {
    throw sc::ScenarioError(where + ": model: " + e.what());
  }
  std::vector<std::string> notes;
  try {
    ow::models::MjModelPtr m = ow::models::loadMjcfCompatible(mjcf, notes);
    for (const std::string& n : notes) std::cerr << "note: " << n << "\n";
    return m;
  } catch (const ow::models::MjcfLoadError& e) {
    throw sc::ScenarioError(where + ": model: MuJoCo cannot load it: " + e.what());
  }
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out.append(out.empty() ? "" : ", ").append(n);
  return out.empty() ? "(none)" : out;
}

void printFacts(const sc::RobotDescriptionFile& file, const sc::RobotFacts& f) {
  char line[256];
  std::cout << "robot " << file.spec.name << " (" << file.source_path.string() << ")\n"
            << "  model     " << file.modelPath().string() << "\n"
            << "  urdf      "
            << (file.urdf.empty() ? std::string("converted from the model")
                                  : file.urdfPath().string())
            << "\n";
  std::snprintf(line, sizeof(line), "  mass      %.6g kg, %d hinge joints\n", f.mass,
                f.hinge_count);
  std::cout << line;
  std::snprintf(line, sizeof(line),
                "  CoM       %.4f m above the soles in the nominal posture (%s); b from %.4f m\n",
                f.measured_com_height,
                file.spec.keyframe.empty() ? "qpos0" : ("keyframe " + file.spec.keyframe).c_str(),
                f.com_height);
  std::cout << line;
  std::snprintf(
      line, sizeof(line), "  gains     × %.4g (%s)\n", f.gain_scale,
      std::isnan(file.spec.gain_scale) ? "auto: m h / (74.2 kg · 0.870 m)" : "gain_scale");
  std::cout << line;
  for (int i = 0; i < 2; ++i) {
    const auto& s = f.sole_size[static_cast<std::size_t>(i)];
    std::snprintf(line, sizeof(line), "  %-5s     sole %.3f × %.3f m (geom %s on %s)\n",
                  i == 0 ? "left" : "right", s[0], s[1],
                  file.spec.feet[static_cast<std::size_t>(i)].sole_geom.c_str(),
                  file.spec.feet[static_cast<std::size_t>(i)].body.c_str());
    std::cout << line;
  }
  for (const char* g : {"ankle_pitch", "ankle_roll", "torso_pitch", "arms", "legs"}) {
    const auto it = f.groups.find(g);
    std::cout << "  " << g << ": "
              << joined(it == f.groups.end() ? std::vector<std::string>{} : it->second) << "\n";
  }
}

int checkMain(const std::string& path) {
  const sc::CompiledRobot compiled = sc::compileRobot(sc::loadRobotDescriptionFile(path));
  for (const std::string& n : compiled.notes) std::cerr << "note: " << n << "\n";
  const sc::RobotDescriptionFile& file = compiled.file;
  const mjModel* m = compiled.model.get();
  sc::RobotFacts facts;
  std::vector<sc::RobotProblem> problems = sc::checkRobotDescription(file, *m, &facts);
  if (problems.empty()) {
    try {
      const ow::RobotModel robot = sc::loadRobotSideModel(file, *m);
      problems = sc::checkRobotSideModel(file, robot);
    } catch (const sc::ScenarioError& e) {
      problems.push_back({"", "", e.what()});
    }
  }
  if (!problems.empty()) {
    for (const sc::RobotProblem& p : problems) {
      std::cerr << (p.where.empty() ? p.message : p.text()) << "\n";
    }
    std::cerr << "owcomm robot check: " << problems.size() << " problem"
              << (problems.size() == 1 ? "" : "s") << " in " << path << "\n";
    return kScenarioInputError;
  }
  printFacts(file, facts);
  std::cout << "ok: the harness can run " << file.spec.name << "\n";
  return kScenarioOk;
}

}  // namespace

void addRobotCommand(CLI::App& app) {
  CLI::App* robot = app.add_subcommand(
      "robot", "Robot descriptions (robots/*.yaml, docs/robots.md): check one, or start one.");
  robot->require_subcommand(1);

  auto file = std::make_shared<std::string>();
  CLI::App* check = robot->add_subcommand(
      "check",
      "Check a robot description against its model: every problem at once, each at its "
      "key's file:line with the nearest names; then mass, CoM height, soles, joint "
      "groups.");
  check->add_option("file", *file, "robot description YAML")->required();
  check->footer("Exit codes: 0 ok, 2 usage error, 3 the description (or its model) has problems.");
  check->callback([file]() { runCommand("robot check", [&] { return checkMain(*file); }); });

  addRobotNewCommand(*robot);
}

}  // namespace ow::cli
