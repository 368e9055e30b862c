#include "ow/scenarios/outputs.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ow::scenarios {
namespace {

constexpr std::array<Source, 5> kComSources{Source::kTrue, Source::kEst, Source::kRaw, Source::kLpf,
                                            Source::kCmd};
constexpr std::array<Source, 7> kDcmSources{Source::kTrue, Source::kEst, Source::kRaw,
                                            Source::kLpf,  Source::kCmd, Source::kLipm,
                                            Source::kPlan};
constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
/// the integer columns at the end of the standard ones: status_est, status_cmd
constexpr std::size_t kStatusColumns = 2;

std::vector<std::string> makeColumns() {
  std::vector<std::string> c{"t"};
  for (Source s : kComSources) {
    for (const char* q : {"com", "comvel"}) {
      for (const char* a : kAxes) c.push_back(std::string(q) + "_" + name(s) + "_" + a);
    }
  }
  for (Source s : kDcmSources) {
    for (const char* a : kAxes) c.push_back(std::string("dcm_") + name(s) + "_" + a);
  }
  for (const char* a : {"x", "y"}) c.push_back(std::string("cop_true_") + a);
  for (const char* a : {"fx", "fy", "fz"}) c.push_back(std::string("push_") + a);
  for (const char* a : kAxes) c.push_back(std::string("dcm_est_var_") + a);
  for (const char* q : {"com_offset_est_", "com_offset_est_var_", "com_offset_true_"}) {
    for (const char* a : {"x", "y"}) c.push_back(std::string(q) + a);
  }
  // integers last: write(TimeseriesRow) formats the numbers above, then these
  for (Source s : {Source::kEst, Source::kCmd}) c.push_back(std::string("status_") + name(s));
  return c;
}

void appendNumber(std::string& line, double v, int precision) {
  if (std::isnan(v)) {
    line += "nan";
    return;
  }
  if (std::isinf(v)) {
    line += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[40];
  const auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  line.append(buf, ec == std::errc() ? end : buf);
}

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

const MetricInfo* catalogEntry(const std::string& metric) {
  for (const MetricInfo& m : metricCatalog()) {
    if (m.name == metric) return &m;
  }
  return nullptr;
}

/// A metric value as JSON: bool for boolean metrics, null for NaN / infinite.
nlohmann::ordered_json metricJson(const std::string& metric, double v) {
  const MetricInfo* info = catalogEntry(metric);
  if (info != nullptr && info->is_bool && !std::isnan(v)) return nlohmann::ordered_json(v != 0.0);
  return number(v);
}

}  // namespace

const char* name(Source source) {
  switch (source) {
    case Source::kTrue:
      return "true";
    case Source::kEst:
      return "est";
    case Source::kRaw:
      return "raw";
    case Source::kLpf:
      return "lpf";
    case Source::kCmd:
      return "cmd";
    case Source::kLipm:
      return "lipm";
    case Source::kPlan:
      return "plan";
  }
  return "?";
}

const std::vector<std::string>& timeseriesColumns() {
  static const std::vector<std::string> columns = makeColumns();
  return columns;
}

TimeseriesRow::TimeseriesRow() {
  for (auto& v : com) v.setConstant(kNaN);
  for (auto& v : comvel) v.setConstant(kNaN);
  for (auto& v : dcm) v.setConstant(kNaN);
}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, int precision)
    : TimeseriesWriter(path, timeseriesColumns(), precision) {}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path,
                                   std::vector<std::string> columns, int precision)
    : file_(path), columns_(std::move(columns)), precision_(precision) {
  if (precision_ < 1 || precision_ > 17) {
    throw std::invalid_argument("TimeseriesWriter: expected precision in [1, 17], got " +
                                std::to_string(precision_));
  }
  standard_ = columns_ == timeseriesColumns();
  // header
  line_.clear();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const std::string& c = columns_[i];
    if (c.empty() || c.find_first_of(",\"\n\r") != std::string::npos) {
      throw std::invalid_argument("TimeseriesWriter: bad column name '" + c + "'");
    }
    line_ += (i == 0 ? "" : ",") + c;
  }
  line_ += '\n';
  file_.write(line_);
  scratch_.reserve(columns_.size());
}

