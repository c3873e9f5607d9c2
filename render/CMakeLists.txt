# cohort::render: pictures of runs (docs/pictures.md). A run record of world states
# over an overlay, drawn to PNG and SVG with cairo. No Box2D: the console draws runs
# of real robots and replays of logs with it as the simulator does.
add_library(cohort_render STATIC
  src/world_state.cpp
  src/run_record.cpp
  src/render_options.cpp
  src/x11_colour.cpp
  src/robot_palette.cpp
  src/scale_bar.cpp
  src/text.cpp
  src/legend.cpp
  src/extent.cpp
  src/picture_frame.cpp
  src/canvas.cpp
  src/draw_overlay.cpp
  src/draw_world.cpp
  src/draw_trails.cpp
  src/draw_marks.cpp
  src/draw_bands.cpp
  src/picture.cpp
  src/file_output.cpp
  src/svg_text.cpp
  src/render_png.cpp
  src/render_svg.cpp
)
add_library(cohort::render ALIAS cohort_render)
target_include_directories(cohort_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(cohort_render PRIVATE src)
target_link_libraries(cohort_render PUBLIC cohort::odl cohort::runtime PRIVATE PkgConfig::CAIRO)
cohort_set_warnings(cohort_render)
