# Real responses of a running server against schemas/, with ajv from npm.
add_test(NAME schema:responses
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.sh $<TARGET_FILE:reachgraph-server> ${PROJECT_SOURCE_DIR})
set_tests_properties(schema:responses PROPERTIES TIMEOUT 600)
