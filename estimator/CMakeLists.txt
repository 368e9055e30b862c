# CoMM: Kalman filter, CoM estimator, DCM (Eigen only), URDF kinematics (Eigen + urdfdom) and
# the robot-side pipeline built on both (ow::robot).
# Nothing here may include from sim/, scenarios/ or renders/.

add_library(owcomm_estimator
  src/chi_squared.cpp
  src/orientation_filter.cpp
  src/com_estimator.cpp
  src/com_module.cpp
  src/input_limits.cpp
  src/status.cpp
  src/types.cpp
)
add_library(ow::estimator ALIAS owcomm_estimator)
target_include_directories(owcomm_estimator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# utf8cpp (header-only, input_limits.cpp): a build-time dependency only, not exported
find_package(utf8cpp REQUIRED)
target_link_libraries(owcomm_estimator
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:utf8cpp> ow::warnings)
target_compile_features(owcomm_estimator PUBLIC cxx_std_20)
set_target_properties(owcomm_estimator PROPERTIES EXPORT_NAME estimator POSITION_INDEPENDENT_CODE ON)

if(OWCOMM_WITH_URDF)
  find_package(urdfdom REQUIRED)
  include(${CMAKE_CURRENT_SOURCE_DIR}/kinematics.cmake OPTIONAL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/robot.cmake)
endif()
