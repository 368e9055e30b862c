cmake_minimum_required(VERSION 3.25)
project(owcomm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "OpenWalker Center-of-Mass module (CoMM) and its MuJoCo proving harness")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# install layout (bin, lib, include, share) for every folder: apps/owcomm finds its data relative
# to its executable by it, tests/install checks it, cmake/Install.cmake installs into it
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OWCOMM_WITH_MUJOCO "Build everything that needs MuJoCo (harness, scenarios, renders)" ON)
option(OWCOMM_WITH_URDF "Build the URDF kinematics (needs urdfdom)" ON)
option(OWCOMM_BUILD_TESTS "Build the tests" ON)
option(OWCOMM_BUILD_BENCH "Build owcomm-bench (needs Google Benchmark)" ON)
option(OWCOMM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OWCOMM_WITH_PYTHON "Build the Python package owcomm (pybind11; needs MuJoCo and urdfdom)" ON)
option(OWCOMM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies OWCOMM_SANITIZE)" OFF)
option(OWCOMM_FUZZ_ASAN "With OWCOMM_FUZZ: AddressSanitizer too (OFF: UBSan only, 1.5x the \
executions per second, for long runs: scripts/fuzz.sh --long-fast)" ON)

# warnings live on an interface target, not in global flags (ruckig style)
add_library(owcomm_warnings INTERFACE)
target_compile_options(owcomm_warnings INTERFACE -Wall -Wextra -Wpedantic)
add_library(ow::warnings ALIAS owcomm_warnings)

if(OWCOMM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OWCOMM_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(OWCOMM_FUZZ_ASAN)
    set(OWCOMM_SANITIZE ON CACHE BOOL "" FORCE)
  else()
    # UBSan alone (with the same exclusions as below): the long runs' build
    set(OWCOMM_SANITIZE OFF CACHE BOOL "" FORCE)
    add_compile_options(-fsanitize=undefined
                        -fno-sanitize=alignment,null,pointer-overflow,object-size
                        -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=undefined)
  endif()
  # every library gets libFuzzer's coverage counters; the fuzz targets link its runtime
  # (fuzz/CMakeLists.txt), the tests of the same build run without it under ASan + UBSan
  # without trace-cmp: on the numerical code it instruments every index comparison of Eigen's
  # loops, half the tick targets' time, and finds nothing the counters do not
  add_compile_options(-fsanitize=fuzzer-no-link -fno-sanitize-coverage=trace-cmp)
endif()
if(OWCOMM_SANITIZE)
  # UBSan without its checks of every memory access (alignment, null, pointer-overflow,
  # object-size): they doubled the compile time of the Eigen code (com_estimator.cpp 25 → 14 s),
  # and ASan reports a null or out-of-object access itself (docs/fuzzing.md, CI cost)
  add_compile_options(-fsanitize=address,undefined
                      -fno-sanitize=alignment,null,pointer-overflow,object-size
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(OWCOMM_WITH_PYTHON AND (NOT OWCOMM_WITH_MUJOCO OR NOT OWCOMM_WITH_URDF))
  message(STATUS "owcomm: no Python package (OWCOMM_WITH_PYTHON needs OWCOMM_WITH_MUJOCO and "
                 "OWCOMM_WITH_URDF)")
  set(OWCOMM_WITH_PYTHON OFF)
endif()
if(OWCOMM_WITH_PYTHON)
  # the static libraries go into the Python extension module, a shared object
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# where the tests find ../shared (third-party robots); absent in a plain clone
set(OWCOMM_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with models/third_party (tests skip where absent)")

# testing is enabled before any folder, so an add_test() anywhere (apps/ too) is registered
if(OWCOMM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(estimator)
if(OWCOMM_WITH_MUJOCO)
  find_package(mujoco 2.2 REQUIRED)
  add_subdirectory(models)
  add_subdirectory(sim)
  add_subdirectory(scenarios)
  add_subdirectory(renders)
endif()
add_subdirectory(apps)
if(OWCOMM_WITH_PYTHON)
  add_subdirectory(python)  # after apps/: it reads the build tree's data folder from there
endif()

if(OWCOMM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(OWCOMM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(OWCOMM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
