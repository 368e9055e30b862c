// MuJoCo models and data owned by unique_ptr, and models compiled from an inline MJCF string.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>

namespace ow::test {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// The model of the MJCF text `xml` through a virtual file (null, and a test failure naming
/// MuJoCo's message, if it does not compile).
inline ModelPtr loadXmlString(const char* xml) {
  char error[1000] = "";
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const std::size_t size = std::strlen(xml);
  mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(size));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml, size);
  ModelPtr m(mj_loadXML("model.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  EXPECT_TRUE(m) << error;
  return m;
}

}  // namespace ow::test
