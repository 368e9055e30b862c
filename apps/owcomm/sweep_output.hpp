// Writing a sweep's JSON lines (owcomm sweep, owcomm merge): stdout or a file written
// atomically, with the sweep's report beside it.
#pragma once

#include <string>
#include <vector>

namespace ow::cli {

/// Writes `lines` (JSON objects, one per line, metrics nested), each through
/// ow::scenarios::flattenMetrics() when `flat`, to `out` atomically or to stdout when `out` is
/// empty; then, for a file, its report (docs/report.md: capturability plot, or the points'
/// metrics) into the folder `out` without its extension (sweep.jsonl -> sweep/report.html;
/// FILE_report/ if it has none), so sweeps written side by side get one report each; a warning
/// on stderr, prefixed "owcomm COMMAND:", instead when it cannot be made (gnuplot missing …).
void emitSweepLines(const std::string& out, const std::vector<std::string>& lines, bool flat,
                    const char* command);

}  // namespace ow::cli
