# owcomm: the user-facing CLI. main.cpp wires subcommands; each subcommand is one file with an
# add<Name>Command(CLI::App&) registration function (inspect now; run/sweep/check/list later).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(owcomm main.cpp inspect.cpp inspect_urdf.cpp)
# ow::estimator for the input limits (ow/estimator/input_limits.hpp) every loader checks
target_link_libraries(owcomm PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ow::estimator
                      ow::warnings)
target_compile_definitions(owcomm PRIVATE OWCOMM_VERSION="${PROJECT_VERSION}")
if(TARGET owcomm_kinematics)
  target_link_libraries(owcomm PRIVATE ow::kinematics)
  target_compile_definitions(owcomm PRIVATE OWCOMM_WITH_URDF=1)
endif()
if(OWCOMM_WITH_MUJOCO)
  # MJCF goes through MuJoCo; ow::mjcf_to_urdf's loader makes MuJoCo-2.3 files loadable
  target_sources(owcomm PRIVATE inspect_mjcf.cpp)
  target_link_libraries(owcomm PRIVATE mujoco::mujoco ow::mjcf_to_urdf)
  target_compile_definitions(owcomm PRIVATE OWCOMM_WITH_MUJOCO=1)
endif()
# scenario subcommands (run, sweep, check, list) drive the MuJoCo harness through ow::scenarios.
# They take the shipped scenarios/ and the default model from the data folder, found relative to
# the executable (OWCOMM_DATA_RELPATH, ../share/owcomm) or in $OWCOMM_DATA_DIR: no absolute path
# is compiled in, so an installed owcomm runs from any prefix, copied or moved.
if(TARGET owcomm_scenarios)
  target_sources(owcomm PRIVATE scenario_cli.cpp run.cpp sweep.cpp merge.cpp check.cpp list.cpp
                 robot.cpp robot_new.cpp lipm.cpp)
  target_link_libraries(owcomm PRIVATE ow::scenarios)
  file(RELATIVE_PATH _owcomm_data_relpath ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_DATADIR}/owcomm)
  target_compile_definitions(owcomm PRIVATE OWCOMM_WITH_SCENARIOS=1
                             OWCOMM_DATA_RELPATH="${_owcomm_data_relpath}")
  # the build tree mirrors the installed layout next to this executable: build/apps/share/owcomm
  # holds links to the sources' scenarios/, robots/ and MJCF and to the generated URDF, so
  # build/apps/owcomm/owcomm finds them exactly as an installed one does (edits to the sources
  # are seen at once; nothing is copied). cmake/Install.cmake installs the same files.
  cmake_path(ABSOLUTE_PATH _owcomm_data_relpath BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
             NORMALIZE OUTPUT_VARIABLE OWCOMM_BUILD_DATA_DIR)
  set(OWCOMM_BUILD_DATA_DIR ${OWCOMM_BUILD_DATA_DIR} CACHE INTERNAL "owcomm data (build tree)")
  file(MAKE_DIRECTORY ${OWCOMM_BUILD_DATA_DIR}/models)
  foreach(_link IN ITEMS "scenarios|${PROJECT_SOURCE_DIR}/scenarios"
                         "robots|${PROJECT_SOURCE_DIR}/robots"
                         "models/third_party|${PROJECT_SOURCE_DIR}/models/third_party"
                         "models/owcomm_humanoid.xml|${OWCOMM_HUMANOID_MJCF}"
                         "models/owcomm_humanoid.urdf|${OWCOMM_HUMANOID_URDF}")
    string(REPLACE "|" ";" _link "${_link}")
    list(GET _link 0 _name)
    list(GET _link 1 _target)
    file(REMOVE ${OWCOMM_BUILD_DATA_DIR}/${_name})  # a link left by an earlier configure
    file(CREATE_LINK ${_target} ${OWCOMM_BUILD_DATA_DIR}/${_name} SYMBOLIC)
  endforeach()
  # run --render, render DIR, report.html per run and sweep (docs/rendering.md, docs/report.md);
  # renders is built whenever scenarios is (both need MuJoCo)
  target_sources(owcomm PRIVATE run_trajectory.cpp render.cpp)
  target_link_libraries(owcomm PRIVATE ow::renders)
endif()
install(TARGETS owcomm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# its smoke tests live in tests/kinematics/CMakeLists.txt (apps/ is configured before enable_testing)
