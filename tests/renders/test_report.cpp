// Tests of report.html: a synthetic run folder built from known signals; the plots are parsed
// back from gnuplot's SVG (path coordinates mapped to data through the axis ranges gnuplot
// printed) and compared with the CSV, so a plot of the wrong column, unit, scale or row fails.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ow/renders/render_error.hpp"
#include "ow/renders/report.hpp"
#include "ow/renders/video_encoder.hpp"
#include "render_test_util.hpp"

namespace ow::renders {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The 57 timeseries.csv columns, spelled out from docs/scenarios.md (not from the library).
std::vector<std::string> documentedColumns() {
  std::vector<std::string> c = {"t"};
  for (const char* s : {"true", "est", "raw", "lpf", "cmd"}) {
    for (const char* q : {"com", "comvel"}) {
      for (const char* a : {"x", "y", "z"}) c.push_back(std::string(q) + "_" + s + "_" + a);
    }
  }
  for (const char* s : {"true", "est", "raw", "lpf", "cmd", "lipm"}) {
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("dcm_") + s + "_" + a);
  }
  for (const char* n : {"cop_true_x", "cop_true_y", "push_fx", "push_fy", "push_fz",
                        "dcm_est_var_x", "dcm_est_var_y", "dcm_est_var_z"}) {
    c.push_back(n);
  }
  return c;
}

/// Known signals of row i (1 kHz): sinusoids, offsets, a 150 N push in [0.5, 0.6) s, a gap
/// (nan) in the LIPM reference before 0.2 s; every other column 0.
std::map<std::string, double> signalRow(std::size_t i) {
  const double t = 0.001 * static_cast<double>(i);
  std::map<std::string, double> v;
  v["t"] = t;
  const double xt = 0.05 * std::sin(2 * kPi * 0.5 * t);
  const double yt = 0.02 * std::cos(2 * kPi * 0.7 * t);
  v["dcm_true_x"] = xt;
  v["dcm_true_y"] = yt;
  v["dcm_est_x"] = xt + 0.001 + 0.0005 * std::sin(2 * kPi * 3 * t);
  v["dcm_est_y"] = yt - 0.0008;
  v["dcm_raw_x"] = xt + 0.004;
  v["dcm_raw_y"] = yt + 0.004;
  v["dcm_lpf_x"] = xt - 0.003;
  v["dcm_lpf_y"] = yt - 0.003;
  v["dcm_lipm_x"] = t < 0.2 ? kNaN : xt + 0.002;
  v["dcm_lipm_y"] = t < 0.2 ? kNaN : yt + 0.002;
  v["cop_true_x"] = 0.03 * std::sin(2 * kPi * t);
  v["cop_true_y"] = 0.04 * std::cos(2 * kPi * t);
  v["push_fx"] = (t >= 0.5 - 1e-9 && t < 0.6 - 1e-9) ? 150.0 : 0.0;
  v["dcm_est_var_x"] = 1e-6;    // 2σ = 2 mm
  v["dcm_est_var_y"] = 4e-6;    // 2σ = 4 mm
  v["dcm_plan_x"] = xt + 0.01;  // written only where a test adds the column
  v["dcm_plan_y"] = yt - 0.01;
  return v;
}

std::string fmt(double x) {
  if (std::isnan(x)) return "nan";
  char text[64];
  std::snprintf(text, sizeof(text), "%.9g", x);
  return text;
}

/// Writes DIR/timeseries.csv with `columns`, rows from signalRow (edited by `edit`).
void writeCsv(const fs::path& dir, std::size_t rows, const std::vector<std::string>& columns,
              const std::function<void(std::size_t, std::map<std::string, double>&)>& edit = {}) {
  std::ofstream out(dir / "timeseries.csv");
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n";
  for (std::size_t i = 0; i < rows; ++i) {
    std::map<std::string, double> v = signalRow(i);
    if (edit) edit(i, v);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto it = v.find(columns[c]);
      out << (c ? "," : "") << fmt(it == v.end() ? 0.0 : it->second);
    }
    out << "\n";
  }
}

const char* kSummary = R"({
  "schema": "owcomm.summary/1",
  "scenario": "synthetic_push",
  "seed": 7,
  "model": "models/owcomm_humanoid.xml",
  "metrics": {"dcm_est_rmse_m": 0.0021, "dcm_est_lag_s": 0.004, "dcm_lpf_rmse_m": null,
              "comvel_est_z_rmse_mps": 0.0123, "fell": false},
  "expectations": [
    {"metric": "dcm_est_rmse_m", "op": "max", "threshold": 0.003, "value": 0.0021, "pass": true},
    {"metric": "dcm_est_lag_s", "op": "max", "threshold": 0.002, "value": 0.004, "pass": false}
  ],
  "all_passed": false,
  "pushes": [{"body": "pelvis", "start_s": 0.5}]
})";

const char* kPolygon = "x,y\n-0.08,-0.12\n0.14,-0.12\n0.14,0.12\n-0.08,0.12\n";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A complete synthetic run folder of `rows` rows.
void writeRun(const fs::path& dir, std::size_t rows = 2001) {
  writeCsv(dir, rows, documentedColumns());
  writeText(dir / "summary.json", kSummary);
  writeText(dir / "support_polygon.csv", kPolygon);
}

/// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// ---- reading gnuplot's SVG back into data coordinates ----

/// Axis ranges and plot area (SVG units, y up from the bottom) gnuplot printed for one panel.
struct Axes {
  double xmin, xmax, ymin, ymax, txmin, txmax, tymin, tymax, height;
  /// SVG point → data point
  std::pair<double, double> toData(double sx, double sy) const {
    return {xmin + (sx - txmin) / (txmax - txmin) * (xmax - xmin),
            ymin + ((height - sy) - tymin) / (tymax - tymin) * (ymax - ymin)};
  }
  bool inside(double sx, double sy) const {
    const double ty = height - sy;
    return sx >= txmin - 0.5 && sx <= txmax + 0.5 && ty >= tymin - 0.5 && ty <= tymax + 0.5;
  }
  /// 0.02 SVG px in data units: gnuplot's SVG terminal places points on a 0.01 px grid and
  /// writes them with 2 decimals, so a correctly plotted point is within 0.01 px of its value
  double xTol() const { return std::abs(0.02 * (xmax - xmin) / (txmax - txmin)); }
  double yTol() const { return std::abs(0.02 * (ymax - ymin) / (tymax - tymin)); }
};

