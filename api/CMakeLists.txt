# The JSON layer: strict parsing, request validation and the writers that turn
# planning types into the contract's JSON. No HTTP here.
add_library(reachgraph_api
  base64.cc
  outcome_names.cc
  problem.cc
  cell_writer.cc
  reachability_writer.cc
  request_error.cc
  request_reader.cc
  detail/read_context.cc
  detail/geometry_reader.cc
  detail/scene_reader.cc
  detail/cell_reader.cc
  result_writer.cc
  result_reader.cc
  urscript_writer.cc
  scene_json.cc
  strict_json.cc
)
target_include_directories(reachgraph_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_api
  PUBLIC reachgraph_planning nlohmann_json::nlohmann_json
  PRIVATE reachgraph_warnings)
