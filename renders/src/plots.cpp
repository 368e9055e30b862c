#include "plots.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "ow/renders/render_error.hpp"

extern char** environ;

namespace ow::renders::detail {

namespace fs = std::filesystem;

void splitFields(const std::string& line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::string_view f(line.data() + start, end - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) {
      f.remove_suffix(1);
    }
    fields.push_back(f);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

bool parseNumber(std::string_view text, double& value) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string where(const fs::path& path, std::size_t line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Counts the lines of a file (a last line without newline counts).
std::size_t countLines(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::size_t lines = 0;
  char buffer[1 << 16];
  char last = '\n';
  while (in) {
    in.read(buffer, sizeof(buffer));
    const std::streamsize n = in.gcount();
    if (n <= 0) break;
    lines += static_cast<std::size_t>(std::count(buffer, buffer + n, '\n'));
    last = buffer[n - 1];
  }
  return lines + (last != '\n' ? 1 : 0);
}

std::string quoted(const std::string& text) {
  // gnuplot double-quoted string: escape backslash and quote
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Columns of plot_data.dat, in order; column k (0-based) is gnuplot column k + 1.
const std::vector<std::string>& plotDataColumns() {
  static const std::vector<std::string> columns = {
      "t",          "dcm_true_x",   "dcm_est_x",    "dcm_raw_x",  "dcm_lpf_x",  "dcm_lipm_x",
      "dcm_true_y", "dcm_est_y",    "dcm_raw_y",    "dcm_lpf_y",  "dcm_lipm_y", "dcm_err_x",
      "dcm_err_y",  "dcm_2sigma_x", "dcm_2sigma_y", "cop_true_x", "cop_true_y", "push_fx",
      "push_fy",    "push_fz",      "dcm_plan_x",   "dcm_plan_y"};
  return columns;
}

/// A series of a plot: a gnuplot `using` clause, its title and style.
struct Series {
  std::vector<std::string> needs;  ///< plot_data columns that must have a finite value
  std::string plot;                ///< `"file" using … with … title …`
};

std::string terminal(const ReportOptions& options, int height) {
  return "set terminal svg size " + std::to_string(options.plot_width) + "," +
         std::to_string(height) + " fixed noenhanced font \"sans,11\" background rgb \"white\"\n";
}

/// gnuplot lines that print the axis ranges and the plot area (SVG units) of the last plot.
std::string printAxes(const std::string& file, const std::string& panel, bool append) {
  return "set print " + quoted(file) + (append ? " append" : "") + "\nprint sprintf(\"" + panel +
         " %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\", GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, "
         "GPVAL_Y_MAX, GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX)\n"
         "set print\n";
}

/// Shaded rectangles behind the plot for the push intervals (at most 200 of them).
std::string pushShading(const PlotTable& table) {
  std::string s;
  const std::size_t n = std::min<std::size_t>(table.push_intervals.size(), 200);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& [a, b] = table.push_intervals[i];
    s += "set object " + std::to_string(i + 1) + " rect from " + formatDouble(a) + ", graph 0 to " +
         formatDouble(b) +
         ", graph 1 behind fillcolor rgb \"#ffe3bf\" fillstyle solid 1.0 "
         "noborder\n";
  }
  return s;
}

std::string unsetShading(const PlotTable& table) {
  return table.push_intervals.empty() ? std::string() : std::string("unset object\n");
}

/// Smallest and largest finite value of some series (lo > hi when there is none).
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool valid() const { return lo <= hi; }
};

Range rangeOf(std::initializer_list<const std::vector<double>*> series) {
  Range r;
  for (const std::vector<double>* s : series) {
    for (const double v : *s) {
      if (std::isfinite(v)) r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
    }
  }
  return r;
}

/// The q-quantile (0..1) of |v| over the finite values (0 when there is none).
double absQuantile(const std::vector<double>& values, double q) {
  std::vector<double> a;
  for (const double v : values) {
    if (std::isfinite(v)) a.push_back(std::abs(v));
  }
  if (a.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(a.size() - 1));
  std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(k), a.end());
  return a[k];
}

}  // namespace

