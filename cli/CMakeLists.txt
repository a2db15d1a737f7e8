# The reachgraph command-line program: a thin main over the api library.
add_executable(reachgraph
  main.cc
  commands.cc
)
target_link_libraries(reachgraph PRIVATE reachgraph_api CLI11::CLI11 reachgraph_warnings)
