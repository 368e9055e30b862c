# models: the project's humanoid. The MJCF is the single source of truth; the URDF the robot-side
# software reads is generated from it at build time by owcomm-mjcf2urdf.

# converter library (also linked by the tests, which feed it inline models), with the loader of
# MJCF files written for newer MuJoCo (mjcf_compat: owcomm inspect, the tests' third-party
# models); tinyxml (v1, urdfdom's parser) rewrites those
find_library(OWCOMM_TINYXML_LIBRARY tinyxml REQUIRED)
add_library(owcomm_mjcf_to_urdf STATIC tools/src/mjcf_to_urdf.cpp tools/src/mjcf_compat.cpp
            tools/src/urdf_import.cpp)
add_library(ow::mjcf_to_urdf ALIAS owcomm_mjcf_to_urdf)
target_include_directories(owcomm_mjcf_to_urdf PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tools/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(owcomm_mjcf_to_urdf PUBLIC mujoco::mujoco PRIVATE ${OWCOMM_TINYXML_LIBRARY}
                      ow::warnings)
target_compile_features(owcomm_mjcf_to_urdf PUBLIC cxx_std_20)

add_executable(owcomm-mjcf2urdf tools/mjcf_to_urdf.cpp)
target_link_libraries(owcomm-mjcf2urdf PRIVATE owcomm_mjcf_to_urdf ow::warnings)

# generated robot description: build/models/owcomm_humanoid.{urdf,xml}
set(_mjcf ${CMAKE_CURRENT_SOURCE_DIR}/owcomm_humanoid.xml)
set(_urdf ${CMAKE_BINARY_DIR}/models/owcomm_humanoid.urdf)
set(_mjcf_copy ${CMAKE_BINARY_DIR}/models/owcomm_humanoid.xml)
add_custom_command(
  OUTPUT ${_urdf}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/models
  COMMAND owcomm-mjcf2urdf ${_mjcf} ${_urdf}
  DEPENDS ${_mjcf} owcomm-mjcf2urdf
  COMMENT "Generating owcomm_humanoid.urdf from the MJCF"
  VERBATIM)
add_custom_command(
  OUTPUT ${_mjcf_copy}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_mjcf} ${_mjcf_copy}
  DEPENDS ${_mjcf}
  VERBATIM)
add_custom_target(owcomm_humanoid_urdf ALL DEPENDS ${_urdf} ${_mjcf_copy})

# paths for sibling directories (tests, sim, apps); depend on owcomm_humanoid_urdf to use the URDF
set(OWCOMM_HUMANOID_MJCF ${_mjcf} CACHE INTERNAL "owcomm humanoid MJCF (source tree)")
set(OWCOMM_HUMANOID_URDF ${_urdf} CACHE INTERNAL "owcomm humanoid URDF (generated, build tree)")
