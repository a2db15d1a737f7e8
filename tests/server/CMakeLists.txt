reachgraph_add_tests(reachgraph_server_tests
  test_server.cc
  job_store_test.cc
  worker_pool_test.cc
  http_hostile_input_test.cc
  plan_routes_test.cc
  service_routes_test.cc
  plan_result_cache_test.cc
  openapi_document_test.cc
)
# SQLite directly too: a test writes a row the store itself never would.
find_package(SQLite3 REQUIRED)
# httplib's client for the route tests (its target comes from server/).
target_link_libraries(reachgraph_server_tests PRIVATE reachgraph_server SQLite::SQLite3
  PkgConfig::HTTPLIB)
target_compile_definitions(reachgraph_server_tests PRIVATE REACHGRAPH_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