int PlotTable::find(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string formatDouble(double value, int digits) {
  if (!std::isfinite(value)) return "NaN";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*g", digits, value);
  return text;
}

namespace {

/// Reads the header line into table.columns: names, `t` required, no duplicates.
void readHeader(std::istream& in, const fs::path& path, PlotTable& table) {
  std::string line;
  std::vector<std::string_view> fields;
  if (!std::getline(in, line)) throw RenderError(where(path, 1) + "expected a header line");
  splitFields(line, fields);
  for (const std::string_view f : fields) {
    if (f.empty()) throw RenderError(where(path, 1) + "expected column names, got an empty one");
    if (std::find(table.columns.begin(), table.columns.end(), f) != table.columns.end()) {
      throw RenderError(where(path, 1) + "column '" + std::string(f) + "' appears twice");
    }
    table.columns.emplace_back(f);
  }
  if (table.find("t") < 0) throw RenderError(where(path, 1) + "expected a column 't', got none");
}

/// Rows per bucket, so that at most `max_rows` (at least 2) buckets hold the file's data lines.
std::size_t decimationStride(const fs::path& path, std::size_t max_rows) {
  const std::size_t lines = countLines(path);
  const std::size_t data_lines = lines > 0 ? lines - 1 : 0;
  max_rows = std::max<std::size_t>(max_rows, 2);
  return data_lines > max_rows ? (data_lines + max_rows - 1) / max_rows : 1;
}

/// Reading the data rows of a table: the row read last, the push, the bucket being filled.
struct RowReader {
  RowReader(const fs::path& file, PlotTable& into)
      : path(file),
        table(into),
        t_col(into.find("t")),
        push_cols{into.find("push_fx"), into.find("push_fy"), into.find("push_fz")},
        row(into.columns.size()) {}

  const fs::path& path;
  PlotTable& table;
  int t_col;
  std::array<int, 3> push_cols;  ///< -1 where absent
  std::vector<std::string_view> fields;
  std::vector<double> row;  ///< the row read last
  std::size_t line_no = 1;  ///< its line
  std::size_t index = 0;    ///< its index among the data rows (after the last: their count)
  // the push: acting since push_start; previous_t is the time of the last row tracked
  bool push_on = false;
  double push_start = 0.0;
  double previous_t = kNaN;
  // the bucket's pick so far (empty once kept) and the index of the last row kept
  std::vector<double> bucket_pick;
  std::size_t bucket_pick_index = 0;
  double bucket_push = 0.0;
  std::size_t last_kept_index = 0;
};

/// Parses `line` into r.row (one number per column) and returns its time, which must be finite.
double parseRow(RowReader& r, const std::string& line) {
  const std::vector<std::string>& columns = r.table.columns;
  if (line.empty() || line == "\r") {
    throw RenderError(where(r.path, r.line_no) + "expected " + std::to_string(columns.size()) +
                      " comma-separated numbers, got an empty line");
  }
  splitFields(line, r.fields);
  if (r.fields.size() != columns.size()) {
    throw RenderError(where(r.path, r.line_no) + "expected " + std::to_string(columns.size()) +
                      " fields, got " + std::to_string(r.fields.size()));
  }
  for (std::size_t c = 0; c < r.fields.size(); ++c) {
    if (!parseNumber(r.fields[c], r.row[c])) {
      throw RenderError(where(r.path, r.line_no) + "column '" + columns[c] +
                        "': expected a number, got '" + std::string(r.fields[c]) + "'");
    }
  }
  const double t = r.row[static_cast<std::size_t>(r.t_col)];
  if (!std::isfinite(t)) {
    throw RenderError(where(r.path, r.line_no) + "column 't': expected a finite time, got '" +
                      std::string(r.fields[static_cast<std::size_t>(r.t_col)]) + "'");
  }
  return t;
}

/// |push force|² of the row read last (the finite components of those present).
double pushSquared(const RowReader& r) {
  double push = 0.0;
  for (const int c : r.push_cols) {
    if (c >= 0 && std::isfinite(r.row[static_cast<std::size_t>(c)])) {
      push += r.row[static_cast<std::size_t>(c)] * r.row[static_cast<std::size_t>(c)];
    }
  }
  return push;
}

/// Opens a push interval where the force becomes non-zero, closes it where it becomes zero.
void trackPush(RowReader& r, double push, double t) {
  if (push > 0.0 && !r.push_on) {
    r.push_on = true;
    r.push_start = t;
  } else if (push == 0.0 && r.push_on) {
    r.push_on = false;
    r.table.push_intervals.emplace_back(r.push_start, t);
  }
  r.previous_t = t;
}

/// Picks the row for its bucket (the strongest push's row if the push acts in the bucket, else
/// its first row) and keeps the pick when the bucket is full.
void keepRow(RowReader& r, double push) {
  const std::size_t in_bucket = r.index % r.table.stride;
  if (in_bucket == 0 || push > r.bucket_push) {
    r.bucket_pick = r.row;
    r.bucket_pick_index = r.index;
    r.bucket_push = push;
  }
  if (in_bucket == r.table.stride - 1) {
    r.table.rows.push_back(r.bucket_pick);
    r.last_kept_index = r.bucket_pick_index;
    r.bucket_pick.clear();
  }
}

/// After the last row: keeps the pick of a part-filled bucket and the last row, which closes the
/// time axis, and closes a push still acting.
void finishRows(RowReader& r) {
  if (r.index == 0) {
    throw RenderError(where(r.path, 2) + "expected at least one data row, got none");
  }
  if (!r.bucket_pick.empty()) {
    r.table.rows.push_back(r.bucket_pick);
    r.last_kept_index = r.bucket_pick_index;
  }
  if (r.last_kept_index != r.index - 1) r.table.rows.push_back(r.row);
  if (r.push_on) r.table.push_intervals.emplace_back(r.push_start, r.previous_t);
  r.table.total_rows = r.index;
}

}  // namespace

PlotTable readPlotTable(const fs::path& path, std::size_t max_rows) {
  std::ifstream in(path);
  if (!in) {
    throw RenderError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  }
  PlotTable table;
  // header: names, `t` required, no duplicates
  readHeader(in, path, table);
  // stride: at most max_rows buckets of `stride` rows
  table.stride = decimationStride(path, max_rows);
  // each row: parsed, its push tracked, one row kept per bucket; then the last row
  RowReader reader(path, table);
  std::string line;
  while (std::getline(in, line)) {
    ++reader.line_no;
    const double t = parseRow(reader, line);
    const double push = pushSquared(reader);
    trackPush(reader, push, t);
    keepRow(reader, push);
    ++reader.index;
  }
  finishRows(reader);
  return table;
}

std::vector<std::array<double, 2>> readPolygon(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw RenderError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  std::string line;
  std::vector<std::string_view> fields;
  if (!std::getline(in, line)) throw RenderError(where(path, 1) + "expected the header x,y");
  splitFields(line, fields);
  if (fields.size() != 2 || fields[0] != "x" || fields[1] != "y") {
    throw RenderError(where(path, 1) + "expected the header x,y, got '" + line + "'");
  }
  std::vector<std::array<double, 2>> vertices;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    splitFields(line, fields);
    std::array<double, 2> v{};
    if (fields.size() != 2 || !parseNumber(fields[0], v[0]) || !parseNumber(fields[1], v[1]) ||
        !std::isfinite(v[0]) || !std::isfinite(v[1])) {
      throw RenderError(where(path, line_no) + "expected two finite numbers x,y, got '" + line +
                        "'");
    }
    vertices.push_back(v);
  }
  if (vertices.size() < 3) {
    throw RenderError(path.string() + ": expected at least 3 vertices, got " +
                      std::to_string(vertices.size()));
  }
  return vertices;
}

