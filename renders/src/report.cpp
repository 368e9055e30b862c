#include "ow/renders/report.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ow/renders/render_error.hpp"
#include "plots.hpp"

namespace ow::renders {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The unit of a metric from its name's suffix (the catalogue's convention, docs/scenarios.md).
std::string metricUnit(const std::string& name) {
  const auto ends = [&](const std::string& s) {
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_ns")) return "N·s";
  if (ends("_mps")) return "m/s";
  if (ends("_m")) return "m";
  if (ends("_s")) return "s";
  if (ends("_ratio") || ends("_rel")) return "1";
  return "";
}

/// A JSON value as table text: numbers %.6g (metres also in mm), null as "n/a".
std::string valueText(const Json& value, const std::string& unit = "") {
  if (value.is_null()) return "n/a";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number()) {
    const double v = value.get<double>();
    std::string text = detail::formatDouble(v, 6);
    if (unit == "m" && std::isfinite(v)) text += " (" + detail::formatDouble(v * 1e3, 4) + " mm)";
    if (unit == "m/s" && std::isfinite(v)) {
      text += " (" + detail::formatDouble(v * 1e3, 4) + " mm/s)";
    }
    return text;
  }
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

double numberOr(const Json& object, const char* key, double fallback = kNaN) {
  const auto it = object.find(key);
  return (it != object.end() && it->is_number()) ? it->get<double>() : fallback;
}

Json readJsonFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw RenderError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw RenderError(path.string() + ": expected JSON, got a syntax error: " + e.what());
  }
}

