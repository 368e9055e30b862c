// What the MuJoCo cross-checks share: an mjData deleter (models come from ow::models, the loaders
// the harness uses).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace ow::test {

/// mjData deleter
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

}  // namespace ow::test
