// Loading MJCF files written for newer MuJoCo, or shipped without their meshes, into MuJoCo 2.2.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace ow::models {

/// An MJCF file MuJoCo 2.2 cannot load, even as a compatible copy; what() names the file.
class MjcfLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Deletes an mjModel (mj_deleteModel).
struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

/// Returns the MJCF text of `path` made loadable by MuJoCo 2.2:
///  - mesh assets whose files are missing are removed, with the geoms that use them (masses
///    from <inertial> are unaffected; a body whose mass came from such a geom loses it);
///  - a joint's actuatorfrcrange (MuJoCo >= 2.3: clamps the force of the joint's actuators) is
///    moved onto the joint's actuator as forcelimited="true" forcerange = range / gear, when
///    exactly one actuator drives the joint and names no forcerange of its own (class defaults
///    are not consulted); otherwise, and actuatorfrclimited always, the attribute is dropped;
///  - compiler autolimits="true" (the default since 2.3) is set unless the file sets it.
/// Every change is appended to `changes` as a sentence. Throws MjcfLoadError with file:line if
/// the XML does not parse or the root is not <mujoco>.
std::string mujoco22Compatible(const std::string& path, std::vector<std::string>& changes);

/// Loads the MJCF file `path` with mj_loadXML. If MuJoCo 2.2 refuses it, loads once more the
/// mujoco22Compatible text (from memory, through a MuJoCo VFS under the file's own name, so
/// meshdir and includes resolve from the file's folder and nothing is written to disk), and
/// appends to `notes` why the file did not load as is and every change made. Compiler warnings
/// of a successful load are not reported. Throws MjcfLoadError naming the file and MuJoCo's
/// first error if neither loads.
MjModelPtr loadMjcfCompatible(const std::filesystem::path& path, std::vector<std::string>& notes);

/// The MJCF text MuJoCo 2.2 loads for `path`: the file's own when it loads as is, else its
/// mujoco22Compatible copy (the reasons and changes appended to `notes`, as loadMjcfCompatible).
/// Throws MjcfLoadError as loadMjcfCompatible.
std::string loadableMjcfText(const std::filesystem::path& path, std::vector<std::string>& notes);

/// One change a robot description makes to its model (what the model lacks and the harness
/// needs: a box sole, an F/T site and its sensors, an IMU's sensors, reflected rotor inertia).
struct MjcfEdit {
  enum class Kind {
    kAddToBody,         ///< `xml` (one element) appended to the body named `body`
    kAddSensor,         ///< `xml` (one sensor element) appended to <sensor> (made if missing)
    kAddKeyframe,       ///< `xml` (one <key>) appended to <keyframe> (made if missing)
    kAddContact,        ///< `xml` (one <exclude> or <pair>) appended to <contact> (made if missing)
    kNoBodyCollisions,  ///< every geom of `body` gets contype = conaffinity = 0
    kJointArmature,     ///< every hinge without an armature attribute gets armature = `value`
  };
  Kind kind = Kind::kAddToBody;
  std::string body;
  std::string xml;
  double value = 0.0;
};

/// `text` (an MJCF document) with `edits` applied, in order. Throws MjcfLoadError naming `path`
/// and the edit if a body does not exist or an element does not parse.
std::string editedMjcf(const std::filesystem::path& path, const std::string& text,
                       const std::vector<MjcfEdit>& edits);

/// The MJCF text the harness simulates for the model file `path` (an MJCF, or a URDF through
/// simulationMjcfFromUrdf) with a robot description's `edits`: loadableMjcfText, edited. Throws
/// MjcfLoadError as loadableMjcfText and editedMjcf.
std::string simulationText(const std::filesystem::path& path, const std::vector<MjcfEdit>& edits,
                           std::vector<std::string>& notes);

/// Compiles the MJCF `text` standing for the file `path` (meshdir and includes resolve from the
/// file's folder; nothing is written to disk). Throws MjcfLoadError with MuJoCo's reason.
MjModelPtr loadMjcfText(const std::filesystem::path& path, const std::string& text);

}  // namespace ow::models
