reachgraph_add_tests(reachgraph_api_tests
  strict_json_test.cc
  request_reader_test.cc
  inline_cell_reader_test.cc
  problem_test.cc
  writers_test.cc
  urscript_writer_test.cc
  plan_end_to_end_test.cc
  plan_verify_test.cc
  outcome_names_test.cc
)
target_link_libraries(reachgraph_api_tests PRIVATE reachgraph_api)
target_compile_definitions(reachgraph_api_tests PRIVATE REACHGRAPH_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  REACHGRAPH_SCHEMAS_DIR="${PROJECT_SOURCE_DIR}/schemas")
