// The `owcomm lipm` subcommands: the analytic LIPM references of ow::lipm (docs/lipm.md).
#pragma once

#include <CLI/CLI.hpp>

namespace ow::cli {

/// `owcomm lipm` (capture-region).
void addLipmCommand(CLI::App& app);

}  // namespace ow::cli
