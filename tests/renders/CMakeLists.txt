# Tests of the renders library: marker pixels, non-blank frames, H.264 frame counts, error paths.
add_executable(owcomm-test-renders
  test_overlay_math.cpp
  test_render_pixels.cpp
  test_video.cpp
  test_report.cpp
)
target_link_libraries(owcomm-test-renders PRIVATE ow::renders mujoco::mujoco GTest::gtest_main
                      ow::warnings)
target_compile_definitions(owcomm-test-renders PRIVATE
  OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}"
  OWCOMM_REPORT_CHECK_SCRIPT="${PROJECT_SOURCE_DIR}/renders/tools/check-report-in-chromium.sh")
# under OWCOMM_SANITIZE, LeakSanitizer ignores what libOSMesa itself keeps (cmake/lsan-osmesa.supp)
set(owcomm_render_test_env "")
if(OWCOMM_SANITIZE)
  set(owcomm_render_test_env ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/lsan-osmesa.supp")
endif()
gtest_discover_tests(owcomm-test-renders DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 60 ${owcomm_render_test_env})

# owcomm run --render / owcomm render DIR / sweep report, end to end through the owcomm binary
if(TARGET owcomm AND TARGET owcomm_scenarios)
  add_executable(owcomm-test-run-render test_run_render.cpp)
  # render_test_util.hpp (scratch folders, shell commands) includes MuJoCo's header and names
# the project humanoid
target_link_libraries(owcomm-test-run-render PRIVATE GTest::gtest_main mujoco::mujoco ow::warnings)
  target_compile_definitions(owcomm-test-run-render PRIVATE
    OWCOMM_BINARY="$<TARGET_FILE:owcomm>" OWCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}")
  add_dependencies(owcomm-test-run-render owcomm)
  target_include_directories(owcomm-test-run-render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(owcomm-test-run-render DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 120 ${owcomm_render_test_env})
endif()