Axes readAxes(const fs::path& axes_file, const std::string& panel, const std::string& svg) {
  std::ifstream in(axes_file);
  std::string line;
  Axes a{};
  bool found = false;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string label;
    s >> label;
    if (label != panel) continue;
    s >> a.xmin >> a.xmax >> a.ymin >> a.ymax >> a.txmin >> a.txmax >> a.tymin >> a.tymax;
    found = static_cast<bool>(s);
  }
  EXPECT_TRUE(found) << axes_file << ": no line '" << panel << "'";
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")));
  a.height = m.size() > 2 ? std::stod(m[2].str()) : 0.0;
  return a;
}

/// The SVG text of plot group `id` (e.g. gnuplot_plot_2, or gnuplot_plot_1a in a multiplot):
/// from its opening tag to the next plot group or the end.
std::string group(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\"");
  if (start == std::string::npos) return "";
  const std::size_t next = svg.find("<g id=\"gnuplot_plot_", start + 10);
  return svg.substr(start, next == std::string::npos ? std::string::npos : next - start);
}

/// Vertices of every `d='…'` path in `text` (M and L commands), in order. (Parsed by hand:
/// std::regex recurses per character and overflows the stack on a long path.)
/// Only paths stroked like the group's first path count: the last group of a panel runs on
/// into the border and grid, which gnuplot draws afterwards in black and grey.
std::vector<std::pair<double, double>> pathPoints(const std::string& text) {
  std::vector<std::pair<double, double>> points;
  const std::size_t first = text.find("<path stroke='");
  if (first == std::string::npos) return points;
  const std::string stroke = text.substr(first, text.find('\'', first + 14) + 1 - first);
  for (std::size_t at = text.find(stroke); at != std::string::npos; at = text.find(stroke, at)) {
    at = text.find("d='", at);
    if (at == std::string::npos) break;
    at += 3;
    const std::size_t end = text.find('\'', at);
    for (std::size_t i = at; i < end; ++i) {
      if (text[i] != 'M' && text[i] != 'L') continue;
      char* next = nullptr;
      const double x = std::strtod(text.c_str() + i + 1, &next);
      if (*next != ',') continue;
      const double y = std::strtod(next + 1, &next);
      points.emplace_back(x, y);
      i = static_cast<std::size_t>(next - text.c_str()) - 1;
    }
    at = end;
  }
  return points;
}

/// Centres of the point symbols (`<use … transform='translate(x,y) …'>`) in `text`.
std::vector<std::pair<double, double>> symbolPoints(const std::string& text) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t at = text.find("<use "); at != std::string::npos;
       at = text.find("<use ", at + 1)) {
    const std::size_t close = text.find('>', at);
    const std::size_t tr = text.find("translate(", at);
    if (tr == std::string::npos || tr > close) continue;
    char* next = nullptr;
    const double x = std::strtod(text.c_str() + tr + 10, &next);
    const double y = std::strtod(next + 1, &next);
    points.emplace_back(x, y);
  }
  return points;
}

/// Vertices of the filled polygons (`<polygon … points = '…'>`) in `text`.
std::vector<std::pair<double, double>> polygonPoints(const std::string& text) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t at = text.find("points = '"); at != std::string::npos;
       at = text.find("points = '", at)) {
    at += 10;
    const std::size_t end = text.find('\'', at);
    const char* p = text.c_str() + at;
    while (p < text.c_str() + end) {
      char* next = nullptr;
      const double x = std::strtod(p, &next);
      if (next == p || *next != ',') break;
      const double y = std::strtod(next + 1, &next);
      points.emplace_back(x, y);
      p = next;
    }
    at = end;
  }
  return points;
}

enum class Mark { kLines, kSymbols, kFilled };

/// Data points of a plot group inside the plot area (the key sample lies outside, to the right).
std::vector<std::pair<double, double>> plotted(const std::string& svg, const std::string& id,
                                               const Axes& axes, Mark mark = Mark::kLines) {
  std::vector<std::pair<double, double>> out;
  const std::string g = group(svg, id);
  const auto points = mark == Mark::kLines     ? pathPoints(g)
                      : mark == Mark::kSymbols ? symbolPoints(g)
                                               : polygonPoints(g);
  for (const auto& [sx, sy] : points) {
    if (axes.inside(sx, sy)) out.push_back(axes.toData(sx, sy));
  }
  return out;
}

/// Expects the plotted points to be exactly the rows of f(row) that are finite, in order.
void expectCurve(const std::vector<std::pair<double, double>>& points, std::size_t rows,
                 const std::function<double(const std::map<std::string, double>&)>& f,
                 const Axes& axes, const std::string& what) {
  std::vector<std::pair<double, double>> expected;
  for (std::size_t i = 0; i < rows; ++i) {
    const auto row = signalRow(i);
    if (std::isfinite(f(row))) expected.emplace_back(row.at("t"), f(row));
  }
  ASSERT_EQ(points.size(), expected.size()) << what;
  int bad = 0;
  for (std::size_t i = 0; i < points.size() && bad < 5; ++i) {
    if (std::abs(points[i].first - expected[i].first) > axes.xTol() ||
        std::abs(points[i].second - expected[i].second) > axes.yTol()) {
      ADD_FAILURE() << what << " point " << i << ": plotted (" << points[i].first << ", "
                    << points[i].second << "), timeseries (" << expected[i].first << ", "
                    << expected[i].second << ")";
      ++bad;
    }
  }
}

bool isSvg(const std::string& text) {
  return (text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) &&
         text.find("<svg") != std::string::npos && text.find("</svg>") != std::string::npos &&
         (text.find("<path") != std::string::npos || text.find("<polyline") != std::string::npos);
}