namespace {

/// Index of column `name` of plot_data.dat (one of plotDataColumns()).
std::size_t columnIndex(const std::string& name) {
  const std::vector<std::string>& names = plotDataColumns();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

/// `"plot_data.dat" using X:Y` of columns `x` and `y`.
std::string usingColumns(const std::string& x, const std::string& y) {
  return "\"plot_data.dat\" using " + std::to_string(columnIndex(x) + 1) + ":" +
         std::to_string(columnIndex(y) + 1);
}

/// plot_data.dat's columns over the kept rows: what the plots show, and which have data.
struct PlotData {
  std::vector<bool> finite = std::vector<bool>(plotDataColumns().size(), false);
  std::vector<std::vector<double>> plotted =
      std::vector<std::vector<double>>(plotDataColumns().size());

  /// true if column `name` has a finite value
  bool has(const std::string& name) const { return finite[columnIndex(name)]; }
  const std::vector<double>& valuesOf(const std::string& name) const {
    return plotted[columnIndex(name)];
  }
};

/// Where the plot_data columns come from in the table (-1: absent), and the columns the error
/// and its band are computed from.
struct PlotSources {
  explicit PlotSources(const PlotTable& table)
      : est_x(table.find("dcm_est_x")),
        true_x(table.find("dcm_true_x")),
        est_y(table.find("dcm_est_y")),
        true_y(table.find("dcm_true_y")),
        var_x(table.find("dcm_est_var_x")),
        var_y(table.find("dcm_est_var_y")) {
    for (const std::string& n : plotDataColumns()) source.push_back(table.find(n));
  }
  std::vector<int> source;
  int est_x, true_x, est_y, true_y, var_x, var_y;
};

/// The plot_data values of one table row: the plotted columns, est − true per axis and
/// 2σ = 2·sqrt(var) (m).
void plotRow(const PlotSources& s, const std::vector<double>& row, std::vector<double>& values) {
  const auto col = [&](int c) { return c < 0 ? kNaN : row[static_cast<std::size_t>(c)]; };
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = col(s.source[k]);
  values[11] = col(s.est_x) - col(s.true_x);
  values[12] = col(s.est_y) - col(s.true_y);
  values[13] = 2.0 * std::sqrt(col(s.var_x));
  values[14] = 2.0 * std::sqrt(col(s.var_y));
}

/// Writes plots/plot_data.dat (the kept rows, one line each) and returns what it holds.
PlotData writePlotData(const PlotTable& table, const fs::path& plots_dir) {
  const std::vector<std::string>& names = plotDataColumns();
  const PlotSources sources(table);
  PlotData plot_data;
  std::string data = "#";
  for (const std::string& n : names) data += " " + n;
  data += "\n";
  std::vector<double> values(names.size());
  for (const std::vector<double>& row : table.rows) {
    plotRow(sources, row, values);
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (std::isfinite(values[k])) plot_data.finite[k] = true;
      plot_data.plotted[k].push_back(values[k]);
      if (k > 0) data += ' ';
      data += formatDouble(values[k]);
    }
    data += "\n";
  }
  writeFileAtomically(plots_dir / "plot_data.dat", data);
  return plot_data;
}

/// The run plots being drawn: what they show, the gnuplot script so far, the plots and notes.
struct RunPlotScript {
  const PlotTable& table;
  const PlotData& data;
  const ReportOptions& options;
  RunPlots& out;
  std::string script;
};

const char* const kRunScriptHead =
    "# plots of the run report (docs/report.md); run: gnuplot plots.gp\n"
    "set encoding utf8\nset grid lc rgb \"#dddddd\"\nset key outside right top\n";
const char* const kTimeLabel = "set xlabel \"t (s)\"\n";

/// Builds one plot command from the series whose columns have data (false if none has); notes
/// the rest.
bool plotCommand(RunPlotScript& s, const std::string& file, const std::vector<Series>& series,
                 std::string& command) {
  std::vector<std::string> parts;
  for (const Series& one : series) {
    bool ok = true;
    for (const std::string& n : one.needs) {
      if (!s.data.has(n)) {
        ok = false;
        s.out.notes.push_back(file + ": no " + n +
                              " data (column absent or all nan), series left out");
        break;
      }
    }
    if (ok) parts.push_back(one.plot);
  }
  if (parts.empty()) return false;
  command = "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) command += (i ? ", \\\n     " : "") + parts[i];
  command += "\n";
  return true;
}

/// The DCM series of axis `a`, drawn bottom to top: raw (noisiest) first, the estimate over the
/// truth last.
std::vector<Series> dcmSeries(const std::string& a) {
  return {
      {{"dcm_raw_" + a},
       usingColumns("t", "dcm_raw_" + a) +
           " with lines lw 1 lc rgb \"#8c8c8c\" title \"raw kinematic\""},
      {{"dcm_lpf_" + a},
       usingColumns("t", "dcm_lpf_" + a) +
           " with lines lw 1.5 lc rgb \"#ff7f0e\" title \"low-pass baseline\""},
      {{"dcm_lipm_" + a},
       usingColumns("t", "dcm_lipm_" + a) +
           " with lines lw 1.5 dt 2 lc rgb \"#c000c0\" title \"LIPM\""},
      {{"dcm_true_" + a},
       usingColumns("t", "dcm_true_" + a) + " with lines lw 2.5 lc rgb \"#d62728\" title \"true\""},
      {{"dcm_est_" + a},
       usingColumns("t", "dcm_est_" + a) +
           " with lines lw 1.5 lc rgb \"#1f77b4\" title \"estimated\""},
  };
}

/// The walking controller's reference DCM of axis `a` (a run that walks or steps).
Series planSeries(const std::string& a) {
  return {{"dcm_plan_" + a},
          usingColumns("t", "dcm_plan_" + a) +
              " with lines lw 1.5 dt 3 lc rgb \"#000000\" title \"planned (walking reference)\""};
}

/// The y range of the DCM plot of axis `a`. The raw kinematic DCM (differentiated encoders) can
/// be far noisier than the rest: the range then follows the other series and the raw curve is
/// clipped, which `clipped` says and a note records.
std::string dcmYRange(RunPlotScript& s, const std::string& file, const std::string& a,
                      std::string& clipped) {
  const PlotData& d = s.data;
  const Range others = rangeOf({&d.valuesOf("dcm_true_" + a), &d.valuesOf("dcm_est_" + a),
                                &d.valuesOf("dcm_lpf_" + a), &d.valuesOf("dcm_lipm_" + a)});
  const Range raw = rangeOf({&d.valuesOf("dcm_raw_" + a)});
  if (!others.valid() || !raw.valid()) return "set autoscale y\n";
  const double margin = std::max(0.1 * (others.hi - others.lo), 0.005);
  const double lo = others.lo - margin, hi = others.hi + margin;
  if (raw.lo >= lo && raw.hi <= hi) return "set autoscale y\n";
  clipped = " The raw kinematic DCM spans [" + formatDouble(raw.lo, 3) + ", " +
            formatDouble(raw.hi, 3) +
            "] m and is clipped to the range of the other series (±10 %, at least 5 mm).";
  s.out.notes.push_back(file + ": raw kinematic DCM clipped (spans [" + formatDouble(raw.lo, 3) +
                        ", " + formatDouble(raw.hi, 3) + "] m)");
  return "set yrange [" + formatDouble(lo) + ":" + formatDouble(hi) + "]\n";
}

/// The DCM of one axis: true, estimated, raw, low-pass, LIPM.
void addDcmPlot(RunPlotScript& s, char axis) {
  const std::string a(1, axis);
  const std::string file = "dcm_" + a + ".svg";
  std::vector<Series> series = dcmSeries(a);
  if (s.data.has("dcm_plan_" + a)) series.insert(series.begin() + 3, planSeries(a));
  std::string command;
  if (!plotCommand(s, file, series, command)) {
    s.out.notes.push_back(file + ": no DCM " + a + " data at all, plot left out");
    return;
  }
  std::string clipped;
  const std::string yrange = dcmYRange(s, file, a, clipped);
  s.script += "\n# DCM " + a + "\n" + terminal(s.options, s.options.plot_height) + "set output " +
              quoted(file) + "\n" + kTimeLabel + "set ylabel \"DCM " + a + " (m)\"\n" + yrange +
              pushShading(s.table) + command + "unset output\n" + unsetShading(s.table) +
              "set autoscale y\n" + printAxes("dcm_" + a + ".axes", "panel", false);
  s.out.plots.push_back({file, "DCM " + a,
                         "Divergent component of motion, " + a +
                             " (world frame W, m): raw kinematic (bottom), low-pass baseline, "
                             "analytic LIPM reference, " +
                             (s.data.has("dcm_plan_" + a)
                                  ? std::string("the walking controller's planned DCM (dotted), ")
                                  : std::string()) +
                             "true and estimated (CoMM, top); pushes shaded." + clipped});
}

/// The ±2σ band of the estimate's covariance and the error est − true, of axis `axis`.
std::vector<Series> dcmErrorSeries(char axis) {
  const std::string a(1, axis);
  const std::string band = std::to_string(14 + (axis == 'y' ? 1 : 0));
  return {
      {{"dcm_2sigma_" + a},
       "\"plot_data.dat\" using 1:(-$" + band + "):(+$" + band +
           ") with filledcurves fillcolor rgb \"#1f77b4\" fillstyle transparent solid 0.2 "
           "noborder title \"±2σ\""},
      {{"dcm_err_" + a},
       usingColumns("t", "dcm_err_" + a) +
           " with lines lw 1.2 lc rgb \"#1f77b4\" title \"est − true\""},
  };
}

/// The y range of the error panel of axis `a`. A start-up transient (large initial covariance)
/// would flatten the rest: the range is 1.5 x the 99.5th percentile of |error| and 2σ, and
/// whatever exceeds it is clipped, which `clipped` says and a note records.
std::string dcmErrorYRange(RunPlotScript& s, const std::string& file, const std::string& a,
                           std::string& clipped) {
  const std::vector<double>& err = s.data.valuesOf("dcm_err_" + a);
  const std::vector<double>& two_sigma = s.data.valuesOf("dcm_2sigma_" + a);
  const double limit = 1.5 * std::max(absQuantile(err, 0.995), absQuantile(two_sigma, 0.995));
  const double largest = std::max(absQuantile(err, 1.0), absQuantile(two_sigma, 1.0));
  if (!(limit > 0.0 && largest > limit)) return "set autoscale y\n";
  clipped += std::string(clipped.empty() ? "" : " ") + a + ": clipped to ±" +
             formatDouble(limit * 1e3, 3) +
             " mm (largest |error| or 2σ: " + formatDouble(largest * 1e3, 3) + " mm).";
  s.out.notes.push_back(file + ": " + a + " clipped to ±" + formatDouble(limit * 1e3, 3) +
                        " mm (largest |error| or 2σ " + formatDouble(largest * 1e3, 3) + " mm)");
  return "set yrange [" + formatDouble(-limit) + ":" + formatDouble(limit) + "]\n";
}

/// Appends the error panel of `axis` to `panels`; false if it has no data (the panel is then
/// kept, so the layout stays, and says why it is empty).
bool addDcmErrorPanel(RunPlotScript& s, const std::string& file, char axis, std::string& panels,
                      std::string& clipped) {
  const std::string a(1, axis);
  std::string command;
  if (!plotCommand(s, file, dcmErrorSeries(axis), command)) {
    panels += "set title \"" + a + ": no data\"\nplot [0:1][-1:1] 2 notitle\nunset title\n" +
              printAxes("dcm_error.axes", "empty_" + a, true);
    return false;
  }
  const std::string yrange = dcmErrorYRange(s, file, a, clipped);
  panels += "set ylabel \"DCM error " + a + " (m)\"\n" + yrange + command + "set autoscale y\n" +
            printAxes("dcm_error.axes", "panel_" + a, true);
  return true;
}

/// The estimation error est − true, x above y, with the ±2σ band of the estimate's covariance.
void addDcmErrorPlot(RunPlotScript& s) {
  const std::string file = "dcm_error.svg";
  std::string panels;
  std::string clipped;
  bool any = false;
  for (const char axis : {'x', 'y'}) any = addDcmErrorPanel(s, file, axis, panels, clipped) || any;
  if (!any) {
    s.out.notes.push_back(file + ": no estimation error data, plot left out");
    return;
  }
  s.script += "\n# DCM estimation error\n" + terminal(s.options, 2 * s.options.plot_height - 60) +
              "set output " + quoted(file) + "\nset print \"dcm_error.axes\"\nset print\n" +
              "set multiplot layout 2,1\n" + kTimeLabel + pushShading(s.table) + panels +
              "unset multiplot\nunset output\n" + unsetShading(s.table);
  s.out.plots.push_back(
      {file, "DCM estimation error",
       "Estimated minus true DCM, x (top) and y (bottom) (W, m), with the ±2σ band from the "
       "diagonal of the estimate's covariance (dcm_est_var); about 95 % of the error should "
       "lie inside the band if the covariance is consistent. The y range is 1.5 x the 99.5th "
       "percentile of |error| and 2σ." +
           (clipped.empty() ? std::string() : " " + clipped)});
}

/// The CoP plot's series: the support polygon (written to plots/support_polygon.dat, closed) if
/// there is one, the true CoP and the true DCM's ground track.
std::vector<Series> copSeries(const std::vector<std::array<double, 2>>& polygon,
                              const fs::path& plots_dir) {
  std::vector<Series> series;
  if (!polygon.empty()) {
    std::string poly = "# x y (W, m), closed\n";
    for (const auto& v : polygon) poly += formatDouble(v[0]) + " " + formatDouble(v[1]) + "\n";
    poly += formatDouble(polygon.front()[0]) + " " + formatDouble(polygon.front()[1]) + "\n";
    writeFileAtomically(plots_dir / "support_polygon.dat", poly);
    series.push_back({{},
                      "\"support_polygon.dat\" using 1:2 with lines lw 2 lc rgb \"#00a0c0\" "
                      "title \"support polygon\""});
  }
  series.push_back({{"cop_true_x", "cop_true_y"},
                    usingColumns("cop_true_x", "cop_true_y") +
                        " with points pt 7 ps 0.25 lc rgb \"#2ca02c\" title \"CoP (true)\""});
  series.push_back({{"dcm_true_x", "dcm_true_y"},
                    usingColumns("dcm_true_x", "dcm_true_y") +
                        " with lines lw 1 dt 2 lc rgb \"#d62728\" title \"DCM (true)\""});
  return series;
}

/// The CoP trace in the support polygon, with the true DCM's ground track.
void addCopPlot(RunPlotScript& s, const std::vector<std::array<double, 2>>& polygon,
                const fs::path& plots_dir) {
  const std::string file = "cop.svg";
  const std::vector<Series> series = copSeries(polygon, plots_dir);
  std::string command;
  const bool has_cop = s.data.has("cop_true_x") && s.data.has("cop_true_y");
  if (!has_cop || !plotCommand(s, file, series, command)) {
    s.out.notes.push_back(file + ": no CoP data (cop_true_x/y absent or all nan), plot left out");
    return;
  }
  s.script += "\n# CoP and support polygon\n" + terminal(s.options, s.options.plot_height + 120) +
              "set output " + quoted(file) +
              "\nset size ratio -1\nset xlabel \"x (m)\"\nset ylabel \"y (m)\"\n" + command +
              "unset output\nset size noratio\nset size 1,1\n" +
              printAxes("cop.axes", "panel", false);
  s.out.plots.push_back(
      {file, "Centre of pressure",
       "True centre of pressure in the ground plane, one dot per plotted sample (W, m, equal "
       "axis scales)" +
           std::string(polygon.empty() ? " (no support_polygon.csv: polygon not drawn)"
                                       : " inside the stand-posture support polygon") +
           ", with the true DCM's ground track dashed."});
  if (polygon.empty()) s.out.notes.push_back("cop.svg: no support_polygon.csv, polygon not drawn");
}

/// Appends the closed outline of a sole rectangle to a gnuplot data block.
void appendOutline(std::string& block, const std::array<double, 2>& centre, double yaw,
                   const Footprint& f) {
  const auto corners = footprintCorners(centre, yaw, f.half_length, f.half_width);
  for (std::size_t k = 0; k <= corners.size(); ++k) {
    const auto& c = corners[k % corners.size()];
    block += formatDouble(c[0]) + " " + formatDouble(c[1]) + "\n";
  }
  block += "\n";
}

/// plots/footsteps.dat: three blocks (gnuplot `index`): the planned footsteps (walk and recovery
/// rows), the soles where the left foot stood and landed, the right's.
void writeFootstepData(const std::vector<Footprint>& footprints, const fs::path& plots_dir) {
  std::array<std::string, 3> blocks;
  for (const Footprint& f : footprints) {
    if (f.kind != "stance") appendOutline(blocks[0], f.plan, f.plan_yaw, f);
    if (f.landed) appendOutline(blocks[f.left ? 1 : 2], f.actual, f.actual_yaw, f);
  }
  std::string text = "# sole outlines x y (W, m): planned; left landed; right landed\n";
  for (std::string& b : blocks) text += (b.empty() ? std::string("NaN NaN\n") : b) + "\n\n";
  writeFileAtomically(plots_dir / "footsteps.dat", text);
}

/// A height (px) for the top view of `footprints` at `width` px with equal axis scales: the
/// soles' extent in y over that in x (a walk forward is long and narrow), plus the key below.
int footstepPlotHeight(const std::vector<Footprint>& footprints, int width) {
  Range x, y;
  for (const Footprint& f : footprints) {
    for (const auto& c : footprintCorners(f.plan, f.plan_yaw, f.half_length, f.half_width)) {
      x.lo = std::min(x.lo, c[0]), x.hi = std::max(x.hi, c[0]);
      y.lo = std::min(y.lo, c[1]), y.hi = std::max(y.hi, c[1]);
    }
  }
  const double aspect = (y.hi - y.lo + 0.2) / std::max(x.hi - x.lo + 0.2, 0.1);
  return std::clamp(static_cast<int>(0.8 * width * aspect) + 200, 320, 2 * width);
}

/// The footsteps (planned dashed, landed solid) under the planned, true and estimated DCM paths.
void addFootstepPlot(RunPlotScript& s, const std::vector<Footprint>& footprints,
                     const fs::path& plots_dir) {
  if (footprints.empty()) return;  // a run that did not step
  const std::string file = "footsteps.svg";
  writeFootstepData(footprints, plots_dir);
  const std::vector<Series> series = {
      {{},
       "\"footsteps.dat\" index 0 using 1:2 with lines lw 1.5 dt 2 lc rgb \"#7f7f7f\" title "
       "\"planned footsteps\""},
      {{},
       "\"footsteps.dat\" index 1 using 1:2 with lines lw 2 lc rgb \"#2ca02c\" title \"left "
       "sole, landed\""},
      {{},
       "\"footsteps.dat\" index 2 using 1:2 with lines lw 2 lc rgb \"#9467bd\" title \"right "
       "sole, landed\""},
      {{"dcm_plan_x", "dcm_plan_y"},
       usingColumns("dcm_plan_x", "dcm_plan_y") +
           " with lines lw 1.5 dt 3 lc rgb \"#000000\" title \"DCM planned\""},
      {{"dcm_true_x", "dcm_true_y"},
       usingColumns("dcm_true_x", "dcm_true_y") +
           " with lines lw 2 lc rgb \"#d62728\" title \"DCM true\""},
      {{"dcm_est_x", "dcm_est_y"},
       usingColumns("dcm_est_x", "dcm_est_y") +
           " with lines lw 1.2 lc rgb \"#1f77b4\" title \"DCM estimated\""}};
  std::string command;
  plotCommand(s, file, series, command);  // the footsteps always have data
  s.script += "\n# footsteps and DCM paths\n" +
              terminal(s.options, footstepPlotHeight(footprints, s.options.plot_width)) +
              "set output " + quoted(file) +
              "\nset key outside bottom center horizontal\nset size ratio -1\n"
              "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\n" +
              command +
              "unset output\nset size noratio\nset size 1,1\nset key outside right top\n" +
              printAxes("footsteps.axes", "panel", false);
  s.out.plots.push_back(
      {file, "Footsteps and DCM paths",
       "Top view (W, m, equal axis scales): the soles as planned (dashed grey: the walk's "
       "footsteps, or a recovery step's landing as last chosen) and where they stood and landed "
       "(solid: left green, right purple; true sole poses, footsteps.csv), under the walking "
       "controller's planned DCM (dotted black), the true DCM (red) and the estimate (blue). "
       "In W the estimate carries the leg odometry's drift."});
}

/// The push force, per axis.
void addPushPlot(RunPlotScript& s) {
  const std::string file = "push.svg";
  const std::vector<Series> series = {
      {{"push_fx"},
       usingColumns("t", "push_fx") + " with lines lw 1.5 lc rgb \"#d62728\" title \"Fx\""},
      {{"push_fy"},
       usingColumns("t", "push_fy") + " with lines lw 1.5 lc rgb \"#2ca02c\" title \"Fy\""},
      {{"push_fz"},
       usingColumns("t", "push_fz") + " with lines lw 1.5 lc rgb \"#1f77b4\" title \"Fz\""},
  };
  std::string command;
  if (!plotCommand(s, file, series, command)) {
    s.out.notes.push_back(file + ": no push force data, plot left out");
    return;
  }
  s.script += "\n# push force\n" + terminal(s.options, s.options.plot_height - 80) + "set output " +
              quoted(file) + "\n" + kTimeLabel + "set ylabel \"push force (N)\"\n" +
              pushShading(s.table) + command + "unset output\n" + unsetShading(s.table) +
              printAxes("push.axes", "panel", false);
  s.out.plots.push_back(
      {file, "Push force", "Total external push force in W (N), per axis; pushes shaded."});
}

/// Writes plots.gp, runs gnuplot on it and checks that it wrote every plot.
void runPlotScript(const fs::path& plots_dir, const std::string& script,
                   const std::vector<Plot>& plots) {
  writeFileAtomically(plots_dir / "plots.gp", script);
  runGnuplot(plots_dir, "plots.gp");
  for (const Plot& p : plots) {
    std::error_code ec;
    if (fs::file_size(plots_dir / p.file, ec) == 0 || ec) {
      throw RenderError((plots_dir / p.file).string() + ": gnuplot wrote no plot (see " +
                        (plots_dir / "plots.gp.log").string() + ")");
    }
  }
}

}  // namespace