const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1000px; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.meta { color: #555; } .meta code { color: #222; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.pass td.verdict, .banner.pass { background: #d8f5d8; color: #14591a; font-weight: bold; }
tr.fail td.verdict, .banner.fail { background: #fbd5d5; color: #8a1010; font-weight: bold; }
.banner { display: inline-block; padding: 0.3em 0.8em; border-radius: 4px; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { color: #444; font-size: 0.92em; }
video { max-width: 100%; background: #000; }
.legend span { display: inline-block; margin-right: 1.2em; }
.swatch { display: inline-block; width: 1.6em; height: 0.35em; vertical-align: middle;
          margin-right: 0.3em; }
.notes { color: #7a5a00; font-size: 0.92em; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
</style>
)";

std::string pageHead(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escape(title) + "</title>\n" + kStyle + "</head>\n<body>\n";
}

std::string figure(const detail::Plot& p) {
  return "<figure id=\"plot-" + escape(fs::path(p.file).stem().string()) + "\">\n<h3>" +
         escape(p.title) + "</h3>\n<img src=\"plots/" + escape(p.file) + "\" alt=\"" +
         escape(p.title) + "\">\n<figcaption>" + escape(p.caption) + "</figcaption>\n</figure>\n";
}

/// Removes what an earlier report left in plots/ (so no stale plot survives), keeps the rest.
void clearPlots(const fs::path& plots_dir) {
  std::error_code ec;
  fs::create_directories(plots_dir, ec);
  if (ec) throw RenderError(plots_dir.string() + ": cannot create (" + ec.message() + ")");
  for (const auto& entry : fs::directory_iterator(plots_dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".svg" || ext == ".axes" || ext == ".dat" || ext == ".gp" || ext == ".log" ||
        ext == ".partial") {
      fs::remove(entry.path(), ec);
    }
  }
}

std::string opText(const std::string& op) {
  if (op == "max") return "≤";
  if (op == "min") return "≥";
  if (op == "eq") return "=";
  return op;
}

/// The expectations table; throws on a malformed entry.
std::string expectationsTable(const Json& expectations, const fs::path& path) {
  if (expectations.empty()) return "<p>No expectations in the scenario.</p>\n";
  std::string html =
      "<table id=\"expectations\">\n<tr><th>metric</th><th>requirement</th><th>value</th>"
      "<th>result</th></tr>\n";
  for (std::size_t i = 0; i < expectations.size(); ++i) {
    const Json& e = expectations[i];
    const std::string at = path.string() + ": expectations[" + std::to_string(i) + "]: ";
    if (!e.is_object() || !e.contains("metric") || !e["metric"].is_string() ||
        !e.contains("pass") || !e["pass"].is_boolean()) {
      throw RenderError(
          at + "expected an object with a string 'metric' and a boolean 'pass', got " + e.dump());
    }
    const std::string metric = e["metric"].get<std::string>();
    const std::string unit = metricUnit(metric);
    const bool pass = e["pass"].get<bool>();
    const std::string op = e.value("op", std::string());
    html += std::string("<tr class=\"") + (pass ? "pass" : "fail") + "\"><td>" + escape(metric) +
            "</td><td>" + escape(opText(op)) + " " +
            escape(valueText(e.value("threshold", Json()))) +
            (unit.empty() || unit == "1" ? "" : " " + unit) + "</td><td class=\"num\">" +
            escape(valueText(e.value("value", Json()), unit)) + "</td><td class=\"verdict\">" +
            (pass ? "PASS" : "FAIL") + "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string metricsTable(const Json& metrics) {
  std::string html =
      "<table id=\"metrics\">\n<tr><th>metric</th><th>value</th><th>unit</th></tr>\n";
  for (const auto& [name, value] : metrics.items()) {
    html += "<tr><td>" + escape(name) + "</td><td class=\"num\">" +
            escape(valueText(value, metricUnit(name))) + "</td><td>" + escape(metricUnit(name)) +
            "</td></tr>\n";
  }
  return html + "</table>\n";
}

const char* kRunLegend =
    "<p class=\"legend\">"
    "<span><i class=\"swatch\" style=\"background:#d62728\"></i>true</span>"
    "<span><i class=\"swatch\" style=\"background:#1f77b4\"></i>estimated (CoMM)</span>"
    "<span><i class=\"swatch\" style=\"background:#8c8c8c\"></i>raw kinematic</span>"
    "<span><i class=\"swatch\" style=\"background:#ff7f0e\"></i>low-pass baseline</span>"
    "<span><i class=\"swatch\" style=\"background:#c000c0\"></i>LIPM reference (dashed)</span>"
    "<span><i class=\"swatch\" style=\"background:#2ca02c\"></i>CoP</span>"
    "<span><i class=\"swatch\" style=\"background:#00a0c0\"></i>support polygon</span>"
    "<span><i class=\"swatch\" style=\"background:#ffe3bf;height:0.9em\"></i>push active</span>"
    "</p>\n<p>All positions in the world frame W (m, z up). The colours match the video's "
    "markers.</p>\n";

/// What the page shows of summary.json besides its fields: the verdict and the tables.
struct RunVerdict {
  bool all_passed = true;
  std::string tables;  ///< the expectations and metrics tables
};

/// Checks summary.json (scenario a string and metrics an object, required; expectations an
/// array) and returns its verdict, `all_passed` where given, else whether every expectation
/// passed, and its tables.
RunVerdict checkSummary(const Json& summary, const fs::path& path) {
  RunVerdict s;
  if (!summary.is_object() || !summary.contains("scenario") || !summary["scenario"].is_string() ||
      !summary.contains("metrics") || !summary["metrics"].is_object()) {
    throw RenderError(path.string() +
                      ": expected an object with a string 'scenario' and an object 'metrics' "
                      "(docs/scenarios.md)");
  }
  const Json expectations = summary.value("expectations", Json::array());
  if (!expectations.is_array()) {
    throw RenderError(path.string() + ": 'expectations': expected an array, got " +
                      expectations.dump());
  }
  for (const Json& e : expectations) {
    s.all_passed = s.all_passed && e.is_object() && e.value("pass", false);
  }
  if (summary.contains("all_passed") && summary["all_passed"].is_boolean()) {
    s.all_passed = summary["all_passed"].get<bool>();
  }
  s.tables = expectationsTable(expectations, path) + "<h2>Metrics</h2>\n" +
             metricsTable(summary["metrics"]);
  return s;
}

/// Draws the plots of the run in plots/ (cleared first), with the support polygon and the
/// footsteps if there are any.
detail::RunPlots plotRun(const fs::path& run_dir, const detail::PlotTable& table,
                         const ReportOptions& options) {
  const fs::path polygon_path = run_dir / "support_polygon.csv";
  std::vector<std::array<double, 2>> polygon;
  if (fs::exists(polygon_path)) polygon = detail::readPolygon(polygon_path);
  const fs::path footsteps_path = run_dir / "footsteps.csv";
  std::vector<Footprint> footprints;
  if (fs::exists(footsteps_path)) footprints = readFootstepsCsv(footsteps_path);
  clearPlots(run_dir / "plots");
  return detail::drawRunPlots(table, polygon, footprints, run_dir / "plots", options);
}

/// The report's notes: the decimation (if the table is decimated), then the plots' notes.
std::vector<std::string> runNotes(const detail::PlotTable& table, const detail::RunPlots& plots) {
  std::vector<std::string> notes = plots.notes;
  if (table.stride > 1) {
    notes.insert(notes.begin(),
                 "timeseries decimated for plotting: " + std::to_string(table.total_rows) +
                     " rows, one per " + std::to_string(table.stride) +
                     " kept (the strongest push's row where a push acts), " +
                     std::to_string(table.rows.size()) + " plotted");
  }
  return notes;
}

/// The run page's heading, its meta line (seed, model, samples, time span) and verdict banner.
std::string runHeading(const Json& summary, const detail::PlotTable& table, bool all_passed) {
  const std::size_t t = static_cast<std::size_t>(table.find("t"));
  return "<h1>" + escape(summary["scenario"].get<std::string>()) +
         "</h1>\n<p class=\"meta\">seed <code>" + escape(valueText(summary.value("seed", Json()))) +
         "</code> · model <code>" + escape(valueText(summary.value("model", Json()))) +
         "</code> · " + std::to_string(table.total_rows) +
         " samples, t = " + detail::formatDouble(table.rows.front()[t], 6) + " … " +
         detail::formatDouble(table.rows.back()[t], 6) + " s</p>\n" +
         "<p><span id=\"verdict\" class=\"banner " + (all_passed ? "pass" : "fail") + "\">" +
         (all_passed ? "all expectations passed" : "expectations FAILED") + "</span></p>\n";
}

const char* const kRunVideo =
    "<h2>Video</h2>\n<video id=\"video\" src=\"video.mp4\" controls preload=\"metadata\" "
    "width=\"960\"></video>\n<p>Markers: true CoM yellow, true DCM red, estimated DCM blue "
    "(2σ ellipse translucent), LIPM capture point magenta, CoP green, support polygon cyan, "
    "push orange arrow (docs/rendering.md).</p>\n";

/// The plots section: the legend, then one figure per plot.
std::string plotsSection(const std::vector<detail::Plot>& plots) {
  std::string html = "<h2>Plots</h2>\n" + std::string(kRunLegend);
  for (const detail::Plot& p : plots) html += figure(p);
  return html;
}

/// The notes, if there are any.
std::string notesSection(const std::vector<std::string>& notes) {
  if (notes.empty()) return "";
  std::string html = "<div class=\"notes\" id=\"notes\"><p>Notes:</p><ul>\n";
  for (const std::string& n : notes) html += "<li>" + escape(n) + "</li>\n";
  return html + "</ul></div>\n";
}

/// The summary's free-form fields (pushes as applied, overrides, timing, …), if there are any.
std::string runDetails(const Json& summary) {
  Json extra = Json::object();
  for (const auto& [key, value] : summary.items()) {
    if (key != "schema" && key != "scenario" && key != "seed" && key != "model" &&
        key != "metrics" && key != "expectations" && key != "all_passed") {
      extra[key] = value;
    }
  }
  if (extra.empty()) return "";
  return "<h2>Run details</h2>\n<pre>" + escape(extra.dump(2)) + "</pre>\n";
}

const char* const kRunFooter =
    "<p class=\"meta\">Files: <a href=\"summary.json\">summary.json</a>, "
    "<a href=\"timeseries.csv\">timeseries.csv</a>, plot scripts and data in "
    "<a href=\"plots/\">plots/</a> (<code>cd plots &amp;&amp; gnuplot plots.gp</code>).</p>\n"
    "</body>\n</html>\n";

/// The run page: heading, video, expectations and metrics, plots, notes, run details.
std::string runPage(const Json& summary, const RunVerdict& verdict, const detail::PlotTable& table,
                    const detail::RunPlots& plots, const RunReport& report) {
  return pageHead("owcomm run: " + summary["scenario"].get<std::string>()) +
         runHeading(summary, table, verdict.all_passed) + (report.has_video ? kRunVideo : "") +
         "<h2>Expectations</h2>\n" + verdict.tables + plotsSection(plots.plots) +
         notesSection(report.notes) + runDetails(summary) + kRunFooter;
}

}  // namespace

RunReport writeRunReport(const fs::path& run_dir, const ReportOptions& options) {
  RunReport report;
  // summary.json: checked; its verdict, expectations and metrics
  const fs::path summary_path = run_dir / "summary.json";
  const Json summary = readJsonFile(summary_path);
  const RunVerdict verdict = checkSummary(summary, summary_path);
  // the plots: the timeseries (decimated) and the support polygon, drawn by gnuplot
  const detail::PlotTable table =
      detail::readPlotTable(run_dir / "timeseries.csv", options.max_plot_rows);
  const detail::RunPlots plots = plotRun(run_dir, table, options);
  report.rows = table.total_rows;
  report.plotted_rows = table.rows.size();
  report.notes = runNotes(table, plots);
  for (const detail::Plot& p : plots.plots) report.plots.push_back(run_dir / "plots" / p.file);
  report.has_video = fs::is_regular_file(run_dir / "video.mp4");
  // the page, written in one step
  report.html = run_dir / "report.html";
  detail::writeFileAtomically(report.html, runPage(summary, verdict, table, plots, report));
  return report;
}

namespace {

/// "label" of a capturability line: direction_label, else a string direction, else the vector.
std::string directionLabel(const Json& line) {
  if (line.contains("direction_label") && line["direction_label"].is_string()) {
    return line["direction_label"].get<std::string>();
  }
  if (line.contains("direction")) {
    const Json& d = line["direction"];
    if (d.is_string()) return d.get<std::string>();
    return d.dump();
  }
  return "custom";
}

bool isCapturabilityLine(const Json& line) {
  return (line.contains("trials") && line["trials"].is_array()) ||
         (line.contains("impulse_ns") && (line.contains("recovered") || line.contains("fell")));
}

/// recovered from a trial object: "recovered" if present, else not "fell".
bool recoveredOf(const Json& trial, const std::string& at) {
  if (trial.contains("recovered") && trial["recovered"].is_boolean()) {
    return trial["recovered"].get<bool>();
  }
  if (trial.contains("fell") && trial["fell"].is_boolean()) return !trial["fell"].get<bool>();
  throw RenderError(at + "expected a boolean 'recovered' or 'fell', got " + trial.dump());
}

struct Direction {
  detail::CapturabilityRow row;
  Json vector;
  double max_recovered = kNaN;
  double min_failed = kNaN;
};

std::string numberCell(double v, int digits = 4) {
  return "<td class=\"num\">" + (std::isfinite(v) ? detail::formatDouble(v, digits) : "n/a") +
         "</td>";
}

/// Reads the JSON lines: every non-empty line one JSON object, at least one of them.
std::vector<Json> readJsonLines(const fs::path& jsonl) {
  std::ifstream in(jsonl);
  if (!in) throw RenderError(jsonl.string() + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<Json> lines;
  std::string text;
  std::size_t line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      lines.push_back(Json::parse(text));
    } catch (const Json::parse_error& e) {
      throw RenderError(jsonl.string() + ":" + std::to_string(line_no) +
                        ": expected one JSON object per line, got a syntax error: " + e.what());
    }
    if (!lines.back().is_object()) {
      throw RenderError(jsonl.string() + ":" + std::to_string(line_no) +
                        ": expected a JSON object, got " + lines.back().dump());
    }
  }
  if (lines.empty()) throw RenderError(jsonl.string() + ": expected JSON lines, got none");
  return lines;
}

/// The direction of capturability line `l` in `dirs`, added at the end if it is new.
Direction& directionOf(std::vector<Direction>& dirs, const Json& l) {
  const std::string label = directionLabel(l);
  auto it = std::find_if(dirs.begin(), dirs.end(),
                         [&](const Direction& d) { return d.row.label == label; });
  if (it != dirs.end()) return *it;
  dirs.push_back({{label, {}, kNaN, kNaN}, l.value("direction", Json()), kNaN, kNaN});
  return dirs.back();
}

/// Adds one trial (impulse, recovered) to `d` and widens its bracket by it.
void addTrial(Direction& d, const Json& trial, const std::string& at) {
  if (!trial.contains("impulse_ns") || !trial["impulse_ns"].is_number()) {
    throw RenderError(at + "expected a number 'impulse_ns' in " + trial.dump());
  }
  const double j = trial["impulse_ns"].get<double>();
  const bool ok = recoveredOf(trial, at);
  d.row.trials.emplace_back(j, ok);
  if (ok && !(j <= d.max_recovered)) d.max_recovered = j;
  if (!ok && !(j >= d.min_failed)) d.min_failed = j;
}

/// Adds capturability line `l` to its direction: the limits it gives, and its trials (a list, or
/// the line itself).
void addCapturabilityLine(Direction& d, const Json& l, const std::string& at) {
  const double limit = numberOr(l, "lipm_limit_ns", numberOr(l, "analytic_limit_ns"));
  if (std::isfinite(limit)) d.row.lipm_limit_ns = limit;
  const double impulse_limit = numberOr(l, "lipm_impulse_limit_ns");
  if (std::isfinite(impulse_limit)) d.row.lipm_impulse_limit_ns = impulse_limit;
  if (!l.contains("trials")) {
    addTrial(d, l, at);
    return;
  }
  for (const Json& t : l["trials"]) addTrial(d, t, at);
  // the bisection's own bracket, when given, is what the sweep found
  d.max_recovered = numberOr(l, "max_recovered_impulse_ns", d.max_recovered);
  d.min_failed = numberOr(l, "min_failed_impulse_ns", d.min_failed);
}

/// The trials of the capturability lines grouped by direction, in order of appearance.
std::vector<Direction> groupByDirection(const std::vector<Json>& lines, const fs::path& jsonl) {
  std::vector<Direction> dirs;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!isCapturabilityLine(lines[i])) continue;
    const std::string at = jsonl.string() + ":" + std::to_string(i + 1) + ": ";
    addCapturabilityLine(directionOf(dirs, lines[i]), lines[i], at);
  }
  return dirs;
}

/// One row per direction: its bracket, the LIPM limits, their ratio and the trial count.
std::string directionsTable(const std::vector<Direction>& dirs) {
  std::string html =
      "<table id=\"capturability\">\n<tr><th>direction</th><th>unit vector (W)</th>"
      "<th>max recovered (N·s)</th><th>min fell (N·s)</th><th>LIPM limit, push duration "
      "(N·s)</th><th>LIPM limit, instantaneous (N·s)</th><th>sim / LIPM</th>"
      "<th>trials</th></tr>\n";
  for (const Direction& d : dirs) {
    html += "<tr><td>" + escape(d.row.label) + "</td><td>" +
            escape(d.vector.is_null() ? std::string("n/a") : d.vector.dump()) + "</td>" +
            numberCell(d.max_recovered) + numberCell(d.min_failed) +
            numberCell(d.row.lipm_limit_ns) + numberCell(d.row.lipm_impulse_limit_ns) +
            numberCell(d.max_recovered / d.row.lipm_limit_ns, 3) + "<td class=\"num\">" +
            std::to_string(d.row.trials.size()) + "</td></tr>\n";
  }
  return html +
         "</table>\n<p>Recovered = the robot did not fall within the scenario's duration. "
         "The LIPM limits are the analytic ankle-strategy limits (docs/lipm.md) for the "
         "support polygon and the DCM just before the push.</p>\n";
}

/// A capturability sweep's body: the plot (drawn into plots/, cleared first, and added to
/// `plots`) and the table of directions.
std::string capturabilityBody(const std::vector<Json>& lines, const fs::path& jsonl,
                              const fs::path& plots_dir, const ReportOptions& options,
                              std::vector<fs::path>& plots) {
  const std::vector<Direction> dirs = groupByDirection(lines, jsonl);
  clearPlots(plots_dir);
  std::vector<detail::CapturabilityRow> rows;
  rows.reserve(dirs.size());
  for (const Direction& d : dirs) rows.push_back(d.row);
  const detail::Plot plot = detail::drawCapturabilityPlot(rows, plots_dir, options);
  plots.push_back(plots_dir / plot.file);
  return "<h2>Recovered vs fell, per direction</h2>\n" + figure(plot) + directionsTable(dirs);
}

/// The union of the points' numeric and boolean metrics, in order of appearance.
std::vector<std::string> metricNames(const std::vector<Json>& lines) {
  std::vector<std::string> names;
  for (const Json& l : lines) {
    if (!l.contains("metrics") || !l["metrics"].is_object()) continue;
    for (const auto& [k, v] : l["metrics"].items()) {
      if (std::find(names.begin(), names.end(), k) == names.end() &&
          (v.is_number() || v.is_boolean())) {
        names.push_back(k);
      }
    }
  }
  return names;
}

/// The row of one sweep point: index, overrides, result, then its value of each metric.
std::string pointRow(const Json& l, const std::vector<std::string>& metric_names) {
  std::string overrides;
  if (l.contains("overrides") && l["overrides"].is_array()) {
    for (const Json& o : l["overrides"]) {
      overrides +=
          (overrides.empty() ? "" : " ") + (o.is_string() ? o.get<std::string>() : o.dump());
    }
  }
  const bool error = l.contains("error");
  const bool pass = !error && l.value("all_passed", false);
  std::string html = std::string("<tr class=\"") + (pass ? "pass" : "fail") + "\"><td>" +
                     escape(valueText(l.value("index", Json()))) + "</td><td><code>" +
                     escape(overrides) + "</code></td><td class=\"verdict\">" +
                     (error  ? "ERROR: " + escape(valueText(l["error"]))
                      : pass ? "PASS"
                             : "FAIL") +
                     "</td>";
  for (const std::string& m : metric_names) {
    const Json v = (l.contains("metrics") && l["metrics"].is_object())
                       ? l["metrics"].value(m, Json())
                       : Json();
    html += "<td class=\"num\">" + escape(valueText(v)) + "</td>";
  }
  return html + "</tr>\n";
}

/// A grid or Monte Carlo sweep's body: one row per point, a column per metric any point has.
std::string pointsBody(const std::vector<Json>& lines) {
  const std::vector<std::string> metric_names = metricNames(lines);
  std::string body =
      "<h2>Sweep points</h2>\n<table id=\"points\">\n<tr><th>index</th><th>overrides</th>"
      "<th>result</th>";
  for (const std::string& m : metric_names) body += "<th>" + escape(m) + "</th>";
  body += "</tr>\n";
  for (const Json& l : lines) body += pointRow(l, metric_names);
  return body + "</table>\n";
}

}  // namespace

SweepReport writeSweepReport(const fs::path& dir, const fs::path& jsonl,
                             const ReportOptions& options) {
  SweepReport report;
  // every non-empty line is one JSON object
  const std::vector<Json> lines = readJsonLines(jsonl);
  report.lines = lines.size();
  report.capturability =
      std::any_of(lines.begin(), lines.end(), [](const Json& l) { return isCapturabilityLine(l); });
  const std::string name = lines.front().value("scenario", std::string("sweep"));
  // the body: per direction of a capturability sweep, else per sweep point
  const std::string body =
      report.capturability ? capturabilityBody(lines, jsonl, dir / "plots", options, report.plots)
                           : pointsBody(lines);
  // the page, written in one step
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string html = pageHead("owcomm sweep: " + name) + "<h1>" + escape(name) +
                           " (sweep)</h1>\n<p class=\"meta\">" + std::to_string(lines.size()) +
                           " result lines from <code>" + escape(jsonl.filename().string()) +
                           "</code></p>\n" + body + "</body>\n</html>\n";
  report.html = dir / "report.html";
  detail::writeFileAtomically(report.html, html);
  return report;
}

}  // namespace ow::renders
