# curl against a real server on a free port.
add_test(NAME smoke:server
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh $<TARGET_FILE:reachgraph-server> ${PROJECT_SOURCE_DIR}/examples
          $<TARGET_FILE:reachgraph>)
set_tests_properties(smoke:server PROPERTIES TIMEOUT 600)
