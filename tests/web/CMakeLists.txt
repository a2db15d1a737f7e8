# The web page: its checked-in bundle against its sources, and the page in
# a real browser (Playwright driving Debian's Chromium) against a server.
add_test(NAME web:bundle COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web_test.sh bundle ${PROJECT_SOURCE_DIR})
add_test(NAME web:viewer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web_test.sh viewer ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# The page's API types (web/src/api_types.d.ts) are what the served OpenAPI
# document makes, and the code that reads answers type-checks against them.
add_test(NAME web:api-types
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web_test.sh types ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# All install from npm on a clean clone: one at a time.
set_tests_properties(web:bundle web:viewer web:api-types PROPERTIES TIMEOUT 600 RESOURCE_LOCK web_npm)
