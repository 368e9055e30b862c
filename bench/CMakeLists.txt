# owcomm-bench: Google Benchmark, Release build. Each benchmark compares against a baseline measured in
# the same run (bare MuJoCo stepping, MuJoCo's own kinematics), so ratios are meaningful on any machine.
set(OWCOMM_BENCH_SOURCES
  bench_estimator.cpp
)
set(OWCOMM_BENCH_LIBS ow::estimator ow::synthetic)
if(TARGET owcomm_kinematics)
  # kinematics benchmarks (added by the kinematics work)
  list(APPEND OWCOMM_BENCH_SOURCES bench_kinematics.cpp)
  list(APPEND OWCOMM_BENCH_LIBS ow::kinematics)
  if(OWCOMM_WITH_MUJOCO)
    list(APPEND OWCOMM_BENCH_LIBS mujoco::mujoco)
    set_source_files_properties(bench_kinematics.cpp PROPERTIES COMPILE_DEFINITIONS
      "OWCOMM_WITH_MUJOCO=1;OWCOMM_HUMANOID_MJCF=\"${OWCOMM_HUMANOID_MJCF}\";OWCOMM_HUMANOID_URDF=\"${OWCOMM_HUMANOID_URDF}\"")
  endif()
endif()
if(OWCOMM_WITH_MUJOCO)
  # MuJoCo baselines and harness benchmarks (added by the sim work)
  list(APPEND OWCOMM_BENCH_SOURCES bench_sim.cpp)
  list(APPEND OWCOMM_BENCH_LIBS ow::sim)
  set_source_files_properties(bench_sim.cpp PROPERTIES COMPILE_DEFINITIONS
    "OWCOMM_HUMANOID_MJCF=\"${OWCOMM_HUMANOID_MJCF}\";OWCOMM_HUMANOID_URDF=\"${OWCOMM_HUMANOID_URDF}\"")
  # rendering at 1280x720 vs MuJoCo's record sample (added by the renders work)
  list(APPEND OWCOMM_BENCH_SOURCES bench_render.cpp)
  list(APPEND OWCOMM_BENCH_LIBS ow::renders)
  set_source_files_properties(bench_render.cpp PROPERTIES COMPILE_DEFINITIONS
    "OWCOMM_HUMANOID_MJCF=\"${OWCOMM_HUMANOID_MJCF}\"")
endif()
add_executable(owcomm-bench ${OWCOMM_BENCH_SOURCES})
target_link_libraries(owcomm-bench PRIVATE ${OWCOMM_BENCH_LIBS} benchmark::benchmark_main ow::warnings)
if(OWCOMM_WITH_MUJOCO)
  # fixed step counts of the harness / bare MuJoCo for callgrind and perf, and record dumps
  add_executable(owcomm-profile-step profile_step.cpp)
  target_link_libraries(owcomm-profile-step PRIVATE ow::sim mujoco::mujoco ow::warnings)
  target_compile_definitions(owcomm-profile-step PRIVATE
    "OWCOMM_HUMANOID_MJCF=\"${OWCOMM_HUMANOID_MJCF}\"" "OWCOMM_HUMANOID_URDF=\"${OWCOMM_HUMANOID_URDF}\"")
endif()
