# An out-of-tree user of the installed owcomm (tests/install): my_controller is the README's
# "Using the library" snippet; my_harness links the harness side where the package has it. Nothing
# else from this project: it must configure against the install prefix only.
cmake_minimum_required(VERSION 3.16)
project(owcomm_consumer LANGUAGES CXX)

find_package(owcomm REQUIRED)            # after `cmake --install build`
message(STATUS "owcomm_DIR: ${owcomm_DIR}")
message(STATUS "owcomm_DATA_DIR: ${owcomm_DATA_DIR}")
if(NOT IS_DIRECTORY "${owcomm_DATA_DIR}")
  message(FATAL_ERROR "owcomm_DATA_DIR is not a folder: ${owcomm_DATA_DIR}")
endif()

add_executable(my_controller main.cpp)
target_link_libraries(my_controller PRIVATE ow::estimator ow::kinematics ow::robot)

# the harness side, where the package has it (built with MuJoCo)
if(TARGET ow::scenarios AND TARGET ow::renders)
  add_executable(my_harness harness_user.cpp)
  target_link_libraries(my_harness PRIVATE ow::scenarios ow::renders)
endif()
