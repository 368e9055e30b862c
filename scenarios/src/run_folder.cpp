#include "ow/scenarios/run_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace ow::scenarios {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 9> kRunFiles{
    "timeseries.csv", "summary.json",        "trajectory.bin",
    "model.xml",      "support_polygon.csv", "footsteps.csv",
    "report.html",    "video.mp4",           "video.mp4.ffmpeg.log",
};

[[noreturn]] void fail(const fs::path& p, const std::string& what) {
  throw OutputError(p.string() + ": " + what);
}

/// `dir` absolute and normalized, without a trailing separator; "." / ".." / "/" refused.
fs::path normalizedFolder(const fs::path& dir) {
  if (dir.empty()) fail(dir, "expected an output folder, got an empty path");
  fs::path p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == ".." || p == p.root_path()) {
    fail(dir, "expected a folder of its own for the run, got '" + dir.string() + "'");
  }
  return p;
}

/// True iff `name` is a file the report leaves in the run's plots/ folder (renders/src/report.cpp).
bool isPlotFileName(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  return ext == ".svg" || ext == ".axes" || ext == ".dat" || ext == ".gp" || ext == ".log" ||
         ext == ".partial";
}

/// The first entry of `dir` (a run's folder, or with `plots` its plots/ folder) that is not a
/// run's: a file of isRunFileName, the report's plots/ folder of plot files; empty if none.
std::string foreignEntry(const fs::path& dir, bool plots = false) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && (plots ? isPlotFileName(name) : isRunFileName(name))) continue;
    if (!plots && name == "plots" && e.is_directory() && !e.is_symlink()) {
      const std::string inner = foreignEntry(e.path(), true);
      if (inner.empty()) continue;
      return "plots/" + inner;
    }
    return name;
  }
  if (ec) fail(dir, "cannot list the folder: " + ec.message());
  return "";
}

/// Throws unless `dir` is absent, or a folder holding an earlier run's files only.
void checkReplaceable(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) {
    fail(dir, "expected an output folder, got an existing " +
                  std::string(fs::is_symlink(st) ? "symbolic link" : "file that is not a folder"));
  }
  const std::string foreign = foreignEntry(dir);
  if (!foreign.empty()) {
    fail(dir, "holds '" + foreign +
                  "', which is not a file of an owcomm run; a run replaces its folder as a whole, "
                  "so choose a new folder or an empty one");
  }
}

/// Removes staging folders of `dir` whose process has ended ("<name>.partial-<pid>").
void removeDeadStagings(const fs::path& dir) {
  const std::string prefix = dir.filename().string() + ".partial-";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !e.is_directory()) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive
    std::error_code rm;
    fs::remove_all(e.path(), rm);
  }
}

/// Removes the run files in `folder`, then the folder if it is empty (best effort).
void removeRunFiles(const fs::path& folder) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name == "plots" && e.is_directory() && !e.is_symlink()) {
      for (const fs::directory_entry& p : fs::directory_iterator(e.path(), ec)) {
        if (isPlotFileName(p.path().filename().string())) fs::remove(p.path(), ec);
      }
      fs::remove(e.path(), ec);
    } else if (isRunFileName(name)) {
      fs::remove(e.path(), ec);
    }
  }
  fs::remove(folder, ec);  // only if empty
}

}  // namespace

bool isRunFileName(const std::string& name) {
  std::string base = name;
  constexpr std::string_view kPartial = ".partial";
  if (base.size() > kPartial.size() && base.ends_with(kPartial)) {
    base.resize(base.size() - kPartial.size());
  }
  for (const char* f : kRunFiles) {
    if (base == f) return true;
  }
  return false;
}

RunFolder::RunFolder(const fs::path& dir) : dir_(normalizedFolder(dir)) {
  checkReplaceable(dir_);
  std::error_code ec;
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) fail(dir_.parent_path(), "cannot create the folder: " + ec.message());
  if (::access(dir_.parent_path().c_str(), W_OK | X_OK) != 0) {
    fail(dir_.parent_path(), std::string("cannot write into the folder: ") + std::strerror(errno));
  }
  if (fs::exists(dir_) && ::access(dir_.c_str(), W_OK | X_OK) != 0) {
    fail(dir_, std::string("cannot replace the folder: ") + std::strerror(errno));
  }
  removeDeadStagings(dir_);
  staging_ = dir_;
  staging_ += ".partial-" + std::to_string(::getpid());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    fail(staging_, "cannot create the staging folder: " + ec.message());
  }
}

RunFolder::~RunFolder() {
  if (published_ || staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunFolder::publish() {
  if (published_) return;
  checkReplaceable(dir_);  // nothing foreign appeared in DIR meanwhile
  // a new DIR: one rename; an existing one: exchanged atomically, its old files removed after
  if (::rename(staging_.c_str(), dir_.c_str()) != 0) {
    if (errno != EEXIST && errno != ENOTEMPTY) {
      fail(dir_, "cannot rename " + staging_.string() + " to it: " + std::strerror(errno));
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
      // no atomic exchange on this file system: move the old run aside first
      fs::path old = dir_;
      old += ".old-" + std::to_string(::getpid());
      if (::rename(dir_.c_str(), old.c_str()) != 0 ||
          ::rename(staging_.c_str(), dir_.c_str()) != 0) {
        fail(dir_, "cannot replace the folder: " + std::string(std::strerror(errno)));
      }
      removeRunFiles(old);
    } else {
      removeRunFiles(staging_);  // now the old run's files
    }
  }
  published_ = true;
}

void checkOutputFile(const fs::path& path) {
  if (path.empty() || !path.has_filename()) fail(path, "expected an output file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail(path, "expected an output file, got a folder");
  const fs::path parent = fs::absolute(path).parent_path();
  fs::create_directories(parent, ec);
  if (ec) fail(parent, "cannot create the folder: " + ec.message());
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    fail(parent, std::string("cannot write into the folder: ") + std::strerror(errno));
  }
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    fail(path, "expected a regular output file, got another kind of file");
  }
}

}  // namespace ow::scenarios
