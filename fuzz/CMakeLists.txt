# libFuzzer targets (clang only), built with -DREACHGRAPH_FUZZ=ON in a tree
# whose every target is instrumented (scripts/fuzz.sh sets the flags). Each
# target feeds bytes to one reader that faces clients and accepts only the
# errors that reader documents; anything else, a crash or a sanitizer
# report, is a finding.
function(reachgraph_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} reachgraph_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

reachgraph_add_fuzzer(strict_json_fuzz reachgraph_api)
reachgraph_add_fuzzer(request_reader_fuzz reachgraph_api)
reachgraph_add_fuzzer(base64_fuzz reachgraph_api)
reachgraph_add_fuzzer(urdf_reader_fuzz reachgraph_planning)
reachgraph_add_fuzzer(mesh_loader_fuzz reachgraph_planning)
