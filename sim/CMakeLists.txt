# Harness: MuJoCo world, ground truth, sensor models, pushes, balance controller.
# The sensor models take true values (Eigen) and return measurements; they need no MuJoCo.

set(OWCOMM_SIM_SOURCES
  src/sensors/attitude_error.cpp
  src/sensors/encoder_model.cpp
  src/sensors/force_torque_model.cpp
  src/sensors/imu_model.cpp
  src/sensors/imu_presets.cpp
  src/sensors/inertial_channel.cpp
  src/world.cpp
  src/ground_truth.cpp
  src/push.cpp
  src/controller.cpp
  src/leg_ik.cpp
  src/walking_controller.cpp
  src/gravity_feedforward.cpp
  src/robot_spec.cpp
  src/fault_injector.cpp
  src/harness.cpp
)

add_library(owcomm_sim ${OWCOMM_SIM_SOURCES})
add_library(ow::sim ALIAS owcomm_sim)
target_include_directories(owcomm_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(owcomm_sim PUBLIC Eigen3::Eigen ow::estimator mujoco::mujoco
                      PRIVATE ow::warnings)
target_compile_features(owcomm_sim PUBLIC cxx_std_20)
# the harness wires the robot side (ow::robot: contacts, attitude, leg odometry, CoMM)
target_link_libraries(owcomm_sim PUBLIC ow::robot ow::mjcf_to_urdf)