RunPlots drawRunPlots(const PlotTable& table, const std::vector<std::array<double, 2>>& polygon,
                      const std::vector<Footprint>& footprints, const fs::path& plots_dir,
                      const ReportOptions& options) {
  RunPlots out;
  // plot_data.dat: the kept rows of the plotted columns, plus the error and its 2σ band
  const PlotData data = writePlotData(table, plots_dir);
  RunPlotScript s{table, data, options, out, kRunScriptHead};
  // DCM per axis: raw, low-pass, LIPM, true and estimated
  addDcmPlot(s, 'x');
  addDcmPlot(s, 'y');
  // estimation error est − true per axis with the ±2σ band of the estimate's covariance
  addDcmErrorPlot(s);
  // CoP trace with the support polygon and the true DCM's ground track
  addCopPlot(s, polygon, plots_dir);
  // a run that stepped: the footsteps under the planned, true and estimated DCM paths
  addFootstepPlot(s, footprints, plots_dir);
  // push force per axis
  addPushPlot(s);
  // plots.gp: written, run by gnuplot, each plot it should draw checked
  runPlotScript(plots_dir, s.script, out.plots);
  return out;
}

namespace {

/// What the capturability data files hold, and the directions' labels.
struct CapturabilityData {
  bool any_recovered = false, any_fell = false, any_limit = false, any_impulse_limit = false;
  std::string ytics;  ///< gnuplot tics: each direction's label at its row index
};

/// Writes plots/capturability.dat (trials: row index, impulse, recovered (1) / fell (0)) and
/// plots/capturability_limits.dat (row index, the two limits).
CapturabilityData writeCapturabilityData(const std::vector<CapturabilityRow>& rows,
                                         const fs::path& plots_dir) {
  std::string trials = "# direction_index impulse_ns recovered\n";
  std::string limits = "# direction_index lipm_limit_ns lipm_impulse_limit_ns\n";
  CapturabilityData d;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CapturabilityRow& r = rows[i];
    for (const auto& [j, ok] : r.trials) {
      trials += std::to_string(i) + " " + formatDouble(j) + " " + (ok ? "1" : "0") + "\n";
      if (std::isfinite(j)) (ok ? d.any_recovered : d.any_fell) = true;
    }
    limits += std::to_string(i) + " " + formatDouble(r.lipm_limit_ns) + " " +
              formatDouble(r.lipm_impulse_limit_ns) + "\n";
    d.any_limit = d.any_limit || std::isfinite(r.lipm_limit_ns);
    d.any_impulse_limit = d.any_impulse_limit || std::isfinite(r.lipm_impulse_limit_ns);
    d.ytics += (i ? ", " : "") + quoted(r.label) + " " + std::to_string(i);
  }
  writeFileAtomically(plots_dir / "capturability.dat", trials);
  writeFileAtomically(plots_dir / "capturability_limits.dat", limits);
  return d;
}