/// Every src="…" / href of an <img> or <video> in the page.
std::set<std::string> mediaLinks(const std::string& html) {
  std::set<std::string> links;
  static const std::regex src(R"re(<(?:img|video)[^>]*\ssrc="([^"]*)")re");
  for (auto m = std::sregex_iterator(html.begin(), html.end(), src); m != std::sregex_iterator();
       ++m) {
    links.insert((*m)[1].str());
  }
  return links;
}

// ---- the run report ----

TEST(RunReport, ReferencesEveryPlotOnDiskAndEveryPlotIsSvg) {
  ScratchDir dir("report-plots");
  writeRun(dir.path());
  const RunReport r = writeRunReport(dir.path());
  ASSERT_TRUE(fs::is_regular_file(dir.path() / "report.html"));
  EXPECT_EQ(r.html, dir.path() / "report.html");
  EXPECT_EQ(r.rows, 2001u);
  EXPECT_EQ(r.plotted_rows, 2001u);  // below max_plot_rows: nothing decimated
  EXPECT_FALSE(fs::exists(dir.path() / "report.html.partial"));
  const std::string html = readText(dir.path() / "report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);

  // the page links exactly the SVGs on disk, and each is an SVG with drawn paths
  std::set<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(dir.path() / "plots")) {
    if (e.path().extension() == ".svg") on_disk.insert("plots/" + e.path().filename().string());
  }
  const std::set<std::string> expected = {"plots/dcm_x.svg", "plots/dcm_y.svg",
                                          "plots/dcm_error.svg", "plots/cop.svg", "plots/push.svg"};
  EXPECT_EQ(on_disk, expected);
  EXPECT_EQ(mediaLinks(html), expected);
  EXPECT_EQ(r.plots.size(), expected.size());
  for (const std::string& p : on_disk) {
    EXPECT_TRUE(isSvg(readText(dir.path() / p))) << p;
  }
  EXPECT_TRUE(r.notes.empty()) << r.notes.front();
}

TEST(RunReport, MetricsTableShowsValuesAndPassFail) {
  ScratchDir dir("report-metrics");
  writeRun(dir.path());
  writeRunReport(dir.path());
  const std::string html = readText(dir.path() / "report.html");
  EXPECT_NE(html.find("<h1>synthetic_push</h1>"), std::string::npos);
  EXPECT_NE(html.find("seed <code>7</code>"), std::string::npos);
  EXPECT_NE(html.find("models/owcomm_humanoid.xml"), std::string::npos);
  // one passing and one failing expectation, with their values, coloured by class
  EXPECT_TRUE(std::regex_search(
      html, std::regex(R"(<tr class="pass"><td>dcm_est_rmse_m</td><td>≤ 0.003 m</td>)"
                       R"(<td class="num">0.0021 \(2.1 mm\)</td><td class="verdict">PASS</td>)")));
  EXPECT_TRUE(std::regex_search(
      html, std::regex(R"(<tr class="fail"><td>dcm_est_lag_s</td><td>≤ 0.002 s</td>)"
                       R"(<td class="num">0.004</td><td class="verdict">FAIL</td>)")));
  EXPECT_NE(html.find("expectations FAILED"), std::string::npos);
  EXPECT_NE(html.find("tr.fail td.verdict"), std::string::npos);  // the colouring rule
  // the metrics table: a null metric is n/a, a boolean stays a boolean
  EXPECT_NE(html.find("<td>dcm_lpf_rmse_m</td><td class=\"num\">n/a</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>fell</td><td class=\"num\">false</td>"), std::string::npos);
  // a velocity metric (suffix _mps) in m/s, also in mm/s
  EXPECT_NE(html.find("<td>comvel_est_z_rmse_mps</td><td class=\"num\">0.0123 (12.3 mm/s)</td>"
                      "<td>m/s</td>"),
            std::string::npos);
  // free-form summary fields are shown
  EXPECT_NE(html.find("&quot;pelvis&quot;"), std::string::npos);

  // with every expectation passing the banner says so
  std::string summary = kSummary;
  summary.replace(summary.find("\"pass\": false"), 13, "\"pass\": true");
  summary.replace(summary.find("\"all_passed\": false"), 19, "\"all_passed\": true");
  writeText(dir.path() / "summary.json", summary);
  writeRunReport(dir.path());
  const std::string passed = readText(dir.path() / "report.html");
  EXPECT_NE(passed.find("all expectations passed"), std::string::npos);
  EXPECT_EQ(passed.find("class=\"fail\""), std::string::npos);
}

TEST(RunReport, VideoTagOnlyWhenVideoExists) {
  ScratchDir dir("report-video");
  writeRun(dir.path());
  RunReport r = writeRunReport(dir.path());
  EXPECT_FALSE(r.has_video);
  EXPECT_EQ(readText(dir.path() / "report.html").find("<video"), std::string::npos);

  writeText(dir.path() / "video.mp4", "not decoded here; the Chromium test plays a real one");
  r = writeRunReport(dir.path());
  EXPECT_TRUE(r.has_video);
  const std::string html = readText(dir.path() / "report.html");
  EXPECT_NE(html.find("<video id=\"video\" src=\"video.mp4\" controls"), std::string::npos);
  EXPECT_EQ(mediaLinks(html).count("video.mp4"), 1u);
}

TEST(RunReport, DcmPlotsShowTheTimeseries) {
  ScratchDir dir("report-dcm");
  const std::size_t rows = 2001;
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  const fs::path plots = dir.path() / "plots";
  for (const char axis : {'x', 'y'}) {
    const std::string a(1, axis);
    const std::string svg = readText(plots / ("dcm_" + a + ".svg"));
    const Axes axes = readAxes(plots / ("dcm_" + a + ".axes"), "panel", svg);
    // the x range is the run's time span; gnuplot extends y to round ticks around the data
    EXPECT_DOUBLE_EQ(axes.xmin, 0.0);
    EXPECT_DOUBLE_EQ(axes.xmax, 2.0);
    // series 1..5, bottom to top: raw, low-pass, LIPM (with its nan gap before 0.2 s), true,
    // estimated
    const char* sources[] = {"raw", "lpf", "lipm", "true", "est"};
    const char* titles[] = {"raw kinematic", "low-pass baseline", "LIPM", "true", "estimated"};
    for (int s = 0; s < 5; ++s) {
      const std::string id = "gnuplot_plot_" + std::to_string(s + 1);
      const std::string column = std::string("dcm_") + sources[s] + "_" + a;
      EXPECT_NE(group(svg, id).find(std::string("<text>") + titles[s] + "</text>"),
                std::string::npos)
          << id;
      expectCurve(
          plotted(svg, id, axes), rows,
          [&](const std::map<std::string, double>& v) { return v.at(column); }, axes,
          "dcm_" + a + ".svg " + column);
    }
  }
}

TEST(RunReport, ErrorPlotShowsEstMinusTrueAndTwoSigmaBand) {
  ScratchDir dir("report-error");
  const std::size_t rows = 2001;
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  const fs::path plots = dir.path() / "plots";
  const std::string svg = readText(plots / "dcm_error.svg");
  const std::pair<char, std::string> panels[] = {{'x', "a"}, {'y', "b"}};
  for (const auto& [axis, suffix] : panels) {
    const std::string a(1, axis);
    const Axes axes = readAxes(plots / "dcm_error.axes", "panel_" + a, svg);
    expectCurve(
        plotted(svg, "gnuplot_plot_2" + suffix, axes), rows,
        [&](const std::map<std::string, double>& v) {
          return v.at("dcm_est_" + a) - v.at("dcm_true_" + a);
        },
        axes, "dcm_error.svg est - true " + a);
    // the band's outline lies at ±2·sqrt(var): ±2 mm in x, ±4 mm in y
    const double two_sigma = 2.0 * std::sqrt(signalRow(0).at("dcm_est_var_" + a));
    const auto band = plotted(svg, "gnuplot_plot_1" + suffix, axes, Mark::kFilled);
    ASSERT_GE(band.size(), 2 * rows) << a;
    for (const auto& [t, y] : band) {
      EXPECT_NEAR(std::abs(y), two_sigma, axes.yTol()) << a << " band at t = " << t;
    }
  }
}

TEST(RunReport, CopPlotShowsTraceAndSupportPolygon) {
  ScratchDir dir("report-cop");
  const std::size_t rows = 2001;
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  const fs::path plots = dir.path() / "plots";
  const std::string svg = readText(plots / "cop.svg");
  const Axes axes = readAxes(plots / "cop.axes", "panel", svg);
  // the polygon, closed: the 4 vertices of support_polygon.csv and the first again
  const auto polygon = plotted(svg, "gnuplot_plot_1", axes);
  const double vx[] = {-0.08, 0.14, 0.14, -0.08, -0.08};
  const double vy[] = {-0.12, -0.12, 0.12, 0.12, -0.12};
  ASSERT_EQ(polygon.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(polygon[i].first, vx[i], axes.xTol()) << i;
    EXPECT_NEAR(polygon[i].second, vy[i], axes.yTol()) << i;
  }
  // the CoP: a dot at (cop_true_x, cop_true_y) of every row
  const auto cop = plotted(svg, "gnuplot_plot_2", axes, Mark::kSymbols);
  ASSERT_EQ(cop.size(), rows);
  for (std::size_t i = 0; i < rows; i += 50) {
    const auto v = signalRow(i);
    EXPECT_NEAR(cop[i].first, v.at("cop_true_x"), axes.xTol()) << i;
    EXPECT_NEAR(cop[i].second, v.at("cop_true_y"), axes.yTol()) << i;
  }
}

// footsteps.csv: the planned soles (walk and recovery rows, not the stance), the left and the
// right soles where they stood and landed, under the planned, true and estimated DCM; and the
// planned DCM in the per-axis plot. Without footsteps.csv there is no such plot.
const char* kFootsteps =
    "kind,index,foot,lift_s,land_s,plan_x_m,plan_y_m,plan_yaw_rad,landed,landed_s,landed_x_m,"
    "landed_y_m,landed_yaw_rad,error_m,sole_half_length_m,sole_half_width_m\n"
    "stance,0,left,nan,nan,0,0.1,0,1,0.5,0,0.1,0,0,0.1,0.05\n"
    "stance,1,right,nan,nan,0,-0.1,0,1,0.5,0,-0.1,0,0,0.1,0.05\n"
    "walk,0,left,0.6,1.2,0.3,0.1,1.5707963267948966,1,1.2,0.32,0.12,1.5707963267948966,0.028,"
    "0.1,0.05\n"
    "recovery,0,right,1.3,1.8,0.5,-0.1,0,0,nan,nan,nan,nan,nan,0.1,0.05\n";

TEST(RunReport, FootstepPlotShowsTheSolesAndTheDcmPaths) {
  ScratchDir dir("report-footsteps");
  const std::size_t rows = 2001;
  std::vector<std::string> columns = documentedColumns();
  columns.insert(columns.end(), {"dcm_plan_x", "dcm_plan_y"});
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "footsteps.svg"));  // did not step
  writeCsv(dir.path(), rows, columns);
  writeText(dir.path() / "footsteps.csv", kFootsteps);
  const RunReport r = writeRunReport(dir.path());
  EXPECT_TRUE(r.notes.empty()) << r.notes.front();
  const fs::path plots = dir.path() / "plots";
  EXPECT_NE(readText(dir.path() / "report.html").find("plots/footsteps.svg"), std::string::npos);
  const std::string svg = readText(plots / "footsteps.svg");
  const Axes axes = readAxes(plots / "footsteps.axes", "panel", svg);
  // a closed outline: the corners counter-clockwise from the front left, the first again
  const auto outline = [](double x, double y, double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<std::pair<double, double>> p;
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{
             {0.1, 0.05}, {-0.1, 0.05}, {-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.05}}) {
      p.emplace_back(x + c * u - s * v, y + s * u + c * v);
    }
    return p;
  };
  const auto expectOutlines = [&](const std::string& id,
                                  const std::vector<std::vector<std::pair<double, double>>>& want) {
    const auto got = plotted(svg, id, axes);
    std::size_t n = 0;
    for (const auto& w : want) n += w.size();
    ASSERT_EQ(got.size(), n) << id;
    std::size_t i = 0;
    for (const auto& w : want) {
      for (const auto& [x, y] : w) {
        EXPECT_NEAR(got[i].first, x, axes.xTol()) << id << " " << i;
        EXPECT_NEAR(got[i].second, y, axes.yTol()) << id << " " << i;
        ++i;
      }
    }
  };
  expectOutlines("gnuplot_plot_1", {outline(0.3, 0.1, kPi / 2), outline(0.5, -0.1, 0.0)});
  expectOutlines("gnuplot_plot_2", {outline(0.0, 0.1, 0.0), outline(0.32, 0.12, kPi / 2)});
  expectOutlines("gnuplot_plot_3", {outline(0.0, -0.1, 0.0)});
  // the DCM paths: planned, true, estimated, every row at its (x, y)
  const char* paths[][2] = {
      {"dcm_plan_x", "dcm_plan_y"}, {"dcm_true_x", "dcm_true_y"}, {"dcm_est_x", "dcm_est_y"}};
  for (int k = 0; k < 3; ++k) {
    const auto got = plotted(svg, "gnuplot_plot_" + std::to_string(4 + k), axes);
    ASSERT_EQ(got.size(), rows) << paths[k][0];
    for (std::size_t i = 0; i < rows; i += 100) {
      const auto v = signalRow(i);
      EXPECT_NEAR(got[i].first, v.at(paths[k][0]), axes.xTol()) << paths[k][0] << " " << i;
      EXPECT_NEAR(got[i].second, v.at(paths[k][1]), axes.yTol()) << paths[k][1] << " " << i;
    }
  }
  // the per-axis DCM plot draws the plan too (its fourth series, after raw, low-pass, LIPM)
  const std::string dcm_x = readText(plots / "dcm_x.svg");
  const Axes ax = readAxes(plots / "dcm_x.axes", "panel", dcm_x);
  expectCurve(
      plotted(dcm_x, "gnuplot_plot_4", ax), rows, [](const auto& v) { return v.at("dcm_plan_x"); },
      ax, "dcm_plan_x");
}

