#pragma once
// Helpers shared by the rendering tests: models, a scratch folder, running ffprobe/ffmpeg.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mujoco_test_util.hpp"
#include "scratch_dir.hpp"

namespace ow::renders::test {

using ow::test::DataPtr;
using ow::test::loadXmlString;
using ow::test::ModelPtr;

/// A floor, one light, one grey box resting at the origin: nothing that could be mistaken for a
/// pure-coloured marker.
inline constexpr const char* kFloorXml = R"(
<mujoco>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".8 .8 .8" rgb2=".6 .6 .6"
             width="64" height="64"/>
    <material name="floor" texture="grid" texrepeat="4 4"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom type="plane" size="5 5 0.1" material="floor"/>
    <body pos="0 0 0.1">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" rgba=".5 .5 .5 1"/>
    </body>
  </worldbody>
</mujoco>)";

inline ModelPtr loadHumanoid() {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(OWCOMM_HUMANOID_MJCF, nullptr, error, sizeof(error)));
  EXPECT_TRUE(m) << OWCOMM_HUMANOID_MJCF << ": " << error;
  return m;
}

/// A fresh folder owcomm-renders-NAME-<pid> under the system temp folder, removed when the
/// object dies.
struct ScratchDir : ow::test::ScratchDir {
  explicit ScratchDir(const std::string& name) : ow::test::ScratchDir("owcomm-renders-" + name) {}
};

/// Standard output of a shell command (empty when it cannot run).
inline std::string runCommand(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

/// Value of "key=value" in ffprobe's default output, or "" when absent.
inline std::string probeValue(const std::string& probe, const std::string& key) {
  const std::string needle = key + "=";
  const std::size_t at = probe.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t end = probe.find('\n', at);
  return probe.substr(at + needle.size(), end - at - needle.size());
}

/// Writes an RGB image (rows top to bottom) as a binary PPM into $OWCOMM_RENDER_TEST_DUMP when
/// that variable names a folder, so a failing pixel test can be looked at; otherwise does nothing.
inline void dumpImage(const std::string& name, const std::uint8_t* rgb, int width, int height) {
  const char* dir = std::getenv("OWCOMM_RENDER_TEST_DUMP");
  if (dir == nullptr || dir[0] == '\0') return;
  FILE* f = std::fopen((std::filesystem::path(dir) / (name + ".ppm")).c_str(), "wb");
  if (f == nullptr) return;
  std::fprintf(f, "P6 %d %d 255\n", width, height);
  std::fwrite(rgb, 1, 3 * static_cast<std::size_t>(width) * height, f);
  std::fclose(f);
}

}  // namespace ow::renders::test
