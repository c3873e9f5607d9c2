# The web console in a real browser: Debian's chromium driven by puppeteer-core (its
# package-lock.json here; scripts/setup runs npm ci), against the mlab of this build.
# ctest label browser; each scenario is a test of its own.
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(WARNING "node not found: the browser tests are not registered (bash scripts/setup installs it)")
  return()
endif()
set(COHORT_BROWSER_SCENARIOS
  "draws the overlay and moving robots"
  "draws a corpus mission"
  "the steps advance"
  "pause stops simulated time"
  "dragging the joystick east turns the team east"
  "the Aggressiveness slider changes the robots reported parameters"
  "a trait the robots declare gets a slider that moves them, and their refusals show"
  "robots out there move on the page and a slider reaches them"
  "mlab watch shows a running team and forwards its pause to the run"
  "without the token the handshake gets 401 and the robots receive nothing"
)
foreach(scenario IN LISTS COHORT_BROWSER_SCENARIOS)
  add_test(NAME "console_browser::${scenario}"
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/console_browser_test.mjs "${scenario}"
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties("console_browser::${scenario}" PROPERTIES
    LABELS browser
    ENVIRONMENT "MLAB=$<TARGET_FILE:mlab>;TEMPERAMENT=$<TARGET_FILE:temperament>;SIMSERVER=$<TARGET_FILE:simserver>;SCOUTS=$<TARGET_FILE:scouts>;COHORT_MISSIONS_DIR=${PROJECT_SOURCE_DIR}/missions;COHORT_CORPUS_DIR=${COHORT_CORPUS_DIR};PUPPETEER_SKIP_DOWNLOAD=1"
    SKIP_REGULAR_EXPRESSION "skipped: the MissionLab corpus is not at "
    TIMEOUT 300)
endforeach()
