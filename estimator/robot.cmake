# The robot side as one pipeline (ow::robot): foot contacts from the ankle F/T sensors, the fused
# base attitude, the stance-anchored leg odometry and both CoMMs, ticked together. Eigen and the
# URDF kinematics only: no simulator.
add_library(owcomm_robot
  ${CMAKE_CURRENT_LIST_DIR}/src/robot/com_offset.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/robot/contacts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/robot/base_attitude.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/robot/leg_odometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/robot/robot_pipeline.cpp
)
add_library(ow::robot ALIAS owcomm_robot)
target_include_directories(owcomm_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(owcomm_robot PUBLIC ow::estimator ow::kinematics PRIVATE ow::warnings)
target_compile_features(owcomm_robot PUBLIC cxx_std_20)
set_target_properties(owcomm_robot PROPERTIES EXPORT_NAME robot POSITION_INDEPENDENT_CODE ON)
