// A simulation model for a robot described by a URDF alone: MuJoCo's URDF importer, plus what a
// URDF does not describe and the harness needs (a floor, a floating base, motors, something to
// draw when the meshes are not shipped).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ow::models {

/// Name of the floor plane geom simulationMjcfFromUrdf adds.
inline constexpr const char* kUrdfFloorGeom = "floor";

/// true if the file `path` is a URDF (its root element is <robot>; false if it does not parse).
bool isUrdfFile(const std::filesystem::path& path);

/// The MJCF text of a standing simulation model for the URDF file `path`:
///  - its <visual>, <collision> and <mujoco> elements removed (meshes are not loaded; a robot
///    description gives the soles as boxes), a free joint from the world to the root link (else
///    MuJoCo fuses the root link into the world and drops its mass), compiled by MuJoCo's URDF
///    importer (links on fixed joints fused into their parents, as it does);
///  - a floor plane `floor` and a light in the world;
///  - one motor per revolute joint (gear 1; ctrlrange = ± the URDF's `<limit effort>` when > 0);
///  - per body with mass, a box with the body's principal inertia (same mass and moments): group
///    1, no mass (the body's is its URDF inertial's), colliding with the other bodies' boxes
///    (contype = conaffinity = 2: not with the floor or a sole), so limbs cannot pass through
///    each other (a robot description's compile excludes the pairs that touch in its posture).
/// Every change is appended to `notes` as a sentence. Throws MjcfLoadError naming the file (and
/// line, for XML errors) if the URDF does not parse, has no single root link, or MuJoCo refuses it.
std::string simulationMjcfFromUrdf(const std::filesystem::path& path,
                                   std::vector<std::string>& notes);

}  // namespace ow::models
