// Outputs of a run in its folder: timeseries.csv (one row per control tick, columns named
// <quantity>_<source>_<axis>) and summary.json (scenario, seed, model, metrics, expectations).
// Both are written through AtomicFile. docs/scenarios.md lists every column and key.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/metrics.hpp"

namespace ow::scenarios {

/// Where a CoM / DCM signal comes from; the column names use name().
enum class Source {
  kTrue,  ///< simulator ground truth
  kEst,   ///< the CoMM estimate (real robot instance)
  kRaw,   ///< kinematics of the measured joints, unfiltered
  kLpf,   ///< low-pass baseline (kinematic velocity through Butterworth2)
  kCmd,   ///< the CoMM on the commanded joints
  kLipm,  ///< analytic LIPM reference (DCM only)
  kPlan,  ///< the walking controller's reference ξ_ref: a walk's plan or a recovery step's (DCM
          ///< only; nan while no walk or step is tracked)
};

/// Column spelling of a source: true, est, raw, lpf, cmd, lipm, plan.
const char* name(Source source);

/// The standard timeseries.csv columns, in file order: t; com_S_A, comvel_S_A for S in true, est,
/// raw, lpf, cmd (A in x, y, z); dcm_S_A for S in true, est, raw, lpf, cmd, lipm, plan;
/// cop_true_x/y; push_fx/fy/fz; dcm_est_var_x/y/z; com_offset_est_x/y, com_offset_est_var_x/y,
/// com_offset_true_x/y; status_est, status_cmd (integers: the CoMMs' UpdateStatus
/// bits).
const std::vector<std::string>& timeseriesColumns();

/// One row of the standard columns; every value starts as NaN ("nan" in the file = not available).
struct TimeseriesRow {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  /// simulation time (s)
  double t = kNaN;
  /// CoM position in W (m), indexed by Source kTrue..kCmd
  std::array<Eigen::Vector3d, 5> com;
  /// CoM velocity in W (m/s), indexed by Source kTrue..kCmd
  std::array<Eigen::Vector3d, 5> comvel;
  /// DCM ξ = c + b ċ in W (m), indexed by Source kTrue..kPlan
  std::array<Eigen::Vector3d, 7> dcm;
  /// true centre of pressure in W, x and y (m)
  Eigen::Vector2d cop_true = Eigen::Vector2d::Constant(kNaN);
  /// total external push force in W (N)
  Eigen::Vector3d push_force = Eigen::Vector3d::Constant(kNaN);
  /// diagonal of the estimated DCM covariance in W (m²)
  Eigen::Vector3d dcm_est_var = Eigen::Vector3d::Constant(kNaN);
  /// the real robot's CoM offset in W (x, y): estimated (m), its variance (m²), the true one (m)
  Eigen::Vector2d com_offset_est = Eigen::Vector2d::Constant(kNaN);
  Eigen::Vector2d com_offset_est_var = Eigen::Vector2d::Constant(kNaN);
  Eigen::Vector2d com_offset_true = Eigen::Vector2d::Constant(kNaN);
  /// the tick's ow::UpdateStatus bits of the real robot's CoMM (est) and of the commanded
  /// robot's (cmd), written as decimal integers (docs/scenarios.md, "Status flags")
  std::uint32_t status_est = 0;
  std::uint32_t status_cmd = 0;

  TimeseriesRow();
  Eigen::Vector3d& comOf(Source s) { return com.at(static_cast<std::size_t>(s)); }
  Eigen::Vector3d& comvelOf(Source s) { return comvel.at(static_cast<std::size_t>(s)); }
  Eigen::Vector3d& dcmOf(Source s) { return dcm.at(static_cast<std::size_t>(s)); }
};

/// Appends the values of `row` to `out` in the order of timeseriesColumns() (what one CSV line
/// holds, the status bits as doubles, exact; the Python binding's data frame takes them from
/// here too).
void appendTimeseriesValues(const TimeseriesRow& row, std::vector<double>& out);

/// Streams a CSV file row by row (header first), numbers in %.{precision}g (the status columns of
/// write(TimeseriesRow) as integers); the file appears under its name only on commit().
class TimeseriesWriter {
 public:
  /// Writer of the standard columns at `path`.
  explicit TimeseriesWriter(const std::filesystem::path& path, int precision = 9);
  /// Writer of custom `columns` (names must be non-empty, without commas or quotes).
  TimeseriesWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                   int precision = 9);

  /// Appends one row; throws std::invalid_argument unless values.size() == columns().size().
  void writeRow(std::span<const double> values);
  /// Appends one row of the standard columns; throws std::logic_error for a custom writer.
  void write(const TimeseriesRow& row);
  /// Makes the file appear under its final name (see AtomicFile::commit()).
  void commit();

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  std::size_t rows() const noexcept { return rows_; }

 private:
  AtomicFile file_;
  std::vector<std::string> columns_;
  int precision_;
  bool standard_;
  std::size_t rows_ = 0;
  /// line_ = the values, comma-separated (no newline)
  void formatValues(std::span<const double> values);
  /// line_ + newline to the file; one more row
  void finishRow();
  std::string line_;             ///< reused line buffer
  std::vector<double> scratch_;  ///< reused row buffer for write(TimeseriesRow)
};

/// Everything summary.json holds.
struct Summary {
  /// scenario name
  std::string scenario;
  std::uint64_t seed = 0;
  /// MJCF path used
  std::string model;
  /// metric values; every catalog metric is written (null when absent or NaN), then the rest
  MetricValues metrics;
  std::vector<ExpectationResult> expectations;
  /// free-form fields merged at the top level (must be an object; may not reuse a reserved key)
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();
};

/// The JSON document of `summary` (keys: schema, scenario, seed, model, metrics, expectations,
/// all_passed, then extra); throws std::invalid_argument if extra clashes with a reserved key.
nlohmann::ordered_json summaryToJson(const Summary& summary);

/// The text of `json` (indented by `indent`, one line if negative) with every byte sequence of its
/// strings that is not valid UTF-8 replaced by U+FFFD: names and paths come from the file system
/// (a scenario file named in Latin-1), and JSON must be UTF-8. Never throws for encoding.
std::string jsonText(const nlohmann::ordered_json& json, int indent = -1);

/// Writes jsonText(summaryToJson(summary), 2) to `path` atomically.
void writeSummaryJson(const std::filesystem::path& path, const Summary& summary);

}  // namespace ow::scenarios
