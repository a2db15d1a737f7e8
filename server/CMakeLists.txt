# The service layer: the durable job store and the worker pool now; the
# HTTP routes, configuration and main come with the rest of issue 5.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

add_library(reachgraph_server
  job_store.cc
  worker_pool.cc
)
target_include_directories(reachgraph_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_server
  PUBLIC reachgraph_api Threads::Threads
  PRIVATE SQLite::SQLite3 reachgraph_warnings)
