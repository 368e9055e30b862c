// Scenario files (YAML, yaml-cpp) → ScenarioSpec, with --set overrides applied to the YAML tree
// before validation, so an override is checked (and reported) exactly like the file.
//
// Every unknown key, wrong type, out-of-range value and YAML syntax error is a ScenarioError whose
// what() reads "SOURCE:LINE:COLUMN: KEY.PATH: expected WHAT, got WHAT" (1-based line and column);
// SOURCE is the file, or "<--set ARG>" for a value that came from an override, whose column then
// counts in ARG. Only the first error (in document order) is reported.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "ow/scenarios/scenario_spec.hpp"

namespace ow::scenarios {

/// A malformed scenario or override; what() is the full "SOURCE:LINE:COLUMN: ..." sentence.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One parsed --set argument "KEY.PATH=VALUE".
struct Override {
  /// the argument as given
  std::string text;
  /// the key path: segments separated by '.', each an optional map key followed by [N] indices,
  /// e.g. "pushes[0].impulse_ns", "estimator.accel_noise_density", "sensors.faults[1].joint"
  std::string path;
  /// the value, parsed later as YAML (scalar, [flow, sequence] or {flow: map})
  std::string value;
};

/// Splits "KEY.PATH=VALUE" at the first '='; throws ScenarioError ("<--set ARG>:1:1: ...") if there
/// is no '=' or the key path is malformed.
Override parseOverride(const std::string& text);

/// largest scenario file (bytes); the shipped ones have 0.5 to 0.9 KB, and yaml-cpp's tree of a
/// list takes some 240 times its text (docs/scenarios.md "Input limits")
inline constexpr std::uintmax_t kMaxScenarioFileBytes = std::uintmax_t{256} << 10;

/// Loads, overrides and validates the scenario file at `path`; the name defaults to the file stem.
/// Throws ScenarioError on the first problem, also when `path` is not a regular file, is empty
/// (no bytes or an empty YAML document) or larger than kMaxScenarioFileBytes (checked before
/// reading).
ScenarioSpec loadScenarioFile(const std::filesystem::path& path,
                              const std::vector<std::string>& overrides = {});

/// Same for YAML `text`; `source_name` stands in for the file name in errors and is the default
/// scenario name.
ScenarioSpec loadScenarioString(const std::string& text, const std::string& source_name,
                                const std::vector<std::string>& overrides = {});

}  // namespace ow::scenarios
