reachgraph_add_tests(reachgraph_server_tests
  job_store_test.cc
  worker_pool_test.cc
)
target_link_libraries(reachgraph_server_tests PRIVATE reachgraph_server)
