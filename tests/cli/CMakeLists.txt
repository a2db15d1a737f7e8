# The command-line program, end to end: real files in, JSON and exit codes out.
add_test(NAME cli:commands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:reachgraph> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(cli:commands PROPERTIES TIMEOUT 300)
