# Benchmarks: programs that print tables. Figures of speed live here, never in tests.
add_executable(collision_bench collision_bench.cc)
target_link_libraries(collision_bench PRIVATE reachgraph_planning reachgraph_warnings)

add_executable(reach_region reach_region.cc)
target_link_libraries(reach_region PRIVATE reachgraph_planning reachgraph_warnings)

add_executable(motion_bench motion_bench.cc)
target_link_libraries(motion_bench PRIVATE reachgraph_api reachgraph_warnings)

add_executable(table1_bench table1_bench.cc)
target_link_libraries(table1_bench PRIVATE reachgraph_api reachgraph_warnings)

add_executable(hostile_bench hostile_bench.cc)
target_link_libraries(hostile_bench PRIVATE reachgraph_server reachgraph_warnings)

add_executable(server_bench server_bench.cc)
target_link_libraries(server_bench PRIVATE reachgraph_server PkgConfig::HTTPLIB reachgraph_warnings)

add_executable(execution_bench execution_bench.cc)
target_link_libraries(execution_bench PRIVATE reachgraph_api reachgraph_warnings)

add_executable(clutter_bench clutter_bench.cc)
target_link_libraries(clutter_bench PRIVATE reachgraph_api reachgraph_warnings)

add_executable(seed_bench seed_bench.cc)
target_link_libraries(seed_bench PRIVATE reachgraph_api reachgraph_warnings)
