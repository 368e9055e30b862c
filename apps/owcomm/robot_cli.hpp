// The `owcomm robot` subcommands' shared pieces.
#pragma once

#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>

namespace ow::cli {

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

/// The compiled MJCF at `mjcf` (size and nesting checked first); throws ScenarioError at
/// `where` ("FILE:LINE:COLUMN" of the model key) with MuJoCo's reason.
ModelPtr loadModelForRobot(const std::filesystem::path& mjcf, const std::string& where);

/// `owcomm robot` (check, new).
void addRobotCommand(CLI::App& app);
/// `owcomm robot new MODEL` (robot_new.cpp).
void addRobotNewCommand(CLI::App& robot);

}  // namespace ow::cli
