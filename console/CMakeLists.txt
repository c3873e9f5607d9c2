# cohort::console: the web console (docs/console.md). A run's scene and frames as JSON,
# the page (web/, plain ES modules built into the program), and the server that
# serves it and takes the operator's controls: `mlab run --serve`, `mlab watch`.
# Boost.Beast is in src/console_server.cpp alone: it is slow to compile.

# The page, as mlab serves it (each file at /<name>).
set(COHORT_CONSOLE_WEB_FILES
  index.html
  console.css
  main.js
  connection.js
  view.js
  map.js
  panels.js
  joystick.js
  controls.js
  actions.js
)
list(TRANSFORM COHORT_CONSOLE_WEB_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/web/ OUTPUT_VARIABLE web_paths)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -D OUTPUT=${web_assets_cpp} -D ROOT=${CMAKE_CURRENT_SOURCE_DIR}/web
          "-D FILES=${COHORT_CONSOLE_WEB_FILES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  DEPENDS ${web_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "Building the console's page into the program"
  VERBATIM)

add_library(cohort_console STATIC
  src/endpoint.cpp
  src/token.cpp
  src/find_web_asset.cpp
  src/scene.cpp
  src/frame.cpp
  src/console_feed.cpp
  src/progress_kind.cpp
  src/control_message.cpp
  src/console.cpp
  src/watched_team.cpp
  src/watch.cpp
  src/serve_request.cpp
  src/run_console.cpp
  src/console_input.cpp
  ${web_assets_cpp}
  src/console_server.cpp
)
add_library(cohort::console ALIAS cohort_console)
target_include_directories(cohort_console PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(cohort_console PRIVATE src)
target_link_libraries(cohort_console PUBLIC cohort::mlab cohort::body PRIVATE Boost::headers nlohmann_json::nlohmann_json)
cohort_set_warnings(cohort_console)
