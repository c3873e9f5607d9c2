# Tests of the web console: addresses and tokens, control messages, the feed, the
# server spoken to byte for byte. The browser tests (label browser) are in browser/.
cohort_add_test(console_tests SOURCES endpoint_test.cpp control_message_test.cpp console_feed_test.cpp
                console_server_test.cpp LIBS cohort::console nlohmann_json::nlohmann_json)
target_compile_definitions(console_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
add_subdirectory(browser)
