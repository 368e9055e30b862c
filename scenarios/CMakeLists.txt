# Scenarios: LIPM reference, YAML scenario loader, metrics and runner. One source per line: the
# loader, metrics and runner are added to this list by their own work.
set(OWCOMM_SCENARIOS_SOURCES
  src/lipm.cpp
  src/capture_region.cpp
  src/centroidal.cpp
  src/atomic_file.cpp
  src/butterworth.cpp
  src/metrics.cpp
  src/online_metrics.cpp
  src/run_folder.cpp
  src/recovery.cpp
  src/outputs.cpp
  src/yaml_reader.cpp
  src/scenario_schema.cpp
  src/scenario_loader.cpp
  src/scenario_spec.cpp
  src/robot_check.cpp
  src/robot_compile.cpp
  src/robot_description.cpp
  src/runner.cpp
  src/sweep.cpp
  src/sweep_merge.cpp
  src/capturability.cpp
  src/footsteps.cpp
  src/dcm_plan.cpp
  src/planned_walk.cpp
  src/step_recovery.cpp
  src/walk_metrics.cpp
  src/footstep_log.cpp
)

add_library(owcomm_scenarios ${OWCOMM_SCENARIOS_SOURCES})
add_library(ow::scenarios ALIAS owcomm_scenarios)
target_include_directories(owcomm_scenarios PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(owcomm_scenarios PUBLIC Eigen3::Eigen ow::estimator PRIVATE ow::warnings)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(owcomm_scenarios PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
# Boost.Geometry (header-only) clips the capture region's polygons (src/capture_region.cpp)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(owcomm_scenarios PRIVATE Boost::headers)
target_compile_features(owcomm_scenarios PUBLIC cxx_std_20)
# the runner drives the MuJoCo harness; the robot side gets the URDF converted from the MJCF
target_link_libraries(owcomm_scenarios PUBLIC ow::sim ow::mjcf_to_urdf)
