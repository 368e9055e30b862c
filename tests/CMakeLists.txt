# Tests mirror the source folders. Each folder adds one test executable (link time is CI time).
# Sanitized (scripts/test-sanitized.sh), the tests' own code at -O0: half the compile time of
# -O1 under ASan + UBSan, the code under test stays at the build's level (docs/fuzzing.md)
if(OWCOMM_SANITIZE)
  add_compile_options(-O0)
endif()
# the helpers every folder's tests may share (tests/support: scratch folders, MuJoCo models from
# strings, captured commands, the counting allocator)
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
add_subdirectory(estimator)
if(OWCOMM_WITH_URDF AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/CMakeLists.txt)
  add_subdirectory(kinematics)
  add_subdirectory(robot)
endif()
if(OWCOMM_WITH_MUJOCO)
  foreach(dir models sim scenarios renders apps)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(OWCOMM_WITH_PYTHON)
  add_subdirectory(python)
endif()
# install, consumers and a relocated copy (ctest -L install)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()
# layering: the robot side (estimator/) knows no simulator — no file under it names mujoco (a
# header, a target, an identifier); grep's exit status 1 means "no match", 2 an error
add_test(NAME layout.estimator_names_no_mujoco
  COMMAND sh -c "grep -rn mujoco \"$1\"; test $? -eq 1" sh ${PROJECT_SOURCE_DIR}/estimator)
# the function-size gate's counter (scripts/check-function-size.sh) on a fixture whose sizes
# clang-tidy's readability-function-size gives as 80, 81 and 80: only the 81-line one is reported
find_program(OWCOMM_PYTHON3 python3)
if(OWCOMM_PYTHON3)
  add_test(NAME layout.function_sizes_count_like_clang_tidy
    COMMAND sh -c "out=$(\"$1\" scripts/function_sizes.py 80 tests/support/function_size_fixture.cpp); test $? -eq 1 && test \"$out\" = 'tests/support/function_size_fixture.cpp:90: fixture::tooLong (81 lines)'"
            sh ${OWCOMM_PYTHON3}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
