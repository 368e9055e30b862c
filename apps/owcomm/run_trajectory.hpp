// What a run records for rendering it later: per control tick the full qpos and the overlay
// quantities (true CoM and DCM, estimated DCM and its covariance, LIPM capture point, CoP, support
// polygon, push), streamed to DIR/trajectory.bin during the run (one record at a time), which
// `owcomm render DIR` turns into video.mp4. docs/rendering.md ("trajectory.bin") has the format.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ow/renders/video.hpp"
#include "ow/scenarios/atomic_file.hpp"
#include "ow/scenarios/scenario_spec.hpp"
#include "ow/sim/harness.hpp"

namespace ow::cli {

/// A recorded run: the model it simulated and one fixed-size record per tick.
struct RunTrajectory {
  /// first bytes of trajectory.bin
  static constexpr char kMagic[8] = {'O', 'W', 'T', 'R', 'A', 'J', '0', '1'};
  /// most support polygon vertices stored per sample (two rectangular soles have at most 8)
  static constexpr int kMaxPolygon = 16;
  /// doubles of a record besides t and qpos (see docs/rendering.md for the layout)
  static constexpr int kOverlayDoubles = 3 + 3 + 3 + 4 + 3 + 3 + 1 + 3 + 3 + 1 + 2 * kMaxPolygon;

  /// absolute path of the MJCF the run simulated
  std::string model_path;
  /// generalized coordinates per sample of that model
  int nq = 0;
  /// samples × recordSize() doubles
  std::vector<double> data;

  /// Doubles per record: t, qpos (nq), overlay.
  std::size_t recordSize() const { return 1 + static_cast<std::size_t>(nq) + kOverlayDoubles; }
  std::size_t samples() const { return nq > 0 ? data.size() / recordSize() : 0; }
};

/// the MJCF text a run simulated, beside its trajectory.bin (what `owcomm render` loads)
inline constexpr const char* kRunModelFile = "model.xml";

/// Streams a run's trajectory.bin from the runner's on_start / on_step hooks (RunOptions), one
/// record per tick, so its memory does not grow with the run. Pairs each tick's record (state at
/// t) with the qpos of the same time t: the qpos before the tick's integration, which the
/// previous hook call (or on_start) saw. The file appears under its name only on commit().
class TrajectoryRecorder {
 public:
  /// Remembers the scenario's pushes (body, point of application), the MJCF path and the file to
  /// write (`path`, through AtomicFile).
  TrajectoryRecorder(const ow::scenarios::ScenarioSpec& spec, std::filesystem::path model_path,
                     std::filesystem::path path);

  /// RunOptions::on_start: opens the file and writes its header, resolves the pushed bodies,
  /// keeps qpos(0) and the simulated MJCF text (written as model.xml beside the file).
  void start(const mjModel* m, const mjData* d, const std::string& model_text);
  /// RunOptions::on_step: appends the record of time r.t.
  void step(const ow::sim::StepRecord& r, const mjModel* m, const mjData* d);
  /// Writes the sample count into the header and makes the file and model.xml (the MJCF text the
  /// run simulated, which `owcomm render` loads) appear; throws std::runtime_error naming the
  /// file.
  void commit();

  /// Records written so far.
  std::uint64_t samples() const { return samples_; }
  /// The first support polygon with >= 3 vertices at t >= settle_s (W, m; empty if none).
  const std::vector<Eigen::Vector2d>& polygonAfterSettle() const { return polygon_after_settle_; }

 private:
  /// The push part of the overlay `o` (first push acting at r.t).
  void writePush(const ow::sim::StepRecord& r, const mjData* d, double* o);
  /// The support polygon part of the overlay `o`; keeps the first full one after settle_s.
  void writePolygon(const ow::sim::StepRecord& r, double* o);

  ow::scenarios::ScenarioSpec spec_;
  std::string model_path_;
  std::string model_text_;
  std::filesystem::path path_;
  std::optional<ow::scenarios::AtomicFile> file_;
  int nq_ = 0;
  std::uint64_t samples_ = 0;
  std::vector<double> record_;    // one record, reused
  std::vector<int> push_body_;    // MuJoCo body id per spec push (-1: unknown)
  std::vector<double> qpos_now_;  // qpos at the time of the next record
  double gravity_ = 9.81;         // |g| of the model (m/s²)
  std::vector<Eigen::Vector2d> polygon_after_settle_;
};

/// largest trajectory.bin `owcomm render DIR` reads (bytes): 600 s at 1 kHz of the project
/// humanoid take 0.4 GB; `render` holds the whole file in memory, so a longer run's is refused
inline constexpr std::uintmax_t kMaxTrajectoryFileBytes = std::uintmax_t{1} << 30;

/// Reads a trajectory.bin, its header's counts checked against the file's size before anything
/// is allocated for them; throws InputError naming the file and what was expected.
RunTrajectory readTrajectoryFile(const std::filesystem::path& path);

/// The renderer's input: qpos and FrameOverlay per sample (dcm_error = horizontal distance of the
/// estimated from the true DCM, m).
ow::renders::Trajectory toRenderTrajectory(const RunTrajectory& trajectory);

/// Writes the support polygon the report draws (docs/report.md) to path as "x,y" lines,
/// atomically: the one before the first push, else `after_settle` (TrajectoryRecorder's first
/// one with >= 3 vertices after settle_s); returns false (and writes nothing) when there is none.
bool writeSupportPolygonCsv(const std::filesystem::path& path,
                            const std::vector<Eigen::Vector2d>& before_push,
                            const std::vector<Eigen::Vector2d>& after_settle);

}  // namespace ow::cli
