#pragma once

// The shipped examples/ for tests whose target defines REACHGRAPH_EXAMPLES_DIR.

#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

namespace reachgraph::testing {

/// The bytes of examples/<name>; the test fails when it cannot be read.
inline std::string exampleFile(const std::string& name) {
  std::ifstream file(std::string(REACHGRAPH_EXAMPLES_DIR) + "/" + name);
  REQUIRE(file);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

}  // namespace reachgraph::testing
