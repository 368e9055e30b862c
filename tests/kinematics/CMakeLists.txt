# Kinematics tests: pure ones always; MuJoCo cross-checks when OWCOMM_WITH_MUJOCO.
set(OWCOMM_KIN_TEST_SOURCES
  test_urdf_loader.cpp
  test_urdf_limits.cpp
  test_center_of_mass.cpp
  test_stance_anchor.cpp
)
if(OWCOMM_WITH_MUJOCO)
  list(APPEND OWCOMM_KIN_TEST_SOURCES test_mujoco_agreement.cpp)
endif()
add_executable(owcomm-test-kinematics ${OWCOMM_KIN_TEST_SOURCES})
target_link_libraries(owcomm-test-kinematics PRIVATE ow::kinematics GTest::gtest_main ow::warnings)
target_compile_definitions(owcomm-test-kinematics PRIVATE
  OWCOMM_SHARED_DIR="${OWCOMM_SHARED_DIR}" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(OWCOMM_WITH_MUJOCO)
  # the harness's loaders (ow::models): URDF import, MuJoCo 2.2 copies of newer MJCF
  target_link_libraries(owcomm-test-kinematics PRIVATE mujoco::mujoco ow::mjcf_to_urdf)
  target_compile_definitions(owcomm-test-kinematics PRIVATE OWCOMM_WITH_MUJOCO=1)
  if(DEFINED OWCOMM_HUMANOID_MJCF AND DEFINED OWCOMM_HUMANOID_URDF)
    target_compile_definitions(owcomm-test-kinematics PRIVATE
      OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}" OWCOMM_HUMANOID_URDF="${OWCOMM_HUMANOID_URDF}")
    if(TARGET owcomm_humanoid_urdf)
      add_dependencies(owcomm-test-kinematics owcomm_humanoid_urdf)
    endif()
  endif()
endif()
gtest_discover_tests(owcomm-test-kinematics DISCOVERY_TIMEOUT 30)

# test_allocation counts every allocation of its executable (tests/support): an executable of its
# own, so that the others run under AddressSanitizer, whose malloc the counter cannot interpose
add_executable(owcomm-test-kinematics-noalloc test_allocation.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/counting_allocator.cpp)
target_include_directories(owcomm-test-kinematics-noalloc PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(owcomm-test-kinematics-noalloc PRIVATE ow::kinematics GTest::gtest_main
  ow::warnings)
gtest_discover_tests(owcomm-test-kinematics-noalloc)

# owcomm CLI smoke tests: inspect prints the total mass of G1 from its URDF and from its MJCF
if(TARGET owcomm)
  set(_g1 ${OWCOMM_SHARED_DIR}/models/third_party/unitree_g1)
  if(EXISTS ${_g1}/g1_29dof_rev_1_0.urdf)
    add_test(NAME owcomm.inspect.g1_urdf COMMAND owcomm inspect ${_g1}/g1_29dof_rev_1_0.urdf)
    set_tests_properties(owcomm.inspect.g1_urdf PROPERTIES
      PASS_REGULAR_EXPRESSION "total mass: 33\\.341142 kg")
    add_test(NAME owcomm.inspect.g1_urdf_json COMMAND owcomm inspect --json ${_g1}/g1_29dof_rev_1_0.urdf)
    set_tests_properties(owcomm.inspect.g1_urdf_json PROPERTIES
      PASS_REGULAR_EXPRESSION "\"total_mass\": 33\\.34114")
    if(OWCOMM_WITH_MUJOCO)
      add_test(NAME owcomm.inspect.g1_mjcf COMMAND owcomm inspect ${_g1}/g1_29dof_rev_1_0.xml)
      set_tests_properties(owcomm.inspect.g1_mjcf PROPERTIES
        PASS_REGULAR_EXPRESSION "total mass: 33\\.341142 kg")
    endif()
  else()
    message(STATUS "owcomm inspect tests skipped: ${_g1} is absent")
  endif()
  # exit codes: 3 for a file that does not load, 2 for a usage error
  add_test(NAME owcomm.inspect.missing_file COMMAND owcomm inspect /nonexistent/robot.urdf)
  set_tests_properties(owcomm.inspect.missing_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME owcomm.inspect.exit_codes COMMAND ${CMAKE_COMMAND}
    -DOWCOMM=$<TARGET_FILE:owcomm> -DURDF=${_g1}/g1_29dof_rev_1_0.urdf
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_owcomm_exit_codes.cmake)
endif()
