# Install tests (ctest -L install; install_test.sh says what each does): the build installs into
# a temporary prefix, an out-of-tree consumer builds against it through the CMake config and
# through pkg-config, and a copy of the prefix moved elsewhere runs owcomm with the source and
# build folders hidden. They need the whole build (cmake --install installs everything).
find_program(OWCOMM_BASH bash REQUIRED)
set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
set(_strict 1)
if(OWCOMM_SANITIZE OR NOT CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel|RelWithDebInfo)$")
  set(_strict 0)  # sanitizer source locations, assert() file names are compiled in
endif()
set(_sanitize_flags "")
if(OWCOMM_SANITIZE)
  set(_sanitize_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
# what this build must install (relative to the prefix)
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/owcomm)
set(_expected ${_cmakedir}/owcommConfig.cmake ${_cmakedir}/owcommConfigVersion.cmake
  ${_cmakedir}/owcommTargets.cmake ${CMAKE_INSTALL_LIBDIR}/pkgconfig/owcomm.pc
  ${CMAKE_INSTALL_DOCDIR}/LICENSE ${CMAKE_INSTALL_DOCDIR}/README.md
  ${CMAKE_INSTALL_INCLUDEDIR}/ow/estimator/com_module.hpp)
if(TARGET owcomm_kinematics)
  list(APPEND _expected ${CMAKE_INSTALL_INCLUDEDIR}/ow/estimator/kinematics/kinematics.hpp)
endif()
if(TARGET owcomm_robot)
  list(APPEND _expected ${CMAKE_INSTALL_LIBDIR}/libowcomm_robot.a)
endif()
if(TARGET owcomm)
  list(APPEND _expected ${CMAKE_INSTALL_BINDIR}/owcomm)
endif()
if(TARGET owcomm_scenarios)
  set(_data ${CMAKE_INSTALL_DATADIR}/owcomm)
  list(APPEND _expected ${_data}/models/owcomm_humanoid.xml ${_data}/models/owcomm_humanoid.urdf
    ${_data}/scenarios/push_forward_small.yaml ${_data}/scenarios/capturability.yaml
    ${_data}/robots/owcomm_humanoid.yaml
    ${CMAKE_INSTALL_INCLUDEDIR}/ow/sim/harness.hpp ${CMAKE_INSTALL_INCLUDEDIR}/ow/scenarios/runner.hpp
    ${CMAKE_INSTALL_INCLUDEDIR}/ow/renders/video.hpp
    ${CMAKE_INSTALL_INCLUDEDIR}/ow/models/mjcf_to_urdf.hpp)
endif()
set(_python "")
set(_pythondir "")
if(OWCOMM_WITH_PYTHON)
  set(_python ${Python3_EXECUTABLE})
  set(_pythondir ${OWCOMM_PYTHON_INSTALL_DIR})
  list(APPEND _expected ${_pythondir}/owcomm/__init__.py ${_pythondir}/owcomm/_paths.py)
endif()
list(JOIN _expected ":" _expected)
set(_with_harness 0)
if(TARGET owcomm_scenarios AND TARGET owcomm_renders)
  set(_with_harness 1)
endif()

set(_env
  OWCOMM_SRC=${PROJECT_SOURCE_DIR}
  OWCOMM_BUILD=${PROJECT_BINARY_DIR}
  OWCOMM_STATE=${CMAKE_CURRENT_BINARY_DIR}/install_prefix.txt
  OWCOMM_CMAKE=${CMAKE_COMMAND}
  OWCOMM_CXX=${CMAKE_CXX_COMPILER}
  OWCOMM_LIBDIR=${CMAKE_INSTALL_LIBDIR}
  OWCOMM_BINDIR=${CMAKE_INSTALL_BINDIR}
  OWCOMM_DATADIR=${CMAKE_INSTALL_DATADIR}
  OWCOMM_VERSION=${PROJECT_VERSION}
  OWCOMM_CONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  OWCOMM_STRICT_STRINGS=${_strict}
  OWCOMM_EXPECTED_FILES=${_expected}
  OWCOMM_WITH_HARNESS=${_with_harness}
  "OWCOMM_SANITIZE_FLAGS=${_sanitize_flags}"
  OWCOMM_PYTHON=${_python}
  OWCOMM_PYTHONDIR=${_pythondir})

set(_tests prefix cleanup)
if(TARGET owcomm_kinematics AND TARGET owcomm_humanoid_urdf)
  list(APPEND _tests cmake pkgconfig)
endif()
if(TARGET owcomm AND TARGET owcomm_scenarios)
  list(APPEND _tests relocated)
endif()
foreach(_mode IN LISTS _tests)
  add_test(NAME install.${_mode} COMMAND ${OWCOMM_BASH} ${_driver} ${_mode})
  set_tests_properties(install.${_mode} PROPERTIES LABELS install ENVIRONMENT "${_env}" TIMEOUT 300)
  if(_mode STREQUAL "prefix")
    set_tests_properties(install.${_mode} PROPERTIES FIXTURES_SETUP owcomm_install)
  elseif(_mode STREQUAL "cleanup")
    set_tests_properties(install.${_mode} PROPERTIES FIXTURES_CLEANUP owcomm_install)
  else()
    set_tests_properties(install.${_mode} PROPERTIES FIXTURES_REQUIRED owcomm_install)
  endif()
endforeach()
if(TEST install.relocated)
  # neither unshare nor a strings check possible (Debug, sanitizers): skipped, saying so
  set_tests_properties(install.relocated PROPERTIES SKIP_RETURN_CODE 77)
endif()

# the build-tree owcomm: --version, and the data folder next to it (build/apps/share/owcomm,
# links into the sources) or in $OWCOMM_DATA_DIR
if(TARGET owcomm AND TARGET owcomm_scenarios)
  # the folders as regular expressions
  string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" _data_re "${OWCOMM_BUILD_DATA_DIR}")
  string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" _data_re_env
         "${CMAKE_CURRENT_BINARY_DIR}/no_data")
  add_test(NAME owcomm.version COMMAND owcomm --version)
  set(_version_re "^owcomm ${PROJECT_VERSION}\n"
                  "MuJoCo [0-9]+\\.[0-9]+\\.[0-9]+ \\(built against [0-9.]+\\)\n"
                  "data: ${_data_re}\n")
  string(CONCAT _version_re ${_version_re})
  set_tests_properties(owcomm.version PROPERTIES ENVIRONMENT "OWCOMM_DATA_DIR="
    PASS_REGULAR_EXPRESSION "${_version_re}")
  add_test(NAME owcomm.data_dir.build_tree COMMAND owcomm list)
  set_tests_properties(owcomm.data_dir.build_tree PROPERTIES ENVIRONMENT "OWCOMM_DATA_DIR="
    PASS_REGULAR_EXPRESSION "\npush_forward_small +4\\.0 ")
  # exit 2 with this message (a PASS_REGULAR_EXPRESSION test ignores the exit code)
  add_test(NAME owcomm.data_dir.env COMMAND owcomm list)
  set_tests_properties(owcomm.data_dir.env PROPERTIES
    ENVIRONMENT "OWCOMM_DATA_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_data"
    PASS_REGULAR_EXPRESSION "owcomm list: not a folder: ${_data_re_env}/scenarios")
endif()
