#pragma once
// The footsteps of a run that stepped (RUN_DIR/footsteps.csv, written by the scenario runner:
// docs/scenarios.md, *footsteps.csv*) as the report and the video draw them: sole rectangles on
// the ground, where they were planned and where the feet landed. Frames W, SI units.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ow::renders {

/// One row of footsteps.csv.
struct Footprint {
  /// "stance" (where the steps began), "walk" (a footstep of the plan), "recovery" (a recovery
  /// step, as last chosen)
  std::string kind;
  bool left = true;
  /// planned sole centre (x, y) and heading (m, rad)
  std::array<double, 2> plan{};
  double plan_yaw = 0.0;
  /// the foot landed, and its true sole centre and heading then
  bool landed = false;
  std::array<double, 2> actual{};
  double actual_yaw = 0.0;
  /// the sole's half length and half width (m)
  double half_length = 0.0;
  double half_width = 0.0;
};

/// Largest footsteps.csv read (bytes, checked before reading) and most rows.
inline constexpr std::uintmax_t kMaxFootstepsBytes = 4u << 20;
inline constexpr std::size_t kMaxFootsteps = 20000;

/// Reads footsteps.csv by its column names (others ignored). Throws RenderError naming the file
/// and line: too large, a required column missing, a field that is not what the column holds,
/// more than kMaxFootsteps rows.
std::vector<Footprint> readFootstepsCsv(const std::filesystem::path& path);

/// The sole rectangle's corners (x, y), counter-clockwise, of a sole centred at `centre`, turned
/// by `yaw`, of half length `half_length` (along its heading) and half width `half_width`.
std::array<std::array<double, 2>, 4> footprintCorners(const std::array<double, 2>& centre,
                                                      double yaw, double half_length,
                                                      double half_width);

}  // namespace ow::renders