/// The plot's series, those with data: recovered, fell, the two limits. Throws if none has.
std::vector<std::string> capturabilitySeries(const CapturabilityData& d) {
  std::vector<std::string> parts;
  if (d.any_recovered) {
    parts.push_back(
        "\"capturability.dat\" using 2:($3 == 1 ? $1 : NaN) with points pt 7 ps 1.2 "
        "lc rgb \"#2ca02c\" title \"recovered\"");
  }
  if (d.any_fell) {
    parts.push_back(
        "\"capturability.dat\" using 2:($3 == 0 ? $1 : NaN) with points pt 2 ps 1.4 "
        "lw 2 lc rgb \"#d62728\" title \"fell\"");
  }
  if (d.any_limit) {
    parts.push_back(
        "\"capturability_limits.dat\" using 2:($1 - 0.4):(0):(0.8) with vectors "
        "nohead lw 3 lc rgb \"#1f77b4\" title \"LIPM limit (push duration)\"");
  }
  if (d.any_impulse_limit) {
    parts.push_back(
        "\"capturability_limits.dat\" using 3:($1 - 0.4):(0):(0.8) with vectors "
        "nohead lw 2 dt 2 lc rgb \"#7f7f7f\" title \"LIPM limit (instantaneous)\"");
  }
  if (parts.empty()) throw RenderError("capturability sweep: no trials and no limits to plot");
  return parts;
}

