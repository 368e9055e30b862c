# owcomm-test-scenarios: LIPM reference (and, as they land, the scenario loader, metrics and runner).
# One executable for the folder (link time is CI time); one source per line.
set(OWCOMM_SCENARIOS_TEST_SOURCES
  test_lipm.cpp
  test_capture_region.cpp
  test_step_recovery.cpp
  test_robot_compile.cpp
  test_walking.cpp
  test_walk_metrics.cpp
  test_centroidal.cpp
  test_scenario_loader.cpp
  test_scenario_schema.cpp
  test_input_limits.cpp
  test_metrics.cpp
  test_recovery.cpp
  test_outputs.cpp
  test_runner.cpp
  test_sweep.cpp
)

add_executable(owcomm-test-scenarios ${OWCOMM_SCENARIOS_TEST_SOURCES})
target_link_libraries(owcomm-test-scenarios PRIVATE ow::scenarios GTest::gtest_main ow::warnings)
gtest_discover_tests(owcomm-test-scenarios DISCOVERY_TIMEOUT 30)
# test_runner.cpp runs the MuJoCo harness on the shipped scenarios
target_compile_definitions(owcomm-test-scenarios PRIVATE OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(owcomm-test-scenarios owcomm_humanoid_urdf)

# owcomm run / sweep --out end to end through the binary: SIGKILL mid-run, stale files, unwritable
# folders, a non-UTF-8 scenario name, peak memory against duration (tests/scenarios/test_run_outputs.cpp)
if(TARGET owcomm)
  add_executable(owcomm-test-run-outputs test_run_outputs.cpp)
  target_link_libraries(owcomm-test-run-outputs PRIVATE GTest::gtest_main ow::warnings)
  target_compile_definitions(owcomm-test-run-outputs PRIVATE
    OWCOMM_BINARY="$<TARGET_FILE:owcomm>" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(owcomm-test-run-outputs owcomm)
  gtest_discover_tests(owcomm-test-run-outputs DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
endif()
