# libFuzzer targets (OWCOMM_FUZZ=ON, clang): the loaders of what a user hands the project (scenario
# YAML, URDF) and the robot side's tick fed hostile sensor readings. Each is an executable
# fuzz-<name> taking libFuzzer's options; scripts/fuzz.sh runs them on fuzz/corpus/<name>/.
# Everything in this build is compiled with -fsanitize=fuzzer-no-link,address,undefined (the top
# CMakeLists.txt); only these link libFuzzer's runtime.
function(owcomm_fuzz_target name)
  add_executable(fuzz-${name} ${name}.cpp)
  target_link_libraries(fuzz-${name} PRIVATE ${ARGN} ow::warnings)
  target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
endfunction()

owcomm_fuzz_target(com_tick ow::estimator)
if(TARGET owcomm_robot)
  owcomm_fuzz_target(robot_tick ow::robot)
  # the robot tests' inline biped
  target_include_directories(fuzz-robot_tick PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot)
  owcomm_fuzz_target(urdf_loader ow::kinematics)
endif()
if(TARGET owcomm_scenarios)
  owcomm_fuzz_target(scenario_loader ow::scenarios)
endif()
