reachgraph_add_tests(reachgraph_server_tests
  test_server.cc
  test_database.cc
  job_store_test.cc
  worker_pool_test.cc
  http_hostile_input_test.cc
  plan_routes_test.cc
  service_routes_test.cc
  plan_result_cache_test.cc
  openapi_document_test.cc
)
# SQLite and libpq directly too: a test writes a row the store itself never
# would, and makes the PostgreSQL databases the tests run on.
find_package(SQLite3 REQUIRED)
# httplib's client for the route tests (its target comes from server/).
target_link_libraries(reachgraph_server_tests PRIVATE reachgraph_server SQLite::SQLite3
  PkgConfig::LIBPQ PkgConfig::HTTPLIB)
target_compile_definitions(reachgraph_server_tests PRIVATE REACHGRAPH_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The same job-store and worker-pool tests on PostgreSQL, and the replicas
# of one database, against a real server that the fixture postgres:start
# starts from Debian's binaries in the build tree (on a free port, as an
# unprivileged user) and postgres:stop stops.
set(REACHGRAPH_TEST_POSTGRES_DIR ${CMAKE_BINARY_DIR}/postgres-test)
add_test(NAME postgres:start
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-postgres.sh start ${REACHGRAPH_TEST_POSTGRES_DIR})
set_tests_properties(postgres:start PROPERTIES FIXTURES_SETUP postgres TIMEOUT 120)
add_test(NAME postgres:stop
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-postgres.sh stop ${REACHGRAPH_TEST_POSTGRES_DIR})
set_tests_properties(postgres:stop PROPERTIES FIXTURES_CLEANUP postgres TIMEOUT 120)

add_executable(reachgraph_postgres_tests
  test_server.cc
  test_database.cc
  job_store_test.cc
  worker_pool_test.cc
  replicas_test.cc
)
target_compile_definitions(reachgraph_postgres_tests PRIVATE REACHGRAPH_TEST_POSTGRES
  REACHGRAPH_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_link_libraries(reachgraph_postgres_tests PRIVATE reachgraph_test_support reachgraph_server
  SQLite::SQLite3 PkgConfig::LIBPQ PkgConfig::HTTPLIB reachgraph_warnings)
catch_discover_tests(reachgraph_postgres_tests TEST_PREFIX "reachgraph_postgres_tests:"
  PROPERTIES TIMEOUT ${REACHGRAPH_TEST_TIMEOUT} FIXTURES_REQUIRED postgres
  ENVIRONMENT REACHGRAPH_TEST_POSTGRES_FILE=${REACHGRAPH_TEST_POSTGRES_DIR}/url)

# Three reachgraph-server processes on one PostgreSQL of their own, under
# kill -9, restarts and a database restart (tests/replicas/).
add_test(NAME replicas:kill-and-restart
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/replicas/replicas_test.sh
          $<TARGET_FILE:reachgraph-server> ${PROJECT_SOURCE_DIR})
set_tests_properties(replicas:kill-and-restart PROPERTIES TIMEOUT 240)