/// capturability.gp: one row per direction (the first on top), impulse along x from 0.
std::string capturabilityScript(std::size_t directions, const std::string& ytics,
                                const std::vector<std::string>& parts,
                                const ReportOptions& options) {
  const int height = std::max(220, 90 + 60 * static_cast<int>(directions));
  std::string script = "# capturability plot of the sweep report (docs/report.md)\n";
  script += "set encoding utf8\n" + terminal(options, height) +
            "set output \"capturability.svg\"\nset grid xtics lc rgb \"#dddddd\"\n"
            "set key outside right top\nset xlabel \"push impulse (N s)\"\nset xrange [0:*]\n"
            "set offsets 0, graph 0.04, 0, 0\n"
            "set yrange [" +
            formatDouble(static_cast<double>(directions) - 0.5) + ":-0.5]\nset ytics (" + ytics +
            ")\nplot ";
  for (std::size_t i = 0; i < parts.size(); ++i) script += (i ? ", \\\n     " : "") + parts[i];
  return script + "\nunset output\n" + printAxes("capturability.axes", "panel", false);
}

}  // namespace

Plot drawCapturabilityPlot(const std::vector<CapturabilityRow>& rows, const fs::path& plots_dir,
                           const ReportOptions& options) {
  // the data files: trials and limits per direction
  const CapturabilityData data = writeCapturabilityData(rows, plots_dir);
  // the series that have data
  const std::vector<std::string> parts = capturabilitySeries(data);
  // the script, run by gnuplot
  writeFileAtomically(plots_dir / "capturability.gp",
                      capturabilityScript(rows.size(), data.ytics, parts, options));
  runGnuplot(plots_dir, "capturability.gp");
  return {"capturability.svg", "Capturability",
          "Push impulse magnitude (N·s) per direction: each bisection trial recovered (green "
          "dot) or fell (red cross); the analytic LIPM ankle-strategy limit for the push's "
          "duration as a blue bar, for an instantaneous impulse as a dashed grey bar."};
}

