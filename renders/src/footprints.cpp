#include "ow/renders/footprints.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string_view>

#include "ow/renders/render_error.hpp"
#include "plots.hpp"

namespace ow::renders {
namespace {

namespace fs = std::filesystem;
using detail::where;

/// The columns the drawing needs, in the order columnsOf() returns their indices.
constexpr std::array<const char*, 11> kNeeded{"kind",
                                              "foot",
                                              "plan_x_m",
                                              "plan_y_m",
                                              "plan_yaw_rad",
                                              "landed",
                                              "landed_x_m",
                                              "landed_y_m",
                                              "landed_yaw_rad",
                                              "sole_half_length_m",
                                              "sole_half_width_m"};
enum Needed { kKind, kFoot, kPlanX, kPlanY, kPlanYaw, kLanded, kX, kY, kYaw, kHalfL, kHalfW };

/// Index of each needed column among the header line's `names`.
std::array<std::size_t, kNeeded.size()> columnsOf(const std::vector<std::string_view>& names,
                                                  const std::string& header, const fs::path& path) {
  std::array<std::size_t, kNeeded.size()> at{};
  for (std::size_t k = 0; k < kNeeded.size(); ++k) {
    const auto it = std::find(names.begin(), names.end(), std::string_view(kNeeded[k]));
    if (it == names.end()) {
      throw RenderError(where(path, 1) + "expected a column '" + kNeeded[k] +
                        "' in the header, got '" + header + "'");
    }
    at[k] = static_cast<std::size_t>(it - names.begin());
  }
  return at;
}

/// The number in field `k` of `fields`; finite unless `allow_nan`.
double numberAt(const std::vector<std::string_view>& fields, std::size_t column, Needed k,
                bool allow_nan, const fs::path& path, std::size_t line) {
  double v = 0.0;
  if (!detail::parseNumber(fields[column], v) || std::isinf(v) || (std::isnan(v) && !allow_nan)) {
    throw RenderError(where(path, line) + "column '" + kNeeded[k] + "': expected " +
                      (allow_nan ? "a number or nan" : "a finite number") + ", got '" +
                      std::string(fields[column]) + "'");
  }
  return v;
}

/// One data line as a footprint.
Footprint parseFootprint(const std::string& text, const std::array<std::size_t, kNeeded.size()>& at,
                         std::size_t columns, const fs::path& path, std::size_t line) {
  std::vector<std::string_view> f;
  detail::splitFields(text, f);
  if (f.size() != columns) {
    throw RenderError(where(path, line) + "expected " + std::to_string(columns) + " fields, got " +
                      std::to_string(f.size()));
  }
  Footprint p;
  p.kind = std::string(f[at[kKind]]);
  if (p.kind != "stance" && p.kind != "walk" && p.kind != "recovery") {
    throw RenderError(where(path, line) +
                      "column 'kind': expected stance, walk or recovery, got '" + p.kind + "'");
  }
  const std::string_view foot = f[at[kFoot]];
  if (foot != "left" && foot != "right") {
    throw RenderError(where(path, line) + "column 'foot': expected left or right, got '" +
                      std::string(foot) + "'");
  }
  p.left = foot == "left";
  p.plan = {numberAt(f, at[kPlanX], kPlanX, false, path, line),
            numberAt(f, at[kPlanY], kPlanY, false, path, line)};
  p.plan_yaw = numberAt(f, at[kPlanYaw], kPlanYaw, false, path, line);
  const double landed = numberAt(f, at[kLanded], kLanded, false, path, line);
  if (landed != 0.0 && landed != 1.0) {
    throw RenderError(where(path, line) + "column 'landed': expected 0 or 1, got '" +
                      std::string(f[at[kLanded]]) + "'");
  }
  p.landed = landed == 1.0;
  p.actual = {numberAt(f, at[kX], kX, !p.landed, path, line),
              numberAt(f, at[kY], kY, !p.landed, path, line)};
  p.actual_yaw = numberAt(f, at[kYaw], kYaw, !p.landed, path, line);
  p.half_length = numberAt(f, at[kHalfL], kHalfL, false, path, line);
  p.half_width = numberAt(f, at[kHalfW], kHalfW, false, path, line);
  return p;
}

}  // namespace

std::vector<Footprint> readFootstepsCsv(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) throw RenderError(path.string() + ": cannot read (" + ec.message() + ")");
  if (bytes > kMaxFootstepsBytes) {
    throw RenderError(path.string() + ": " + std::to_string(bytes) + " bytes, expected at most " +
                      std::to_string(kMaxFootstepsBytes));
  }
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) throw RenderError(where(path, 1) + "expected a header line");
  std::vector<std::string_view> header;
  detail::splitFields(line, header);
  const auto at = columnsOf(header, line, path);
  const std::size_t columns = header.size();  // (header views `line`, read over below)
  std::vector<Footprint> out;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (out.size() == kMaxFootsteps) {
      throw RenderError(where(path, n) + "more than " + std::to_string(kMaxFootsteps) + " rows");
    }
    out.push_back(parseFootprint(line, at, columns, path, n));
  }
  return out;
}

std::array<std::array<double, 2>, 4> footprintCorners(const std::array<double, 2>& centre,
                                                      double yaw, double half_length,
                                                      double half_width) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  std::array<std::array<double, 2>, 4> out{};
  const std::array<std::array<double, 2>, 4> local{{{half_length, half_width},
                                                    {-half_length, half_width},
                                                    {-half_length, -half_width},
                                                    {half_length, -half_width}}};
  for (std::size_t k = 0; k < 4; ++k) {
    out[k] = {centre[0] + c * local[k][0] - s * local[k][1],
              centre[1] + s * local[k][0] + c * local[k][1]};
  }
  return out;
}

}  // namespace ow::renders
