# cohort::odl: ODL overlays (docs/odl.md): the language, its diagnostics, and the
# static scene an overlay makes (walls with their openings cut, obstacles, objects).
# Plain data: no Box2D, no cairo.
add_library(cohort_odl STATIC
  src/overlay.cpp
  src/lexer.cpp
  src/parser.cpp
  src/load_overlay.cpp
  src/heightmap.cpp
  src/describe.cpp
  src/diagnostic_kinds.cpp
  src/check_overlay.cpp
  src/walls.cpp
  src/scene.cpp
  src/find_point.cpp
)
add_library(cohort::odl ALIAS cohort_odl)
target_include_directories(cohort_odl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(cohort_odl PRIVATE src)
target_link_libraries(cohort_odl PUBLIC cohort::support cohort::runtime)
cohort_set_warnings(cohort_odl)
