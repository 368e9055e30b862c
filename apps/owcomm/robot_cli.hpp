// The `owcomm robot` subcommands' shared pieces.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "ow/models/mjcf_compat.hpp"

namespace ow::cli {

/// The compiled MJCF at `mjcf` (size and nesting checked first); throws ScenarioError at
/// `where` ("FILE:LINE:COLUMN" of the model key) with MuJoCo's reason.
ow::models::MjModelPtr loadModelForRobot(const std::filesystem::path& mjcf,
                                         const std::string& where);

/// `owcomm robot` (check, new).
void addRobotCommand(CLI::App& app);
/// `owcomm robot new MODEL` (robot_new.cpp).
void addRobotNewCommand(CLI::App& robot);

}  // namespace ow::cli
