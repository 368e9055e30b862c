#include "ow/renders/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ow/renders/render_error.hpp"

extern char** environ;

namespace ow::renders {
namespace {

std::string formatNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

/// The encoder's ends: the socket pair carrying the frames (ours, ffmpeg's stdin) and ffmpeg's
/// log.
struct EncoderFds {
  int ours = -1;
  int ffmpeg_stdin = -1;
  int log = -1;
};

/// Opens the socket pair and the log. ffmpeg reads raw frames from a socket: send(MSG_NOSIGNAL)
/// reports a dead reader as EPIPE instead of raising SIGPIPE in the whole process.
EncoderFds openEncoderFds(const std::filesystem::path& log) {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw RenderError(std::string("VideoEncoder: socketpair failed: ") + std::strerror(errno));
  }
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw RenderError("VideoEncoder: cannot write '" + log.string() + "': " + std::strerror(err));
  }
  return {fds[0], fds[1], log_fd};
}

/// The command: raw rgb24 frames in, H.264 (libx264, yuv420p) MP4 out.
std::vector<std::string> ffmpegArguments(const std::string& program, int width, int height,
                                         double fps, const EncoderSettings& settings,
                                         const std::filesystem::path& partial) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = formatNumber(fps);
  const std::string crf = std::to_string(settings.crf);
  return {program,      "-nostdin", "-hide_banner",
          "-loglevel",  "error",    "-y",
          "-f",         "rawvideo", "-pix_fmt",
          "rgb24",      "-s",       size,
          "-framerate", rate,       "-i",
          "pipe:0",     "-an",      "-c:v",
          "libx264",    "-preset",  settings.preset,
          "-crf",       crf,        "-pix_fmt",
          "yuv420p",    "-r",       rate,
          "-f",         "mp4",      partial.string()};
}

/// Starts ffmpeg with `args`, stdin from fds.ffmpeg_stdin and stdout and stderr into the log,
/// and closes our copies of those two; on failure closes fds.ours too, removes the log and
/// throws, naming the program and its Debian package.
pid_t spawnFfmpeg(std::vector<std::string> args, const EncoderFds& fds,
                  const std::filesystem::path& log) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds.ffmpeg_stdin, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds.log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds.log, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args.front().c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds.ffmpeg_stdin);
  ::close(fds.log);
  if (rc != 0) {
    ::close(fds.ours);
    std::error_code ec;
    std::filesystem::remove(log, ec);
    throw RenderError("video encoding needs ffmpeg (Debian package ffmpeg): cannot run '" +
                      args.front() + "': " + std::strerror(rc) + " (set " + kFfmpegEnv +
                      " to its path if it is installed elsewhere)");
  }
  return pid;
}

}  // namespace

std::string ffmpegProgram(const EncoderSettings& settings) {
  if (!settings.ffmpeg.empty()) return settings.ffmpeg;
  const char* env = std::getenv(kFfmpegEnv);
  return (env != nullptr && env[0] != '\0') ? std::string(env) : std::string("ffmpeg");
}

VideoEncoder::VideoEncoder(std::filesystem::path output, int width, int height, double fps,
                           const EncoderSettings& settings)
    : output_(std::move(output)) {
  // the frame format: even positive width and height (yuv420p), positive rate
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0 || !(fps > 0.0)) {
    throw RenderError(
        "VideoEncoder: expected even positive width and height (yuv420p) and "
        "positive fps, got " +
        std::to_string(width) + "x" + std::to_string(height) + " at " + formatNumber(fps) + " fps");
  }
  frame_bytes_ = 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  partial_ = output_;
  partial_ += ".partial";
  log_ = output_;
  log_ += ".ffmpeg.log";
  // no stale video from an earlier run may survive a failure of this one
  std::error_code ec;
  std::filesystem::remove(output_, ec);
  std::filesystem::remove(partial_, ec);
  // the frames' socket pair and ffmpeg's log
  const EncoderFds fds = openEncoderFds(log_);
  // ffmpeg, reading raw frames from the socket and writing the MP4 to the partial file
  const std::string program = ffmpegProgram(settings);
  pid_ = spawnFfmpeg(ffmpegArguments(program, width, height, fps, settings, partial_), fds, log_);
  socket_ = fds.ours;
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) abort();
}

void VideoEncoder::abort() noexcept {
  if (socket_ >= 0) {
    ::close(socket_);
    socket_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

std::string VideoEncoder::logTail() const {
  std::ifstream in(log_);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  constexpr std::size_t kTail = 600;
  if (s.size() > kTail) s = "..." + s.substr(s.size() - kTail);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? std::string("(ffmpeg printed nothing)") : s;
}

void VideoEncoder::writeFrame(const std::uint8_t* rgb) {
  if (finished_ || socket_ < 0) throw RenderError("VideoEncoder: writeFrame after finish");
  std::size_t sent = 0;
  while (sent < frame_bytes_) {
    const ssize_t n = ::send(socket_, rgb + sent, frame_bytes_ - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      abort();
      throw RenderError("ffmpeg stopped reading at frame " + std::to_string(frames_) + " (" +
                        std::strerror(err) + "); its log '" + log_.string() + "': " + logTail());
    }
    sent += static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  // end of input, then wait for ffmpeg to write the trailer
  ::close(socket_);
  socket_ = -1;
  int status = 0;
  pid_t r = -1;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  pid_ = -1;
  const bool ok = r > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::error_code ec;
  if (!ok || !std::filesystem::exists(partial_, ec)) {
    const std::string why =
        !ok ? (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                 : std::string("killed by a signal"))
            : std::string("no output file");
    std::filesystem::remove(partial_, ec);
    throw RenderError("ffmpeg failed (" + why + ") encoding '" + output_.string() + "'; its log '" +
                      log_.string() + "': " + logTail());
  }

  // the finished video appears under its name in one step
  std::filesystem::rename(partial_, output_, ec);
  if (ec) {
    std::filesystem::remove(partial_, ec);
    throw RenderError("cannot rename '" + partial_.string() + "' to '" + output_.string() +
                      "': " + ec.message());
  }
  finished_ = true;
  std::filesystem::remove(log_, ec);
}

}  // namespace ow::renders
