// A shell command run from a test with its exit code, stdout and stderr (the CLI tests of
// tests/apps and tests/renders run owcomm this way).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ow::test {

/// Exit code (-1 if killed by a signal), stdout and stderr of one command.
struct CommandResult {
  int code = -1;
  std::string out, err;
};

/// The whole content of the file at `p` ("" if it cannot be read).
inline std::string readTextFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs the shell command `command` with stdout and stderr sent to files in `dir` (which must
/// exist), then reads them back.
inline CommandResult runCaptured(const std::string& command, const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string line = command + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(line.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readTextFile(out);
  r.err = readTextFile(err);
  return r;
}

/// The owcomm under test: $OWCOMM_UNDER_TEST if set (to run a suite against another build),
/// else `built`, this build's.
inline std::string owcommUnderTest(const char* built) {
  const char* env = std::getenv("OWCOMM_UNDER_TEST");
  return env != nullptr && *env != '\0' ? env : built;
}

}  // namespace ow::test
