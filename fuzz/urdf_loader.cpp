// libFuzzer target: the robot side's URDF loader (ow::loadUrdfString, estimator/src/kinematics)
// on arbitrary text. Asserted: it returns a model or throws ow::ModelLoadError (any other
// exception, a crash or a sanitizer report is a finding); in the full mode (OWCOMM_FUZZ_MODE,
// fuzz_support.hpp) also: a model it returns has a finite, non-negative total mass, and its CoM at
// the zero configuration is finite when that mass is positive.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "ow/estimator/kinematics/center_of_mass.hpp"
#include "ow/estimator/kinematics/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const ow::RobotModel model = ow::loadUrdfString(xml, "fuzz.urdf");
    if (ow::fuzz::mode() == ow::fuzz::Mode::kLoad) return 0;
    ow::fuzz::check(std::isfinite(model.total_mass) && model.total_mass >= 0.0, 0,
                    "a loaded model's total mass is not finite and non-negative");
    if (model.total_mass > 0.0) {
      ow::KinematicsData kin(model);
      const Eigen::Vector3d c = ow::centerOfMass(model, kin, Eigen::Matrix4d::Identity(),
                                                 Eigen::VectorXd::Zero(model.nq()));
      ow::fuzz::check(c.allFinite(), 0, "a loaded model's CoM at q = 0 is not finite");
    }
  } catch (const ow::ModelLoadError&) {
    // the documented answer to a malformed description
  }
  return 0;
}
