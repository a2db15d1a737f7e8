#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "planning/collision/collision_world.h"
#include "planning/detail/digest_builder.h"
#include "planning/motion/roadmap.h"
#include "planning/motion/roadmap_cache.h"
#include "planning/robot/builtin_cells.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

bool sameRoadmap(const Roadmap& a, const Roadmap& b) {
  if (a.vertexCount() != b.vertexCount() || a.edgeCount() != b.edgeCount()) return false;
  for (int v = 0; v < a.vertexCount(); ++v) {
    if (a.vertex(v) != b.vertex(v) || a.edges(v).size() != b.edges(v).size()) return false;
    for (std::size_t e = 0; e < a.edges(v).size(); ++e) {
      const RoadmapEdge &x = a.edges(v)[e], &y = b.edges(v)[e];
      if (x.to != y.to || x.id != y.id || x.length != y.length) return false;
    }
  }
  return true;
}

Digest256 keyOf(const char* text) {
  detail::DigestBuilder key;
  key.add(std::string(text));
  return key.value();
}

TEST_CASE(
    "a roadmap read back from its bytes is the same, and bytes that do not check out are refused") {
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  RoadmapOptions options;
  options.vertices = 200;
  const auto built = Roadmap::build(world, 0, cell->robots[0], options);
  const Digest256 key = keyOf("a roadmap's key");
  const std::string bytes = built->serialized(key);
  const auto read = Roadmap::deserialized(bytes, key, 6);
  REQUIRE(read);
  CHECK(sameRoadmap(*built, *read));
  CHECK(read->nearest(cell->robots[0].home, 5) == built->nearest(cell->robots[0].home, 5));

  CHECK_FALSE(Roadmap::deserialized(bytes, keyOf("another key"), 6));  // another robot or table
  CHECK_FALSE(Roadmap::deserialized(bytes, key, 7));                   // another chain
  CHECK_FALSE(Roadmap::deserialized(bytes.substr(0, bytes.size() / 2), key, 6));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;  // one bit of a vertex or an edge: the checksum says so
  CHECK_FALSE(Roadmap::deserialized(flipped, key, 6));
  CHECK_FALSE(Roadmap::deserialized("", key, 6));
}

TEST_CASE("with a roadmap directory, a roadmap built is written there for the next process") {
  const std::filesystem::path directory = std::filesystem::temp_directory_path() /
                                          ("reachgraph-roadmaps-" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  RoadmapCache roadmaps;  // this test's own
  roadmaps.setDirectory(directory.string());
  const auto cell = builtinCell("dual_ur5");
  const CollisionWorld world(*cell, {});
  RoadmapOptions options;
  options.vertices = 150;
  options.seed = 424242;  // a key no other test uses
  bool built = false;
  const auto roadmap =
      roadmaps.get(keyOf("roadmap file test"), world, 0, cell->robots[0], options, &built);
  CHECK(built);
  CHECK(roadmaps.fileStats().saved == 1);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    ++files;
    CHECK(entry.path().extension() == ".roadmap");
    std::ifstream file(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    // What the next process reads: the same roadmap (its key is the file's name).
    CHECK(bytes.str().size() > 1000);
  }
  CHECK(files == 1);
  // The next process: a cache of its own on the same directory reads it.
  RoadmapCache next;
  next.setDirectory(directory.string());
  bool rebuilt = true;
  const auto read_back =
      next.get(keyOf("roadmap file test"), world, 0, cell->robots[0], options, &rebuilt);
  CHECK_FALSE(rebuilt);
  CHECK(next.fileStats().loaded == 1);
  CHECK(read_back->vertexCount() == roadmap->vertexCount());
  CHECK(read_back->edgeCount() == roadmap->edgeCount());
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace reachgraph
