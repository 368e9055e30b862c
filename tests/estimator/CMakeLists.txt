# owcomm-test-estimator: Kalman filter, χ² helpers, CoM process model, NEES/NIS consistency and
# the CoM estimator. One executable for the folder (link time is CI time); one source per line.
set(OWCOMM_ESTIMATOR_TEST_SOURCES
  test_kalman_filter.cpp
  test_chi_squared.cpp
  test_process_model.cpp
  test_consistency.cpp
  test_com_estimator.cpp
  test_rotation.cpp
  test_plausibility.cpp
)

add_executable(owcomm-test-estimator ${OWCOMM_ESTIMATOR_TEST_SOURCES})
target_link_libraries(owcomm-test-estimator PRIVATE ow::estimator ow::synthetic GTest::gtest_main
                      ow::warnings)
gtest_discover_tests(owcomm-test-estimator)

# update() allocates nothing: own executable, because it replaces the global operator new
add_executable(owcomm-test-estimator-noalloc test_no_alloc.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp)
target_include_directories(owcomm-test-estimator-noalloc PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(owcomm-test-estimator-noalloc PRIVATE ow::estimator ow::synthetic
                      GTest::gtest_main ow::warnings)
if(TARGET owcomm_robot)
  # ... and so does the whole robot-side pipeline, on the robot tests' inline biped
  target_link_libraries(owcomm-test-estimator-noalloc PRIVATE ow::robot)
  target_include_directories(owcomm-test-estimator-noalloc PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot)
  target_compile_definitions(owcomm-test-estimator-noalloc PRIVATE OWCOMM_TEST_ROBOT=1)
endif()
gtest_discover_tests(owcomm-test-estimator-noalloc)