TEST(RunReport, PushPlotShowsThePush) {
  ScratchDir dir("report-push");
  const std::size_t rows = 2001;
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  const fs::path plots = dir.path() / "plots";
  const std::string svg = readText(plots / "push.svg");
  const Axes axes = readAxes(plots / "push.axes", "panel", svg);
  expectCurve(
      plotted(svg, "gnuplot_plot_1", axes), rows,
      [](const std::map<std::string, double>& v) { return v.at("push_fx"); }, axes, "push.svg Fx");
  // the push interval is shaded: a rectangle from 0.5 s to 0.6 s behind the curves
  const std::string script = readText(plots / "plots.gp");
  EXPECT_NE(script.find("rect from 0.5, graph 0 to 0.6, graph 1"), std::string::npos);
}

TEST(RunReport, PlotDataFileHoldsTheCsvValues) {
  ScratchDir dir("report-data");
  const std::size_t rows = 301;
  writeRun(dir.path(), rows);
  writeRunReport(dir.path());
  std::ifstream in(dir.path() / "plots" / "plot_data.dat");
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::istringstream hs(header.substr(1));
  for (std::string n; hs >> n;) names.push_back(n);
  ASSERT_EQ(names.front(), "t");
  std::size_t i = 0;
  for (std::string line; std::getline(in, line); ++i) {
    std::istringstream ls(line);
    const auto v = signalRow(i);
    for (const std::string& n : names) {
      std::string field;
      ls >> field;
      double expected = v.count(n) ? v.at(n) : 0.0;  // the CSV's other columns are 0
      if (n == "dcm_err_x") expected = v.at("dcm_est_x") - v.at("dcm_true_x");
      if (n == "dcm_err_y") expected = v.at("dcm_est_y") - v.at("dcm_true_y");
      if (n == "dcm_2sigma_x") expected = 2 * std::sqrt(v.at("dcm_est_var_x"));
      if (n == "dcm_2sigma_y") expected = 2 * std::sqrt(v.at("dcm_est_var_y"));
      if (n.rfind("dcm_plan_", 0) == 0) expected = kNaN;  // a column writeRun leaves out
      if (std::isnan(expected)) {
        EXPECT_EQ(field, "NaN") << n << " row " << i;
      } else {
        // the CSV holds 9 significant digits; the data file repeats them (1e-8 relative)
        EXPECT_NEAR(std::stod(field), expected, 1e-8 * std::max(1.0, std::abs(expected)))
            << n << " row " << i;
      }
    }
  }
  EXPECT_EQ(i, rows);
}

