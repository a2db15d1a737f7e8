reachgraph_add_tests(reachgraph_api_tests
  strict_json_test.cc
  request_reader_test.cc
  writers_test.cc
)
target_link_libraries(reachgraph_api_tests PRIVATE reachgraph_api)
