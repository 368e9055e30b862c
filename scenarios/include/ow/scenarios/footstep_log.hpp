// footsteps.csv of a run that steps (a `walk:` or a `stepping:` scenario): one row per foot of the
// stance the steps start from, per planned footstep and per recovery step, with where the foot
// actually landed. The report draws them under the planned, true and estimated DCM paths, the
// video on the ground (docs/scenarios.md, *footsteps.csv*). Frames W, SI units.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "ow/scenarios/footsteps.hpp"

namespace ow::scenarios {

/// One footstep of a run.
struct FootstepRecord {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  /// "stance" (a sole where the steps began), "walk" (a footstep of the plan), "recovery" (a
  /// recovery step, its landing as last chosen)
  std::string kind;
  /// index within its kind (0-based)
  int index = 0;
  ow::walking::Side foot = ow::walking::Side::kLeft;
  /// planned lift-off and touchdown (s; NaN for a stance row)
  double lift_s = kNaN;
  double land_s = kNaN;
  /// planned sole centre and heading (a stance row: where the sole stood)
  ow::walking::FootPose plan;
  /// the foot landed (a stance row: true), when (s), and its true sole centre and heading then
  bool landed = false;
  double landed_s = kNaN;
  ow::walking::FootPose actual;
  /// the sole's half length and half width (m), to draw it
  double sole_half_length = 0.0;
  double sole_half_width = 0.0;
};

/// The columns of footsteps.csv, in file order (docs/scenarios.md lists them with their meaning).
const std::vector<std::string>& footstepColumns();

/// One CSV line (no newline) of `record`, in the order of footstepColumns().
std::string footstepLine(const FootstepRecord& record);

/// footsteps.csv's text: the header and a line per record.
std::string footstepsCsv(const std::vector<FootstepRecord>& records);

/// Writes footstepsCsv(records) to `path` atomically (AtomicFile).
void writeFootstepsCsv(const std::filesystem::path& path,
                       const std::vector<FootstepRecord>& records);

}  // namespace ow::scenarios
