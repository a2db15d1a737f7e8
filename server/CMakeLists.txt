# The service layer: the durable job store, the worker pool, the HTTP
# routes (cpp-httplib) and reachgraph-server.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian builds cpp-httplib as a shared library: its .pc carries the defines
# the header's layout must agree with.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(reachgraph_server
  job_store.cc
  worker_pool.cc
  plan_runner.cc
  http_service.cc
)
target_include_directories(reachgraph_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_server
  PUBLIC reachgraph_api Threads::Threads
  PRIVATE SQLite::SQLite3 PkgConfig::HTTPLIB reachgraph_warnings)

add_executable(reachgraph-server main.cc)
target_link_libraries(reachgraph-server PRIVATE reachgraph_server CLI11::CLI11 spdlog::spdlog reachgraph_warnings)
