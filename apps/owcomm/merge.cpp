// `owcomm merge FILE...`: joins the JSON-lines files of a sweep's shards into one, sorted by point
// index, refusing lines of different sweeps, points given twice and (unless --allow-missing)
// missing points (docs/sweeps.md).
#include <iostream>
#include <memory>

#include "ow/scenarios/run_folder.hpp"
#include "ow/scenarios/sweep_merge.hpp"
#include "scenario_cli.hpp"
#include "sweep_output.hpp"

namespace ow::cli {
namespace {

namespace sc = ow::scenarios;

struct MergeArgs {
  std::vector<std::string> files;
  std::string out;
  bool allow_missing = false;
  bool flat = false;
};

int mergeMain(const MergeArgs& a) {
  if (!a.out.empty()) sc::checkOutputFile(a.out);  // before anything is read (exit 2)
  std::vector<std::filesystem::path> files(a.files.begin(), a.files.end());
  sc::MergeResult merged;
  try {
    merged = sc::mergeSweepFiles(files, {a.allow_missing});
  } catch (const sc::MergeRefused& e) {
    std::cerr << "owcomm merge: refused: " << e.what() << "\n";
    return kExpectationFailed;
  }
  if (!merged.missing.empty()) {
    std::cerr << "owcomm merge: warning: " << merged.missing.size() << " of " << merged.n_points
              << " points missing: " << sc::formatIndexRanges(merged.missing) << "\n";
  }
  emitSweepLines(a.out, merged.lines, a.flat, "merge");
  if (!a.out.empty()) {
    std::cerr << "owcomm merge: " << merged.lines.size() << " of " << merged.n_points
              << " points of sweep " << merged.sweep_id << " from " << files.size() << " files -> "
              << a.out << "\n";
  }
  return kScenarioOk;
}

}  // namespace

void addMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Join the JSON-lines files of one sweep's shards (owcomm sweep --shard i/N --out FILE)\n"
      "into one, sorted by point index, on stdout or atomically into --out (with its\n"
      "report.html, as owcomm sweep --out). Refused (exit 1, naming the points and file:line):\n"
      "lines of different sweeps (sweep_id), a point given twice, points missing (listed;\n"
      "--allow-missing writes the others). Each file must be a regular file of at most 64 MiB,\n"
      "256 MiB together (checked before reading); an empty file is a shard without points.");
  cmd->add_option("files", args->files, "the shards' JSON-lines files")->required();
  cmd->add_option("--out,-o", args->out,
                  "merged JSON-lines file (written atomically; default stdout); its report.html "
                  "goes to the folder FILE without extension");
  cmd->add_flag("--allow-missing", args->allow_missing,
                "merge although points are missing (they are still listed on stderr)");
  cmd->add_flag("--flat", args->flat,
                "write each point's metrics as top-level keys instead of a nested \"metrics\" "
                "object");
  cmd->footer(
      "Exit codes: 0 merged, 1 merge refused (different sweeps, a duplicated point, points\n"
      "missing), 2 usage error (also an --out that cannot be written), 3 a file refused by its\n"
      "kind or size, or a malformed line (FILE:LINE: KEY: expected ..., got ...).");
  cmd->callback([args]() { runCommand("merge", [&] { return mergeMain(*args); }); });
}

}  // namespace ow::cli
