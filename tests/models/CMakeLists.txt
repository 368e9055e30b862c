# owcomm-test-models: the humanoid MJCF, the MJCF -> URDF generator and the generated URDF.
if(NOT TARGET mujoco::mujoco OR NOT TARGET owcomm_mjcf_to_urdf)
  return()
endif()

add_executable(owcomm-test-models
  test_humanoid_model.cpp
  test_mjcf_to_urdf.cpp
  test_generated_urdf.cpp
  test_mjcf_edits.cpp
  test_urdf_import.cpp)
target_link_libraries(owcomm-test-models PRIVATE
  owcomm_mjcf_to_urdf mujoco::mujoco GTest::gtest_main ow::warnings)
target_compile_definitions(owcomm-test-models PRIVATE
  OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}"
  OWCOMM_HUMANOID_URDF="${OWCOMM_HUMANOID_URDF}"
  OWCOMM_MJCF2URDF_EXE="$<TARGET_FILE:owcomm-mjcf2urdf>")
add_dependencies(owcomm-test-models owcomm_humanoid_urdf)

# the converter's URDF read by the robot-side kinematics, against MuJoCo: on an inline model,
# MuJoCo's sample humanoid (Debian package libmujoco-samples; empty path: the test skips) and the
# third-party G1 in ../shared (skips where absent)
if(TARGET owcomm_kinematics)
  find_file(OWCOMM_MUJOCO_SAMPLE_HUMANOID humanoid.xml
    PATHS /usr/share/mujoco/model/humanoid /usr/local/share/mujoco/model/humanoid
    NO_DEFAULT_PATH DOC "MuJoCo's sample humanoid.xml (libmujoco-samples), for the tests")
  set(_humanoid "")
  if(OWCOMM_MUJOCO_SAMPLE_HUMANOID)
    set(_humanoid ${OWCOMM_MUJOCO_SAMPLE_HUMANOID})
  else()
    message(STATUS "MuJoCo's sample humanoid.xml not found (libmujoco-samples): its test skips")
  endif()
  target_sources(owcomm-test-models PRIVATE test_converted_kinematics.cpp)
  target_link_libraries(owcomm-test-models PRIVATE ow::kinematics)
  target_compile_definitions(owcomm-test-models PRIVATE
    OWCOMM_MUJOCO_SAMPLE_HUMANOID="${_humanoid}"
    OWCOMM_SHARED_DIR="${OWCOMM_SHARED_DIR}")
endif()

# the URDF validity check uses urdfdom, the parser the robot-side kinematics uses
find_package(urdfdom QUIET)
if(urdfdom_FOUND)
  target_link_libraries(owcomm-test-models PRIVATE urdfdom::urdfdom_model)
  target_include_directories(owcomm-test-models PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_compile_definitions(owcomm-test-models PRIVATE OWCOMM_HAVE_URDFDOM=1)
endif()

gtest_discover_tests(owcomm-test-models DISCOVERY_TIMEOUT 30)
