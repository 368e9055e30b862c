// A run's output folder, written as a whole: every file goes to a fresh staging folder beside it
// ("<DIR>.partial-<pid>") and publish() swaps that folder into place, so DIR holds either the
// previous run or the new one, complete, never a mix, whenever the process is killed (SIGKILL
// included). docs/scenarios.md ("Outputs") explains the choice.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ow::scenarios {

/// An output path that cannot be written (an existing file, a read-only folder, a folder holding
/// files that are not a run's …); raised before anything is simulated. `owcomm` exits 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True iff `name` is a file an owcomm run writes into its folder (timeseries.csv, summary.json,
/// trajectory.bin, support_polygon.csv, report.html, video.mp4, video.mp4.ffmpeg.log) or a
/// partial one of them ("*.partial").
bool isRunFileName(const std::string& name);

/// The folder of one run.
class RunFolder {
 public:
  /// Checks that `dir` can become a run's folder and creates the empty staging folder beside it
  /// (and DIR's missing parents); removes staging folders of DIR left by dead processes. Throws
  /// OutputError naming the path when DIR is an existing non-folder, a folder holding anything
  /// but an earlier run's files, "." / ".." / "/", or when its parent cannot be written.
  explicit RunFolder(const std::filesystem::path& dir);
  /// Without publish(): removes the staging folder and what it holds.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// The folder to write the run's files to until publish().
  const std::filesystem::path& staging() const noexcept { return staging_; }
  /// The run's folder (absolute, normalized).
  const std::filesystem::path& dir() const noexcept { return dir_; }

  /// Makes the staging folder the run's folder in one rename (an existing DIR is exchanged
  /// atomically, then its old files removed); throws OutputError if the rename fails.
  void publish();
  bool published() const noexcept { return published_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  bool published_ = false;
};

/// Checks, before a long computation, that a single output file can later be written at `path`
/// (its folder exists or can be created and is writable; `path` is not a folder); creates the
/// missing folders. Throws OutputError naming the path.
void checkOutputFile(const std::filesystem::path& path);

}  // namespace ow::scenarios
