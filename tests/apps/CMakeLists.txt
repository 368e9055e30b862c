# The owcomm CLI against hostile and mistaken inputs, end to end through the binary (issue 17):
# every file is made in a scratch folder at test time.
if(TARGET owcomm AND TARGET owcomm_scenarios)
  add_executable(owcomm-test-cli-inputs test_owcomm_inputs.cpp)
  target_link_libraries(owcomm-test-cli-inputs PRIVATE GTest::gtest_main ow::warnings)
  target_compile_definitions(owcomm-test-cli-inputs PRIVATE
    OWCOMM_BINARY="$<TARGET_FILE:owcomm>" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(owcomm-test-cli-inputs owcomm)
  target_include_directories(owcomm-test-cli-inputs PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-cli-inputs DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

  # owcomm robot check / new (docs/robots.md)
  add_executable(owcomm-test-robot-cli test_owcomm_robot.cpp)
  target_link_libraries(owcomm-test-robot-cli PRIVATE GTest::gtest_main ow::warnings)
  find_file(OWCOMM_MUJOCO_SAMPLE_HUMANOID humanoid.xml PATHS /usr/share/mujoco/model/humanoid
            NO_DEFAULT_PATH)
  if(NOT OWCOMM_MUJOCO_SAMPLE_HUMANOID)
    set(OWCOMM_MUJOCO_SAMPLE_HUMANOID "")
  endif()
  target_compile_definitions(owcomm-test-robot-cli PRIVATE
    OWCOMM_BINARY="$<TARGET_FILE:owcomm>" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OWCOMM_MUJOCO_SAMPLE_HUMANOID="${OWCOMM_MUJOCO_SAMPLE_HUMANOID}")
  add_dependencies(owcomm-test-robot-cli owcomm)
  target_include_directories(owcomm-test-robot-cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-robot-cli DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

  # owcomm lipm capture-region (docs/lipm.md, L13, L14)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(owcomm-test-lipm-cli test_owcomm_lipm.cpp)
  target_link_libraries(owcomm-test-lipm-cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                        ow::warnings)
  target_compile_definitions(owcomm-test-lipm-cli PRIVATE OWCOMM_BINARY="$<TARGET_FILE:owcomm>")
  add_dependencies(owcomm-test-lipm-cli owcomm)
  target_include_directories(owcomm-test-lipm-cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-lipm-cli DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

  # owcomm check's worst-seed and mean gates (docs/scenarios.md, expect)
  add_executable(owcomm-test-check test_owcomm_check.cpp)
  target_link_libraries(owcomm-test-check PRIVATE GTest::gtest_main ow::warnings)
  target_compile_definitions(owcomm-test-check PRIVATE OWCOMM_BINARY="$<TARGET_FILE:owcomm>")
  add_dependencies(owcomm-test-check owcomm)
  target_include_directories(owcomm-test-check PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-check DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

endif()

# owcomm sweep's line format and owcomm merge end to end (docs/sweeps.md), the GNU parallel
# recipe of docs/sweeps.md run as written (skipped when parallel is not installed), and the
# Slurm / Kubernetes manifests in deploy/ validated by parsing
if(TARGET owcomm AND TARGET owcomm_scenarios)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(owcomm-test-merge test_owcomm_merge.cpp)
  target_link_libraries(owcomm-test-merge PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                        ow::warnings)
  target_compile_definitions(owcomm-test-merge PRIVATE
    OWCOMM_BINARY="$<TARGET_FILE:owcomm>" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(owcomm-test-merge owcomm)
  target_include_directories(owcomm-test-merge PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-merge DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

  add_test(NAME SweepRecipeGnuParallel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_recipe_parallel.sh
                   $<TARGET_FILE:owcomm> ${PROJECT_SOURCE_DIR})
  set_tests_properties(SweepRecipeGnuParallel PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
find_package(yaml-cpp REQUIRED)
add_executable(owcomm-test-deploy test_deploy_manifests.cpp)
target_link_libraries(owcomm-test-deploy PRIVATE GTest::gtest_main yaml-cpp ow::warnings)
target_compile_definitions(owcomm-test-deploy PRIVATE OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(owcomm-test-deploy DISCOVERY_TIMEOUT 30)
