# The installed package (README "Installing"): every library of this build with its headers, the
# CMake config for find_package(owcomm) (targets ow::<name>), owcomm.pc for the robot-side
# libraries, the owcomm CLI and its data under share/owcomm, LICENSE and README under
# share/doc/owcomm. Nothing installed names the source or the build folder (tests/install checks).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# the libraries a user would link, dependents before their dependencies (pkg-config's order);
# those this build does not make are skipped, so ow::robot is exported as soon as owcomm_robot
# exists (estimator/robot.cmake)
set(_owcomm_library_candidates
  owcomm_renders owcomm_scenarios owcomm_sim owcomm_mjcf_to_urdf
  owcomm_robot owcomm_kinematics owcomm_estimator)
# the robot side (no MuJoCo), which owcomm.pc describes
set(_owcomm_robot_side owcomm_robot owcomm_kinematics owcomm_estimator)

set(_owcomm_export_targets)
foreach(_t IN LISTS _owcomm_library_candidates)
  if(TARGET ${_t})
    list(APPEND _owcomm_export_targets ${_t})
  endif()
endforeach()

# The package a consumer must find for one link item of an exported library, as
# "<find_dependency arguments>|<pkg-config modules, comma-separated>" in `out`; empty for
# project targets, ow::warnings and plain libraries (dl, a full path). An unknown imported
# target is an error here rather than a config that fails on a user's machine.
function(_owcomm_package_of item out)
  set(_pkg "")
  if(item MATCHES "^Eigen3::")
    set(_pkg "Eigen3 3.4 NO_MODULE|eigen3 >= 3.4")
  elseif(item MATCHES "^urdfdom::")
    # urdfdom.pc does not list tinyxml, whose symbols the URDF loader uses (urdfdom's CMake
    # target brings it)
    set(_pkg "urdfdom|urdfdom,tinyxml")
  elseif(item MATCHES "^console_bridge::")
    set(_pkg "console_bridge|console_bridge")
  elseif(item MATCHES "^mujoco::")
    set(_pkg "mujoco 2.2|")
  elseif(item MATCHES "^nlohmann_json::")
    set(_pkg "nlohmann_json 3|nlohmann_json >= 3")
  elseif(item MATCHES "^Boost::")
    set(_pkg "Boost 1.74|")
  elseif(item STREQUAL "yaml-cpp")
    set(_pkg "yaml-cpp|yaml-cpp")
  elseif(item STREQUAL "Threads::Threads")
    set(_pkg "Threads|")
  elseif(TARGET ${item})
    get_target_property(_aliased ${item} ALIASED_TARGET)
    if(_aliased)
      set(item ${_aliased})
    endif()
    if(NOT item IN_LIST _owcomm_export_targets AND NOT item STREQUAL "owcomm_warnings")
      message(FATAL_ERROR "cmake/Install.cmake: an installed library links ${item}, which is "
                          "neither exported nor a known package: add it to _owcomm_package_of")
    endif()
  endif()
  set(${out} "${_pkg}" PARENT_SCOPE)
endfunction()

# The link items of a target's interface, $<LINK_ONLY:…> unwrapped (a static library's private
# dependencies are still linked by its users).
function(_owcomm_interface_links target out)
  get_target_property(_libs ${target} INTERFACE_LINK_LIBRARIES)
  set(_items)
  if(_libs)
    foreach(_lib IN LISTS _libs)
      if(_lib MATCHES "^\\$<LINK_ONLY:(.*)>$")
        set(_lib "${CMAKE_MATCH_1}")
      endif()
      list(APPEND _items "${_lib}")
    endforeach()
  endif()
  set(${out} "${_items}" PARENT_SCOPE)
endfunction()

# ow::warnings is linked PRIVATE everywhere, but a static library records its private links as
# $<LINK_ONLY:…> in its interface, which would make the warnings target part of the package.
# LINK_ONLY passes no compile options, so dropping it changes nothing in this build.
foreach(_t IN LISTS _owcomm_export_targets)
  get_target_property(_libs ${_t} INTERFACE_LINK_LIBRARIES)
  if(_libs)
    list(REMOVE_ITEM _libs "$<LINK_ONLY:ow::warnings>" "$<LINK_ONLY:owcomm_warnings>")
    set_property(TARGET ${_t} PROPERTY INTERFACE_LINK_LIBRARIES "${_libs}")
    if("ow::warnings" IN_LIST _libs OR "owcomm_warnings" IN_LIST _libs)
      message(FATAL_ERROR "${_t} links ow::warnings in its public interface: link it PRIVATE")
    endif()
  endif()
  # ow::sim, not ow::owcomm_sim
  get_target_property(_name ${_t} EXPORT_NAME)
  if(NOT _name)
    string(REGEX REPLACE "^owcomm_" "" _name ${_t})
    set_target_properties(${_t} PROPERTIES EXPORT_NAME ${_name})
  endif()
endforeach()

