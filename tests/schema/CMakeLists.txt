# Real responses of a running server against schemas/, with ajv from npm.
add_test(NAME schema:responses
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.sh $<TARGET_FILE:reachgraph-server> ${PROJECT_SOURCE_DIR})
set_tests_properties(schema:responses PROPERTIES TIMEOUT 600)

# The OpenAPI document the server serves, linted by @redocly/cli's
# recommended rules (tools/openapi/): refs that resolve, an operationId each.
add_test(NAME schema:openapi-lint
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/openapi-lint.sh $<TARGET_FILE:reachgraph-server>)
set_tests_properties(schema:openapi-lint PROPERTIES TIMEOUT 600)
