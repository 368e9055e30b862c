# renders: off-screen rendering (MuJoCo on OSMesa) and H.264 video encoding (ffmpeg).
# OSMesa is dlopen()ed at run time (libOSMesa.so.8, Debian package libosmesa6), so neither its
# headers nor its library are needed to build, and a binary without it fails only when it renders.
add_library(owcomm_renders
  src/osmesa_context.cpp
  src/overlay.cpp
  src/offscreen_renderer.cpp
  src/inset_and_plot.cpp
  src/video_encoder.cpp
  src/video.cpp
  src/frame_pipeline.cpp
  src/plots.cpp
  src/report.cpp
  src/footprints.cpp
)
add_library(ow::renders ALIAS owcomm_renders)
target_include_directories(owcomm_renders PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# report.html (docs/report.md): summary.json is read with nlohmann_json, plots are drawn by gnuplot
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)  # renderTrajectory's worker threads
target_link_libraries(owcomm_renders PUBLIC mujoco::mujoco PRIVATE ${CMAKE_DL_LIBS} Threads::Threads ow::warnings
                      nlohmann_json::nlohmann_json)
target_compile_features(owcomm_renders PUBLIC cxx_std_20)
set_target_properties(owcomm_renders PROPERTIES POSITION_INDEPENDENT_CODE ON)

# demo and timing tool: a pushed humanoid (plain MuJoCo, joint PD) rendered to video.mp4
add_executable(owcomm-render-demo tools/render_demo.cpp)
target_link_libraries(owcomm-render-demo PRIVATE owcomm_renders ow::warnings)
target_compile_definitions(owcomm-render-demo PRIVATE
  OWCOMM_HUMANOID_MJCF="${OWCOMM_HUMANOID_MJCF}")

# (re)writes report.html of a run folder or a sweep's JSON lines
add_executable(owcomm-report tools/report_tool.cpp)
target_link_libraries(owcomm-report PRIVATE owcomm_renders ow::warnings)
