// owcomm: command-line front end of the OpenWalker CoMM. Exit codes: 0 ok, 1 expectation failed
// (merge: merge refused),
// 2 usage error (an --out that cannot be written included), 3 input file error, 4 simulation
// error, 5 no video (run --render, render; each subcommand's --help says which).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "inspect.hpp"
#ifdef OWCOMM_WITH_MUJOCO
#include <mujoco/mujoco.h>
#endif
#ifdef OWCOMM_WITH_SCENARIOS
#include "lipm_cli.hpp"
#include "render_cli.hpp"
#include "robot_cli.hpp"
#include "scenario_cli.hpp"
#endif

namespace {

#ifdef OWCOMM_WITH_MUJOCO
/// MuJoCo's version number (222) as text (2.2.2).
std::string mujocoVersion(int v) {
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}
#endif

/// `owcomm --version`: the project version, the MuJoCo it was built against and runs with, and
/// where the scenario subcommands take their data from.
std::string versionText() {
  std::string text = "owcomm " OWCOMM_VERSION;
#ifdef OWCOMM_WITH_MUJOCO
  text += "\nMuJoCo " + mujocoVersion(mj_version()) + " (built against " +
          mujocoVersion(mjVERSION_HEADER) + ")";
#endif
#ifdef OWCOMM_WITH_SCENARIOS
  text += "\ndata: " + ow::cli::dataDir().string();
#endif
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "owcomm: OpenWalker Center-of-Mass module tools.\n"
      "Exit codes: 0 ok, 1 expectation failed (run, check), 2 usage error (an --out that\n"
      "cannot be written included, found before simulating), 3 input file error,\n"
      "4 simulation error (run, sweep, check), 5 no video (run --render, render: OSMesa or\n"
      "ffmpeg missing; everything else is still written). merge: 1 = merge refused."};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText);
  ow::cli::addInspectCommand(app);
#ifdef OWCOMM_WITH_SCENARIOS
  ow::cli::addRunCommand(app);
  ow::cli::addSweepCommand(app);
  ow::cli::addMergeCommand(app);
  ow::cli::addCheckCommand(app);
  ow::cli::addListCommand(app);
  ow::cli::addRenderCommand(app);
  ow::cli::addRobotCommand(app);
  ow::cli::addLipmCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand failed and has said why
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the parse error
    return code == 0 ? 0 : ow::cli::kUsageError;
  }
  return ow::cli::kOk;
}