TEST(RunReport, LongRunIsDecimatedKeepingPushPeaks) {
  EXPECT_EQ(ReportOptions{}.max_plot_rows, 20000u);
  ScratchDir dir("report-decimate");
  const std::size_t rows = 6001;
  writeCsv(dir.path(), rows, documentedColumns(), [](std::size_t i, auto& v) {
    v["push_fx"] = i == 4001 ? 500.0 : 0.0;  // a one-sample spike, not the first of its bucket
  });
  writeText(dir.path() / "summary.json", kSummary);
  ReportOptions options;
  options.max_plot_rows = 2000;
  const RunReport r = writeRunReport(dir.path(), options);
  // stride ceil(6001 / 2000) = 4: 1501 buckets (the last holds row 6000, the last row)
  EXPECT_EQ(r.rows, rows);
  EXPECT_EQ(r.plotted_rows, 1501u);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("decimated"), std::string::npos);
  EXPECT_NE(readText(r.html).find("decimated for plotting"), std::string::npos);
  const fs::path plots = dir.path() / "plots";
  const std::string svg = readText(plots / "push.svg");
  const Axes axes = readAxes(plots / "push.axes", "panel", svg);
  const auto push = plotted(svg, "gnuplot_plot_1", axes);
  ASSERT_EQ(push.size(), 1501u);
  const auto peak = std::max_element(push.begin(), push.end(),
                                     [](auto& a, auto& b) { return a.second < b.second; });
  EXPECT_NEAR(peak->second, 500.0, axes.yTol());
  EXPECT_NEAR(peak->first, 4.001, axes.xTol());
  // every kept DCM point is a row of the CSV at its own time
  const std::string dcm = readText(plots / "dcm_x.svg");
  const Axes dcm_axes = readAxes(plots / "dcm_x.axes", "panel", dcm);
  const auto kept = plotted(dcm, "gnuplot_plot_4", dcm_axes);  // the true DCM
  ASSERT_EQ(kept.size(), 1501u);
  for (const auto& [t, x] : kept) {
    const auto v = signalRow(static_cast<std::size_t>(std::lround(t / 0.001)));
    EXPECT_NEAR(x, v.at("dcm_true_x"), dcm_axes.yTol()) << t;
  }
}