std::string gnuplotProgram() {
  const char* env = std::getenv(kGnuplotEnv);
  return (env != nullptr && env[0] != '\0') ? std::string(env) : std::string("gnuplot");
}

void runGnuplot(const fs::path& dir, const std::string& script) {
  std::string program = gnuplotProgram();
  // a relative path with a slash names a file from here, not from `dir`
  if (program.find('/') != std::string::npos) program = fs::absolute(program).string();
  const fs::path log = dir / (script + ".log");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<char*> argv = {program.data(), const_cast<char*>(script.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw RenderError("report plots need gnuplot (Debian package gnuplot-nox): cannot run '" +
                      program + "': " + std::strerror(rc) + " (set " + kGnuplotEnv +
                      " to the program's path if it is installed elsewhere)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::string tail = text.str();
    if (tail.size() > 1500) tail = "…" + tail.substr(tail.size() - 1500);
    throw RenderError("gnuplot ('" + program + "') failed on " + (dir / script).string() + " (" +
                      (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                         : std::string("killed by a signal")) +
                      "); its output (" + log.string() + "):\n" + tail);
  }
}

void writeFileAtomically(const fs::path& path, const std::string& text) {
  fs::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw RenderError(partial.string() + ": cannot open for writing (" + std::strerror(errno) +
                        ")");
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(partial, ec);
      throw RenderError(partial.string() + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(partial, path, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw RenderError(path.string() + ": cannot rename " + partial.filename().string() + " (" +
                      ec.message() + ")");
  }
}

}  // namespace ow::renders::detail
