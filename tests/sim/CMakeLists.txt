# Tests of the harness's synthetic sensor models (no MuJoCo world needed).
add_executable(owcomm-test-sim
  test_rng.cpp
  test_imu_allan.cpp
  test_imu_model.cpp
  test_encoder.cpp
  test_force_torque.cpp
  test_no_allocation.cpp
  test_world.cpp
  test_controller.cpp
  test_leg_ik.cpp
  test_walking_controller.cpp
  test_fault_injector.cpp
  test_harness.cpp
  test_base_attitude.cpp
  # test_no_allocation counts every allocation of the executable
  ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp
)
target_include_directories(owcomm-test-sim PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(owcomm-test-sim PRIVATE ow::sim GTest::gtest_main ow::warnings)
# the world/harness tests load the project humanoid (MJCF source, URDF generated at build time)
target_compile_definitions(owcomm-test-sim PRIVATE
  OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}" OWCOMM_HUMANOID_URDF="${OWCOMM_HUMANOID_URDF}"
  OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(owcomm-test-sim owcomm_humanoid_urdf)
gtest_discover_tests(owcomm-test-sim DISCOVERY_TIMEOUT 30)
