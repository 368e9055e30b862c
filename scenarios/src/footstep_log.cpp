#include "ow/scenarios/footstep_log.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

#include "ow/scenarios/atomic_file.hpp"

namespace ow::scenarios {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

/// The schema, once: each column's name and how a record fills it.
struct Column {
  const char* name;
  std::function<std::string(const FootstepRecord&)> value;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"kind", [](const FootstepRecord& r) { return r.kind; }},
      {"index", [](const FootstepRecord& r) { return std::to_string(r.index); }},
      {"foot", [](const FootstepRecord& r) { return std::string(ow::walking::sideName(r.foot)); }},
      {"lift_s", [](const FootstepRecord& r) { return number(r.lift_s); }},
      {"land_s", [](const FootstepRecord& r) { return number(r.land_s); }},
      {"plan_x_m", [](const FootstepRecord& r) { return number(r.plan.position.x()); }},
      {"plan_y_m", [](const FootstepRecord& r) { return number(r.plan.position.y()); }},
      {"plan_yaw_rad", [](const FootstepRecord& r) { return number(r.plan.yaw); }},
      {"landed", [](const FootstepRecord& r) { return std::string(r.landed ? "1" : "0"); }},
      {"landed_s", [](const FootstepRecord& r) { return number(r.landed_s); }},
      {"landed_x_m",
       [](const FootstepRecord& r) { return number(r.landed ? r.actual.position.x() : r.kNaN); }},
      {"landed_y_m",
       [](const FootstepRecord& r) { return number(r.landed ? r.actual.position.y() : r.kNaN); }},
      {"landed_yaw_rad",
       [](const FootstepRecord& r) { return number(r.landed ? r.actual.yaw : r.kNaN); }},
      {"error_m",
       [](const FootstepRecord& r) {
         return number(r.landed ? (r.actual.position - r.plan.position).norm() : r.kNaN);
       }},
      {"sole_half_length_m", [](const FootstepRecord& r) { return number(r.sole_half_length); }},
      {"sole_half_width_m", [](const FootstepRecord& r) { return number(r.sole_half_width); }},
  };
  return c;
}

}  // namespace

const std::vector<std::string>& footstepColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Column& c : columns()) n.emplace_back(c.name);
    return n;
  }();
  return names;
}

std::string footstepLine(const FootstepRecord& record) {
  std::string line;
  for (const Column& c : columns()) {
    if (!line.empty()) line += ',';
    line += c.value(record);
  }
  return line;
}

std::string footstepsCsv(const std::vector<FootstepRecord>& records) {
  std::string text;
  for (const std::string& name : footstepColumns()) text += (text.empty() ? "" : ",") + name;
  text += '\n';
  for (const FootstepRecord& r : records) text += footstepLine(r) + '\n';
  return text;
}

void writeFootstepsCsv(const std::filesystem::path& path,
                       const std::vector<FootstepRecord>& records) {
  writeFileAtomically(path, footstepsCsv(records));
}

}  // namespace ow::scenarios
