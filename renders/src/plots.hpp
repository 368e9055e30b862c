#pragma once
// Internal to the report: reading timeseries.csv (decimated for plotting) and the support
// polygon, writing gnuplot data files and scripts, and running gnuplot to get SVG plots.

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ow/renders/footprints.hpp"
#include "ow/renders/report.hpp"

namespace ow::renders::detail {

/// The rows of timeseries.csv kept for plotting, plus what is computed over all rows.
struct PlotTable {
  /// header names, in file order
  std::vector<std::string> columns;
  /// kept rows (row-major, columns.size() values each; NaN = "nan" in the file)
  std::vector<std::vector<double>> rows;
  /// data rows in the file
  std::size_t total_rows = 0;
  /// every `stride`-th row is kept (1 = all); see decimation in docs/report.md
  std::size_t stride = 1;
  /// intervals [start, end) (s) during which the push force was non-zero, over all rows
  std::vector<std::pair<double, double>> push_intervals;

  /// index of column `name`, or -1
  int find(const std::string& name) const;
};

/// Reads `path` (header line, then comma-separated numbers, `nan` allowed); keeps at most
/// `max_rows` rows (see docs/report.md). Throws RenderError "PATH:LINE: …" when malformed.
PlotTable readPlotTable(const std::filesystem::path& path, std::size_t max_rows);

/// Reads the support polygon (header `x,y`, then one vertex per line, in order, W, m).
/// Throws RenderError "PATH:LINE: …" when malformed or with fewer than 3 vertices.
std::vector<std::array<double, 2>> readPolygon(const std::filesystem::path& path);

/// One plot of a report page.
struct Plot {
  /// file name inside plots/ (e.g. dcm_x.svg)
  std::string file;
  /// heading and caption (HTML-escaped by the page writer)
  std::string title;
  std::string caption;
};

/// Result of drawing the run plots.
struct RunPlots {
  std::vector<Plot> plots;
  std::vector<std::string> notes;
};

/// Writes plots/plot_data.dat, plots/support_polygon.dat, plots/footsteps.dat (with
/// `footprints`), plots/plots.gp, runs gnuplot in `plots_dir` and returns the plots it drew (a
/// plot without any finite data is left out and noted). Throws RenderError when gnuplot is
/// missing or fails.
RunPlots drawRunPlots(const PlotTable& table, const std::vector<std::array<double, 2>>& polygon,
                      const std::vector<Footprint>& footprints,
                      const std::filesystem::path& plots_dir, const ReportOptions& options);

/// One direction of a capturability sweep.
struct CapturabilityRow {
  std::string label;
  /// trials: impulse magnitude (N·s), recovered
  std::vector<std::pair<double, bool>> trials;
  /// analytic LIPM limit for the push's duration and for an instantaneous impulse (N·s; NaN if
  /// unknown)
  double lipm_limit_ns;
  double lipm_impulse_limit_ns;
};

/// Writes plots/capturability.dat, plots/capturability.gp and runs gnuplot to draw
/// plots/capturability.svg (impulse vs direction, recovered/fell markers, the limits as vertical
/// bars). Throws RenderError when gnuplot is missing or fails.
Plot drawCapturabilityPlot(const std::vector<CapturabilityRow>& rows,
                           const std::filesystem::path& plots_dir, const ReportOptions& options);

/// The gnuplot program: $OWCOMM_GNUPLOT, else `gnuplot`.
std::string gnuplotProgram();

/// Runs `gnuplot SCRIPT` with `dir` as working directory, stdout and stderr into SCRIPT.log;
/// throws RenderError naming the program (and Debian package) or the script and the log's tail.
void runGnuplot(const std::filesystem::path& dir, const std::string& script);

/// Writes `text` to `path` through `path.partial` + rename; throws RenderError naming the file.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// `%.{digits}g` of a double ("NaN" for a non-finite value, as gnuplot reads it).
std::string formatDouble(double value, int digits = 9);

/// Splits one CSV line on commas into `fields`, blanks trimmed (no quoting: the run's CSVs have
/// none).
void splitFields(const std::string& line, std::vector<std::string_view>& fields);

/// Parses a number (`nan`, `inf` allowed); false if the text is not one.
bool parseNumber(std::string_view text, double& value);

/// "PATH:LINE: ", the start of an error message about that line.
std::string where(const std::filesystem::path& path, std::size_t line);

}  // namespace ow::renders::detail