TEST(RunReport, OutliersAreClippedAndSaid) {
  ScratchDir dir("report-clip");
  const std::size_t rows = 2001;
  writeCsv(dir.path(), rows, documentedColumns(), [](std::size_t i, auto& v) {
    if (i % 100 == 7) v["dcm_raw_x"] = (i % 200 == 7) ? 0.5 : -0.5;  // raw velocity spikes
    if (i < 5) v["dcm_est_var_x"] = 1e-2;                            // start-up covariance
  });
  writeText(dir.path() / "summary.json", kSummary);
  const RunReport r = writeRunReport(dir.path());
  const std::string html = readText(r.html);
  EXPECT_NE(html.find("The raw kinematic DCM spans [-0.5, 0.5] m and is clipped"),
            std::string::npos);
  EXPECT_NE(html.find("x: clipped to ±3 mm (largest |error| or 2σ: 200 mm)"), std::string::npos);
  const fs::path plots = dir.path() / "plots";
  const std::string svg = readText(plots / "dcm_x.svg");
  const Axes axes = readAxes(plots / "dcm_x.axes", "panel", svg);
  // the range follows true/est/lpf/lipm (±0.052 m) plus 10 %, at least 5 mm
  EXPECT_NEAR(axes.ymax, 0.0521 + 0.0103, 1e-3);  // 1e-3: margin of the sinusoid's samples
  EXPECT_NEAR(axes.ymin, -0.053 - 0.0103, 1e-3);
  // the other curves are still exactly the timeseries
  expectCurve(
      plotted(svg, "gnuplot_plot_4", axes), rows,
      [](const std::map<std::string, double>& v) { return v.at("dcm_true_x"); }, axes,
      "dcm_x.svg true (clipped raw)");
}

TEST(RunReport, AbsentColumnsLeaveOutTheirPlotsAndSayWhy) {
  ScratchDir dir("report-absent");
  writeCsv(dir.path(), 501, {"t", "dcm_true_x", "dcm_true_y", "push_fx"},
           [](std::size_t i, auto& v) {
             if (i == 500) v["dcm_true_y"] = kNaN;  // a nan in the last row: still one row
           });
  writeText(dir.path() / "summary.json", kSummary);
  const RunReport r = writeRunReport(dir.path());
  EXPECT_EQ(r.plotted_rows, 501u);
  const std::string html = readText(r.html);
  std::set<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(dir.path() / "plots")) {
    if (e.path().extension() == ".svg") on_disk.insert("plots/" + e.path().filename().string());
  }
  const std::set<std::string> expected = {"plots/dcm_x.svg", "plots/dcm_y.svg", "plots/push.svg"};
  EXPECT_EQ(on_disk, expected);
  EXPECT_EQ(mediaLinks(html), expected);
  EXPECT_NE(html.find("dcm_error.svg: no estimation error data"), std::string::npos);
  EXPECT_NE(html.find("cop.svg: no CoP data"), std::string::npos);
  EXPECT_NE(html.find("no dcm_est_x data"), std::string::npos);
}

TEST(RunReport, StalePlotsOfAnEarlierReportAreRemoved) {
  ScratchDir dir("report-stale");
  writeRun(dir.path());
  writeRunReport(dir.path());
  ASSERT_TRUE(fs::exists(dir.path() / "plots" / "cop.svg"));
  writeCsv(dir.path(), 501, {"t", "dcm_true_x", "dcm_true_y"});
  writeRunReport(dir.path());
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "cop.svg"));
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "dcm_error.svg"));
}

// ---- errors ----

