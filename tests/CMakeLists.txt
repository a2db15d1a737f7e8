find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main and the shared fixtures, linked by every layer's tests.
add_library(reachgraph_test_support STATIC
  support/test_main.cc
  support/test_scenes.cc
  support/ur5_chain.cc
)
target_include_directories(reachgraph_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachgraph_test_support PUBLIC reachgraph_planning Catch2::Catch2
  PRIVATE reachgraph_warnings)

# A test case's time limit in CTest; scripts/sanitize.sh raises it, since
# the sanitizer build runs 5-10x slower.
set(REACHGRAPH_TEST_TIMEOUT 300 CACHE STRING "seconds a Catch2 test case may take in CTest")

# reachgraph_add_tests(NAME SOURCES...): one executable per layer, each
# TEST_CASE registered with CTest.
function(reachgraph_add_tests name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE reachgraph_test_support reachgraph_warnings)
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT ${REACHGRAPH_TEST_TIMEOUT})
endfunction()

# Every TEST_CASE name must reach CTest whole.
add_test(NAME test_names COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_names_test.sh)

add_subdirectory(planning)
add_subdirectory(api)
add_subdirectory(cli)
add_subdirectory(server)
add_subdirectory(smoke)
add_subdirectory(schema)
add_subdirectory(web)
