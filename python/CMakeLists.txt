# The Python package `owcomm` (docs/python.md): the extension module owcomm._owcomm (pybind11)
# and the pure-Python layer in python/owcomm/. In the build tree it is assembled in
# build/python/owcomm (PYTHONPATH=build/python); `cmake --install` puts it into
# OWCOMM_PYTHON_INSTALL_DIR below the prefix.
#
# The interpreter: the first of python3 on PATH and Debian's /usr/bin/python3 that imports numpy
# and pandas (the run's time series is a data frame), unless Python3_EXECUTABLE is given. A python3
# from pyenv or a venv without them would build a module nobody can use.
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(_owcomm_path_python python3)
  foreach(_candidate IN ITEMS ${_owcomm_path_python} /usr/bin/python3)
    if(EXISTS "${_candidate}")
      execute_process(COMMAND "${_candidate}" -c "import numpy, pandas"
                      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_candidate}" CACHE FILEPATH "Python for the owcomm package")
        break()
      endif()
    endif()
  endforeach()
  if(NOT DEFINED Python3_EXECUTABLE)
    message(FATAL_ERROR "OWCOMM_WITH_PYTHON: no python3 imports numpy and pandas (tried "
                        "${_owcomm_path_python} /usr/bin/python3): install Debian's python3-numpy "
                        "and python3-pandas (scripts/install-deps.sh), give -DPython3_EXECUTABLE, "
                        "or configure with -DOWCOMM_WITH_PYTHON=OFF")
  endif()
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# found after Python3, pybind11 builds for that interpreter (its FindPython mode)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(_package_dir ${PROJECT_BINARY_DIR}/python/owcomm)
pybind11_add_module(owcomm_python MODULE NO_EXTRAS  # no LTO: its serial-link warning, minutes of CI
  src/module.cpp src/bind_estimator.cpp src/bind_kinematics.cpp src/bind_robot.cpp
  src/bind_lipm.cpp src/bind_harness.cpp)
set_target_properties(owcomm_python PROPERTIES OUTPUT_NAME _owcomm
                      LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
target_link_libraries(owcomm_python PRIVATE ow::robot ow::kinematics ow::estimator ow::scenarios
                      ow::warnings)

# the pure-Python files, copied next to the module (a change is copied by the next build)
set(_py_sources __init__.py)
foreach(_f IN LISTS _py_sources)
  add_custom_command(TARGET owcomm_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/owcomm/${_f}
            ${_package_dir}/${_f})
endforeach()

# where the package finds the data (scenarios/, the humanoid's models), relative to its folder:
# build/apps/share/owcomm from the build tree, <prefix>/share/owcomm when installed
if(Python3_VERSION_MAJOR AND CMAKE_INSTALL_PREFIX STREQUAL "/usr/local" AND
   EXISTS /usr/lib/python3/dist-packages)
  set(_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)  # Debian
else()
  set(_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
# empty: derived from the prefix at each configure (so a later -DCMAKE_INSTALL_PREFIX moves it too)
set(OWCOMM_PYTHON_INSTALL_DIR "" CACHE STRING
    "Folder below the prefix the Python package owcomm is installed into (empty: ${_site})")
if(OWCOMM_PYTHON_INSTALL_DIR STREQUAL "")
  set(OWCOMM_PYTHON_INSTALL_DIR ${_site})
endif()
file(RELATIVE_PATH _build_data ${_package_dir} ${OWCOMM_BUILD_DATA_DIR})
file(RELATIVE_PATH _install_data ${CMAKE_INSTALL_PREFIX}/${OWCOMM_PYTHON_INSTALL_DIR}/owcomm
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/owcomm)
# the site folders of the interpreter built for, where numpy and pandas are (__init__.py lends
# them to another interpreter of the same version that lacks them: pyenv's python3 before Debian's)
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sys; print(repr([p for p in sys.path if p.endswith(('dist-packages', 'site-packages'))]))"
  OUTPUT_VARIABLE OWCOMM_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(OWCOMM_PACKAGE_DATA_RELPATH ${_build_data})
configure_file(owcomm/_paths.py.in ${_package_dir}/_paths.py @ONLY)
set(OWCOMM_PACKAGE_DATA_RELPATH ${_install_data})
configure_file(owcomm/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py @ONLY)

install(TARGETS owcomm_python LIBRARY DESTINATION ${OWCOMM_PYTHON_INSTALL_DIR}/owcomm)
install(FILES owcomm/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${OWCOMM_PYTHON_INSTALL_DIR}/owcomm)
set(OWCOMM_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build")
set(OWCOMM_PYTHON_INSTALL_DIR ${OWCOMM_PYTHON_INSTALL_DIR} PARENT_SCOPE)  # for tests/install