# --- libraries and headers -------------------------------------------------------------------
install(TARGETS ${_owcomm_export_targets} EXPORT owcommTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# each exported library's $<BUILD_INTERFACE:…> include folders, installed to include/
set(_owcomm_header_dirs)
foreach(_t IN LISTS _owcomm_export_targets)
  get_target_property(_dirs ${_t} INTERFACE_INCLUDE_DIRECTORIES)
  foreach(_d IN LISTS _dirs)
    if(_d MATCHES "^\\$<BUILD_INTERFACE:(.*)>$")
      list(APPEND _owcomm_header_dirs "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _owcomm_header_dirs)
# estimator/include also holds the kinematics' and the robot pipeline's headers
set(_owcomm_header_excludes)
if(NOT TARGET owcomm_kinematics)
  list(APPEND _owcomm_header_excludes PATTERN "ow/estimator/kinematics" EXCLUDE)
endif()
if(NOT TARGET owcomm_robot)
  list(APPEND _owcomm_header_excludes PATTERN "ow/robot" EXCLUDE)
endif()
foreach(_d IN LISTS _owcomm_header_dirs)
  install(DIRECTORY ${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" ${_owcomm_header_excludes})
endforeach()

# --- CMake package config ----------------------------------------------------------------------
# find_dependency() for every package an exported target links, dependencies' first (Eigen)
set(_owcomm_cmake_deps)
set(_owcomm_pc_modules)
set(_owcomm_dependencies_first ${_owcomm_export_targets})
list(REVERSE _owcomm_dependencies_first)
foreach(_t IN LISTS _owcomm_dependencies_first)
  _owcomm_interface_links(${_t} _items)
  foreach(_item IN LISTS _items)
    _owcomm_package_of("${_item}" _pkg)
    if(_pkg)
      string(REPLACE "|" ";" _pkg "${_pkg}")
      list(GET _pkg 0 _cmake_pkg)
      list(APPEND _owcomm_cmake_deps "${_cmake_pkg}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _owcomm_cmake_deps)
set(OWCOMM_CONFIG_DEPENDENCIES "")
foreach(_dep IN LISTS _owcomm_cmake_deps)
  string(APPEND OWCOMM_CONFIG_DEPENDENCIES "find_dependency(${_dep})\n")
endforeach()
set(_owcomm_components)
foreach(_t IN LISTS _owcomm_export_targets)
  get_target_property(_name ${_t} EXPORT_NAME)
  list(APPEND _owcomm_components ${_name})
endforeach()
list(JOIN _owcomm_components " " OWCOMM_CONFIG_COMPONENTS)

set(OWCOMM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/owcomm)
set(OWCOMM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/owcomm)
install(EXPORT owcommTargets NAMESPACE ow:: DESTINATION ${OWCOMM_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/owcommConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/owcommConfig.cmake
  INSTALL_DESTINATION ${OWCOMM_INSTALL_CMAKEDIR}
  PATH_VARS OWCOMM_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/owcommConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/owcommConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/owcommConfigVersion.cmake
        DESTINATION ${OWCOMM_INSTALL_CMAKEDIR})

# --- pkg-config: the robot side ------------------------------------------------------------------
# Libs name our libraries in link order; the packages they use go to Requires (a static
# library's dependencies must be linked by its users) or, for shared libraries, Requires.private.
set(OWCOMM_PC_LIBS "")
set(OWCOMM_PC_LIBS_EXTRA "")
set(OWCOMM_PC_REQUIRES_FIELD "Requires.private")
foreach(_t IN LISTS _owcomm_robot_side)
  if(NOT TARGET ${_t})
    continue()
  endif()
  get_target_property(_out ${_t} OUTPUT_NAME)
  if(NOT _out)
    set(_out ${_t})
  endif()
  string(APPEND OWCOMM_PC_LIBS " -l${_out}")
  get_target_property(_type ${_t} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    set(OWCOMM_PC_REQUIRES_FIELD "Requires")
  endif()
  _owcomm_interface_links(${_t} _items)
  foreach(_item IN LISTS _items)
    _owcomm_package_of("${_item}" _pkg)
    if(_pkg)
      string(REPLACE "|" ";" _pkg "${_pkg}")
      list(GET _pkg 1 _modules)
      if(NOT _modules)
        message(FATAL_ERROR "${_t} (robot side, owcomm.pc) links ${_item}, which has no .pc")
      endif()
      string(REPLACE "," ";" _modules "${_modules}")
      list(APPEND _owcomm_pc_modules ${_modules})
    elseif(NOT TARGET ${_item} AND NOT _item MATCHES "^\\$<")
      # a plain library: dl, -lfoo or /usr/lib/…/libfoo.so
      get_filename_component(_lib "${_item}" NAME_WE)
      string(REGEX REPLACE "^(-l|lib)" "" _lib "${_lib}")
      string(APPEND OWCOMM_PC_LIBS_EXTRA " -l${_lib}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _owcomm_pc_modules)
list(JOIN _owcomm_pc_modules ", " OWCOMM_PC_REQUIRES)
string(APPEND OWCOMM_PC_LIBS "${OWCOMM_PC_LIBS_EXTRA}")
# ${pcfiledir}-relative prefix: the .pc works from a moved or copied prefix too
file(RELATIVE_PATH OWCOMM_PC_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" OWCOMM_PC_PREFIX "${OWCOMM_PC_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/owcomm.pc.in ${CMAKE_CURRENT_BINARY_DIR}/owcomm.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/owcomm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- data and documents ------------------------------------------------------------------------
# the scenarios, the robot descriptions and the humanoid (MJCF and the generated URDF) that owcomm's scenario
# subcommands read from <prefix>/share/owcomm; the build tree has the same layout as links
# (apps/owcomm/CMakeLists.txt)
if(TARGET owcomm_humanoid_urdf)
  file(GLOB _owcomm_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
  install(FILES ${_owcomm_scenario_files} DESTINATION ${OWCOMM_INSTALL_DATADIR}/scenarios)
  file(GLOB _owcomm_robot_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)
  install(FILES ${_owcomm_robot_files} DESTINATION ${OWCOMM_INSTALL_DATADIR}/robots)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/third_party
          DESTINATION ${OWCOMM_INSTALL_DATADIR}/models)
  install(FILES ${OWCOMM_HUMANOID_MJCF} ${OWCOMM_HUMANOID_URDF}
          DESTINATION ${OWCOMM_INSTALL_DATADIR}/models)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
