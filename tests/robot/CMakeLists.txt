# owcomm-test-robot: the robot-side pipeline on its own (contacts, base attitude, leg odometry,
# the pipeline's policy and bad inputs) on an inline biped; no simulator.
add_executable(owcomm-test-robot
  test_com_offset.cpp
  test_contacts.cpp
  test_base_attitude.cpp
  test_leg_odometry.cpp
  test_robot_pipeline.cpp
)
target_link_libraries(owcomm-test-robot PRIVATE ow::robot GTest::gtest_main ow::warnings)
gtest_discover_tests(owcomm-test-robot)