void TimeseriesWriter::writeRow(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("TimeseriesWriter: expected " + std::to_string(columns_.size()) +
                                " values, got " + std::to_string(values.size()));
  }
  formatValues(values);
  finishRow();
}

void TimeseriesWriter::formatValues(std::span<const double> values) {
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i != 0) line_ += ',';
    appendNumber(line_, values[i], precision_);
  }
}

void TimeseriesWriter::finishRow() {
  line_ += '\n';
  file_.write(line_);
  ++rows_;
}

void appendTimeseriesValues(const TimeseriesRow& row, std::vector<double>& out) {
  // in exactly the order of makeColumns()
  const auto push3 = [&](const Eigen::Vector3d& v) {
    out.insert(out.end(), v.data(), v.data() + 3);
  };
  out.push_back(row.t);
  for (std::size_t s = 0; s < kComSources.size(); ++s) {
    push3(row.com[s]);
    push3(row.comvel[s]);
  }
  for (const Eigen::Vector3d& v : row.dcm) push3(v);
  out.push_back(row.cop_true.x());
  out.push_back(row.cop_true.y());
  push3(row.push_force);
  push3(row.dcm_est_var);
  for (const Eigen::Vector2d* v :
       {&row.com_offset_est, &row.com_offset_est_var, &row.com_offset_true}) {
    out.push_back(v->x());
    out.push_back(v->y());
  }
  // the status bits last (a uint32 is exact in a double)
  out.push_back(static_cast<double>(row.status_est));
  out.push_back(static_cast<double>(row.status_cmd));
}

void TimeseriesWriter::write(const TimeseriesRow& row) {
  if (!standard_) throw std::logic_error("TimeseriesWriter: write(row) needs the standard columns");
  scratch_.clear();
  appendTimeseriesValues(row, scratch_);
  // the numbers, then the status bits exactly, as decimal integers (a double in %.9g would
  // round 2^30 and above)
  formatValues(std::span<const double>(scratch_).first(scratch_.size() - kStatusColumns));
  for (const std::uint32_t bits : {row.status_est, row.status_cmd}) {
    char buf[16];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, bits);
    line_ += ',';
    line_.append(buf, ec == std::errc() ? end : buf);
  }
  finishRow();
}

void TimeseriesWriter::commit() {
  file_.commit();
}

nlohmann::ordered_json summaryToJson(const Summary& summary) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["schema"] = "owcomm.summary/1";
  j["scenario"] = summary.scenario;
  j["seed"] = summary.seed;
  j["model"] = summary.model;

  // metrics: the catalogue first (null when absent), then any extra metric, sorted
  Json metrics = Json::object();
  for (const MetricInfo& m : metricCatalog()) {
    const auto it = summary.metrics.find(m.name);
    metrics[m.name] = it == summary.metrics.end() ? Json(nullptr) : metricJson(m.name, it->second);
  }
  for (const auto& [k, v] : summary.metrics) {
    if (!metrics.contains(k)) metrics[k] = metricJson(k, v);
  }
  j["metrics"] = metrics;

  Json expectations = Json::array();
  for (const ExpectationResult& r : summary.expectations) {
    Json e;
    e["metric"] = r.metric;
    e["op"] = toString(r.op);
    e["threshold"] = metricJson(r.metric, r.threshold);
    e["value"] = metricJson(r.metric, r.value);
    e["pass"] = r.pass;
    expectations.push_back(e);
  }
  j["expectations"] = expectations;
  j["all_passed"] = allPassed(summary.expectations);

  if (!summary.extra.is_object()) {
    throw std::invalid_argument("Summary.extra: expected a JSON object, got " +
                                std::string(summary.extra.type_name()));
  }
  for (const auto& [k, v] : summary.extra.items()) {
    if (j.contains(k)) {
      throw std::invalid_argument("Summary.extra: key '" + k + "' is reserved");
    }
    j[k] = v;
  }
  return j;
}

std::string jsonText(const nlohmann::ordered_json& json, int indent) {
  return json.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void writeSummaryJson(const std::filesystem::path& path, const Summary& summary) {
  const std::string text = jsonText(summaryToJson(summary), 2) + "\n";
  writeFileAtomically(path, text);
}

}  // namespace ow::scenarios
