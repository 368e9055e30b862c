# The Python package's tests (pytest, Debian python3-pytest), one ctest test per file so ctest -j
# runs them side by side, against the build tree's package (python/CMakeLists.txt).
file(GLOB _owcomm_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_file IN LISTS _owcomm_py_tests)
  get_filename_component(_name ${_file} NAME_WE)
  add_test(NAME python.${_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_file})
  set_tests_properties(python.${_name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${OWCOMM_PYTHON_BUILD_DIR};OWCOMM_CLI=$<TARGET_FILE:owcomm>;OWCOMM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()