/// Runs writeRunReport and returns its RenderError message ("" if it did not throw).
std::string reportError(const fs::path& dir) {
  try {
    writeRunReport(dir);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(RunReport, MissingGnuplotGivesClearError) {
  ScratchDir dir("report-nognuplot");
  writeRun(dir.path(), 101);
  const ScopedEnv env(kGnuplotEnv, "/nonexistent/gnuplot");
  const std::string what = reportError(dir.path());
  EXPECT_NE(what.find("gnuplot-nox"), std::string::npos) << what;
  EXPECT_NE(what.find("/nonexistent/gnuplot"), std::string::npos) << what;
  EXPECT_NE(what.find("OWCOMM_GNUPLOT"), std::string::npos) << what;
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

TEST(RunReport, FailingGnuplotShowsItsOutput) {
  ScratchDir dir("report-badgnuplot");
  writeRun(dir.path(), 101);
  const fs::path fake = dir.path() / "fake-gnuplot";
  writeText(fake, "#!/bin/sh\necho 'line 3: undefined variable: nonsense' >&2\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  const ScopedEnv env(kGnuplotEnv, fake.string());
  const std::string what = reportError(dir.path());
  EXPECT_NE(what.find("exit status 1"), std::string::npos) << what;
  EXPECT_NE(what.find("undefined variable: nonsense"), std::string::npos) << what;
  EXPECT_NE(what.find("plots.gp"), std::string::npos) << what;
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

TEST(RunReport, MalformedInputsNameFileAndLine) {
  ScratchDir dir("report-malformed");
  const auto columns = documentedColumns();
  const auto expectError = [&](const std::string& needle) {
    fs::remove(dir.path() / "report.html");
    const std::string what = reportError(dir.path());
    EXPECT_NE(what.find(needle), std::string::npos) << "expected '" << needle << "' in: " << what;
    EXPECT_FALSE(fs::exists(dir.path() / "report.html")) << needle;
  };
  writeRun(dir.path(), 11);

  // a bad number in data row 2 = line 3
  std::string csv = readText(dir.path() / "timeseries.csv");
  std::string broken = csv;
  const std::size_t line3 = broken.find('\n', broken.find('\n') + 1) + 1;
  broken.replace(broken.find(',', line3) + 1, 1, "x");  // the first digit of com_true_x
  writeText(dir.path() / "timeseries.csv", broken);
  expectError("timeseries.csv:3: column 'com_true_x': expected a number, got 'x");

  // a short row
  broken = csv;
  const std::size_t line4 = broken.find('\n', line3) + 1;
  broken.erase(broken.find(',', line4),
               broken.find(',', broken.find(',', line4) + 1) - broken.find(',', line4));
  writeText(dir.path() / "timeseries.csv", broken);
  expectError("timeseries.csv:4: expected 57 fields, got 56");

  // no time column, no rows
  writeCsv(dir.path(), 5, {"time", "dcm_true_x"});
  expectError("timeseries.csv:1: expected a column 't'");
  writeCsv(dir.path(), 0, columns);
  expectError("timeseries.csv:2: expected at least one data row");
  fs::remove(dir.path() / "timeseries.csv");
  expectError("timeseries.csv: cannot open");
  writeCsv(dir.path(), 11, columns);

  // summary.json: not JSON, not the documented object
  writeText(dir.path() / "summary.json", "{\"scenario\": ");
  expectError("summary.json: expected JSON");
  writeText(dir.path() / "summary.json", "{\"scenario\": \"s\"}");
  expectError("summary.json: expected an object with a string 'scenario' and an object 'metrics'");
  writeText(dir.path() / "summary.json",
            R"({"scenario": "s", "metrics": {}, "expectations": [{"metric": 3}]})");
  expectError("summary.json: expectations[0]: expected an object");
  writeText(dir.path() / "summary.json", kSummary);

  // a support polygon of two vertices, or with a bad line
  writeText(dir.path() / "support_polygon.csv", "x,y\n0,0\n1,1\n");
  expectError("support_polygon.csv: expected at least 3 vertices, got 2");
  writeText(dir.path() / "support_polygon.csv", "x,y\n0,0\n1,one\n");
  expectError("support_polygon.csv:3: expected two finite numbers x,y");
  writeText(dir.path() / "support_polygon.csv", kPolygon);

  // footsteps.csv: a column missing, a foot that is neither, a landed sole without its pose
  std::string steps = kFootsteps;
  writeText(dir.path() / "footsteps.csv", "kind,foot\nwalk,left\n");
  expectError("footsteps.csv:1: expected a column 'plan_x_m'");
  writeText(dir.path() / "footsteps.csv",
            std::regex_replace(steps, std::regex("walk,0,left"), "walk,0,middle"));
  expectError("footsteps.csv:4: column 'foot': expected left or right, got 'middle'");
  writeText(dir.path() / "footsteps.csv",
            std::regex_replace(steps, std::regex("1,1.2,0.32"), "1,1.2,nan"));
  expectError("footsteps.csv:4: column 'landed_x_m': expected a finite number, got 'nan'");
  writeText(dir.path() / "footsteps.csv", steps);
  EXPECT_EQ(reportError(dir.path()), "");  // restored inputs: a report again
}

// ---- the sweep report ----

const char* kCapturabilityLines[] = {
    R"({"scenario":"capt","seed":1,"direction_label":"forward","direction":[1,0,0],"max_recovered_impulse_ns":31.25,"min_failed_impulse_ns":37.5,"lipm_limit_ns":62.5,"lipm_impulse_limit_ns":50,"trials":[{"impulse_ns":100,"recovered":false},{"impulse_ns":50,"recovered":false},{"impulse_ns":25,"recovered":true},{"impulse_ns":37.5,"recovered":false},{"impulse_ns":31.25,"recovered":true}]})",
    R"({"scenario":"capt","seed":1,"direction_label":"backward","direction":[-1,0,0],"max_recovered_impulse_ns":22,"min_failed_impulse_ns":25,"lipm_limit_ns":40,"lipm_impulse_limit_ns":32,"trials":[{"impulse_ns":100,"recovered":false},{"impulse_ns":25,"recovered":false},{"impulse_ns":22,"recovered":true}]})",
    R"({"scenario":"capt","seed":1,"direction_label":"left","direction":[0,1,0],"max_recovered_impulse_ns":100,"min_failed_impulse_ns":null,"lipm_limit_ns":null,"lipm_impulse_limit_ns":null,"trials":[{"impulse_ns":100,"recovered":true}]})",
};

TEST(SweepReport, CapturabilityPlotShowsTrialsAndLimits) {
  ScratchDir dir("report-sweep");
  std::string text;
  for (const char* l : kCapturabilityLines) text += std::string(l) + "\n";
  writeText(dir.path() / "capt.jsonl", text);
  const SweepReport r = writeSweepReport(dir.path() / "report", dir.path() / "capt.jsonl");
  EXPECT_TRUE(r.capturability);
  EXPECT_EQ(r.lines, 3u);
  const std::string html = readText(dir.path() / "report" / "report.html");
  EXPECT_EQ(mediaLinks(html), std::set<std::string>{"plots/capturability.svg"});
  const fs::path plots = dir.path() / "report" / "plots";
  const std::string svg = readText(plots / "capturability.svg");
  ASSERT_TRUE(isSvg(svg));
  const Axes axes = readAxes(plots / "capturability.axes", "panel", svg);

  // recovered (group 1) and fell (group 2) markers at (impulse, direction row)
  const auto sorted = [](std::vector<std::pair<double, double>> v) {
    for (auto& [x, y] : v) x = std::round(x * 100) / 100, y = std::round(y * 100) / 100;
    std::sort(v.begin(), v.end());
    return v;
  };
  using Points = std::vector<std::pair<double, double>>;
  EXPECT_EQ(sorted(plotted(svg, "gnuplot_plot_1", axes, Mark::kSymbols)),
            sorted(Points{{25, 0}, {31.25, 0}, {22, 1}, {100, 2}}));
  EXPECT_EQ(sorted(plotted(svg, "gnuplot_plot_2", axes, Mark::kSymbols)),
            sorted(Points{{100, 0}, {50, 0}, {37.5, 0}, {100, 1}, {25, 1}}));
  // the LIPM limit (group 3): a vertical bar per direction that has one, at the limit
  const auto bars = plotted(svg, "gnuplot_plot_3", axes);
  ASSERT_EQ(bars.size(), 4u);  // forward and backward, 2 ends each; left has no limit
  const double limit[] = {62.5, 62.5, 40, 40};
  const double row[] = {-0.4, 0.4, 0.6, 1.4};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(bars[i].first, limit[i], axes.xTol()) << i;
    EXPECT_NEAR(bars[i].second, row[i], axes.yTol()) << i;
  }
  // the table
  EXPECT_NE(html.find("<td>forward</td><td>[1,0,0]</td><td class=\"num\">31.25</td>"
                      "<td class=\"num\">37.5</td><td class=\"num\">62.5</td>"
                      "<td class=\"num\">50</td><td class=\"num\">0.5</td>"
                      "<td class=\"num\">5</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>left</td>"), std::string::npos);
}

TEST(SweepReport, GridPointsGetATable) {
  ScratchDir dir("report-grid");
  writeText(
      dir.path() / "grid.jsonl",
      R"({"index":0,"overrides":["seed=1"],"scenario":"g","seed":1,"metrics":{"dcm_est_rmse_m":0.002,"fell":false},"all_passed":true})"
      "\n"
      R"({"index":1,"overrides":["seed=2"],"scenario":"g","seed":2,"metrics":{"dcm_est_rmse_m":0.009,"fell":true},"all_passed":false})"
      "\n"
      R"({"index":2,"overrides":["seed=3"],"error":"MuJoCo warning: bad"})"
      "\n");
  const SweepReport r = writeSweepReport(dir.path(), dir.path() / "grid.jsonl");
  EXPECT_FALSE(r.capturability);
  EXPECT_TRUE(r.plots.empty());
  const std::string html = readText(r.html);
  EXPECT_NE(html.find("<tr class=\"pass\"><td>0</td><td><code>seed=1</code></td>"
                      "<td class=\"verdict\">PASS</td><td class=\"num\">0.002</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"verdict\">FAIL</td><td class=\"num\">0.009</td>"
                      "<td class=\"num\">true</td>"),
            std::string::npos);
  EXPECT_NE(html.find("ERROR: MuJoCo warning: bad"), std::string::npos);
}

TEST(SweepReport, MalformedLineNamesFileAndLine) {
  ScratchDir dir("report-sweep-bad");
  writeText(dir.path() / "s.jsonl", std::string(kCapturabilityLines[0]) + "\n{\"oops\n");
  try {
    writeSweepReport(dir.path(), dir.path() / "s.jsonl");
    ADD_FAILURE() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("s.jsonl:2: expected one JSON object per line"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

// ---- the page in a browser ----

/// Chromium, if installed (Debian package chromium; not needed by CI): $OWCOMM_CHROMIUM or
/// /usr/bin/chromium.
std::string chromium() {
  if (const char* env = std::getenv("OWCOMM_CHROMIUM"); env != nullptr && env[0] != '\0') {
    return env;
  }
  return fs::exists("/usr/bin/chromium") ? "/usr/bin/chromium" : "";
}

TEST(ReportInChromium, EveryImageAndTheVideoLoad) {
  if (chromium().empty()) {
    GTEST_SKIP() << "no /usr/bin/chromium (apt-get install chromium, or set OWCOMM_CHROMIUM); "
                    "docs/report.md has the check's result";
  }
  ScratchDir dir("report-chromium");
  writeRun(dir.path());
  // a real H.264 video from the renders encoder: 1 s of 160x120 frames at 10 fps
  try {
    VideoEncoder encoder(dir.path() / "video.mp4", 160, 120, 10.0);
    std::vector<std::uint8_t> frame(160 * 120 * 3);
    for (int k = 0; k < 10; ++k) {
      for (std::size_t p = 0; p < frame.size(); ++p) {
        frame[p] = static_cast<std::uint8_t>((p / 3 + 25 * static_cast<std::size_t>(k)) % 256);
      }
      encoder.writeFrame(frame.data());
    }
    encoder.finish();
  } catch (const RenderError& e) {
    GTEST_SKIP() << "cannot encode a test video: " << e.what();
  }
  writeRunReport(dir.path());
  const std::string check = std::string("sh ") + OWCOMM_REPORT_CHECK_SCRIPT + " '" +
                            (dir.path() / "report.html").string() + "' '" + chromium() + "'";
  const std::string result = test::runCommand(check + "; echo \"exit=$?\"");
  std::cout << check << "\n" << result;
  EXPECT_NE(result.find("\"images\":5,\"images_loaded\":5,\"broken\":[]"), std::string::npos)
      << result;
  EXPECT_NE(result.find("\"readyState\":4"), std::string::npos) << result;
  EXPECT_NE(result.find("\"duration\":1,\"width\":160,\"height\":120"), std::string::npos)
      << result;
  EXPECT_NE(result.find("\"ok\":true"), std::string::npos) << result;
  EXPECT_NE(result.find("exit=0"), std::string::npos) << result;

  // the check can fail: a missing plot is reported as broken
  fs::remove(dir.path() / "plots" / "cop.svg");
  const std::string broken = test::runCommand(check + "; echo \"exit=$?\"");
  EXPECT_NE(broken.find("\"broken\":[\"plots/cop.svg\"]"), std::string::npos) << broken;
  EXPECT_NE(broken.find("exit=1"), std::string::npos) << broken;
}

}  // namespace
}  // namespace ow::renders
