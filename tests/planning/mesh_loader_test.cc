#include "planning/geometry/mesh_loader.h"

#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "planning/geometry/detail/mesh_import_gate.h"

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

const char* kCubeObj =
    "mtllib /etc/passwd\n"  // must never be opened
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

const char* kTrianglePly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 "
    "1 2\n";

const char* kTriangleDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";

TEST_CASE("meshes are read from bytes in each supported format") {
  SECTION("OBJ, quads triangulated, scaled") {
    const Mesh dut = loadMesh(kCubeObj, MeshFormat::kObj, 0.1);
    CHECK(dut.triangles->triangles.size() == 12);
    CHECK(localHalfExtents(dut).x() == Approx(0.1));
  }
  SECTION("PLY") {
    CHECK(loadMesh(kTrianglePly, MeshFormat::kPly).triangles->triangles.size() == 1);
  }
  SECTION("Collada") {
    CHECK(loadMesh(kTriangleDae, MeshFormat::kCollada).triangles->triangles.size() == 1);
  }
}

TEST_CASE("bytes that are not a mesh are refused with a reason") {
  CHECK_THROWS_AS(loadMesh("", MeshFormat::kStl), MeshError);
  CHECK_THROWS_AS(loadMesh("this is not a mesh", MeshFormat::kStl), MeshError);
  CHECK_THROWS_AS(loadMesh("ply\ngarbage", MeshFormat::kPly), MeshError);
  CHECK_THROWS_AS(loadMesh("v 0 0 0\n", MeshFormat::kObj), MeshError);  // no triangles
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, -1.0), Catch::Contains("scale"));
}

TEST_CASE("a mesh that sends the importer into an endless loop is stopped, not waited for") {
  // assimp 5.2.5 spins forever on a PLY header cut short; the child that
  // parses it is ended by its CPU limit and the caller gets a reason.
  MeshLimits limits;
  limits.cpu_seconds = 1.0;
  limits.wall_seconds = 300.0;  // the CPU limit, not the clock, must end it
  CHECK_THROWS_WITH(
      loadMesh("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::kPly, 1.0, limits),
      Catch::Contains("CPU time"));
  // And a child stuck without using CPU is ended by the clock.
  limits.cpu_seconds = 30.0;
  limits.wall_seconds = 0.5;
  CHECK_THROWS_WITH(
      loadMesh("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::kPly, 1.0, limits),
      Catch::Contains("CPU time") || Catch::Contains("longer than"));
  // The process that asked goes on reading meshes.
  CHECK(loadMesh(kTrianglePly, MeshFormat::kPly).triangles->triangles.size() == 1);
}

TEST_CASE("a mesh over the byte, vertex or triangle limits is refused") {
  MeshLimits limits;
  limits.max_bytes = 64;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits),
                    Catch::Contains("over the limit of 64"));
  limits = MeshLimits{};
  limits.max_triangles = 11;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits),
                    Catch::Contains("more than 11 triangles"));
  limits = MeshLimits{};
  limits.max_vertices = 7;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits),
                    Catch::Contains("more than 7 vertices"));
  limits.max_vertices = 8;
  CHECK(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits).triangles->vertices.size() == 8);
}

TEST_CASE("the same bytes are imported once: their triangles, or why they have none, are kept") {
  const std::string triangle =
      std::string(kTrianglePly).replace(4, 17, "format ascii 1.0\ncomment kept\n");
  const MeshCacheStats before = meshCacheStats();
  const Mesh first = loadMesh(triangle, MeshFormat::kPly);
  const Mesh again = loadMesh(triangle, MeshFormat::kPly);
  CHECK(again.triangles == first.triangles);  // one copy, shared
  CHECK(loadMesh(triangle, MeshFormat::kPly, 2.0).triangles->vertices[1].x() == Approx(2.0));
  CHECK(first.triangles->vertices[1].x() == Approx(1.0));  // scaling copies
  const MeshCacheStats after = meshCacheStats();
  CHECK(after.misses == before.misses + 1);
  CHECK(after.hits == before.hits + 2);
  CHECK(after.entries == before.entries + 1);

  std::string first_reason, second_reason;
  try {
    loadMesh("ply\nnot a kept mesh", MeshFormat::kPly);
  } catch (const MeshError& error) {
    first_reason = error.what();
  }
  try {
    loadMesh("ply\nnot a kept mesh", MeshFormat::kPly);
  } catch (const MeshError& error) {
    second_reason = error.what();
  }
  CHECK_FALSE(first_reason.empty());
  CHECK(second_reason == first_reason);
  CHECK(meshCacheStats().hits == after.hits + 1);
  // Other limits are another question: the outcome may differ.
  MeshLimits fewer;
  fewer.max_triangles = 0;
  CHECK_THROWS_WITH(loadMesh(triangle, MeshFormat::kPly, 1.0, fewer),
                    Catch::Contains("more than 0 triangles"));
}

TEST_CASE(
    "with every importer busy, a caller that will not wait is refused and one that waits is "
    "served") {
  // The gate itself, with imports that end when the test says: the
  // importer's own speed (a hanging PLY crashes at once under ASan) is not
  // what is tested.
  detail::MeshImportGate gate(2, 1 << 20);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  const auto blocked = [&]() -> detail::MeshImportGate::Imported {
    released.wait();
    return {std::string("never mind"), true};
  };
  const auto at_once = []() -> detail::MeshImportGate::Imported {
    return {std::make_shared<const TriangleMesh>(), true};
  };
  const MeshLimits limits;
  std::vector<std::thread> holding;
  std::atomic<int> holders{0};
  for (const char* bytes : {"first", "second"}) {
    holding.emplace_back([&, bytes] {
      ++holders;
      gate.outcome(bytes, MeshFormat::kObj, limits, std::chrono::seconds(60), blocked);
    });
  }
  while (holders < 2) std::this_thread::yield();
  // Both slots are taken once both holders are inside; wait until they are.
  for (int i = 0; i < 1000 && gate.stats().misses < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(gate.stats().misses == 2);
  CHECK_THROWS_AS(
      gate.outcome("third", MeshFormat::kObj, limits, std::chrono::milliseconds(0), at_once),
      MeshImporterBusy);
  CHECK(gate.stats().busy == 1);
  detail::MeshImportGate::Outcome waited;  // Catch2 asserts on this thread only
  std::thread patient([&] {
    waited = gate.outcome("third", MeshFormat::kObj, limits, std::chrono::seconds(60), at_once);
  });
  release.set_value();
  patient.join();
  CHECK(std::holds_alternative<std::shared_ptr<const TriangleMesh>>(waited));
  for (auto& thread : holding) thread.join();
  // Kept: each again is a hit, and a failure comes back as it was.
  const auto again =
      gate.outcome("first", MeshFormat::kObj, limits, std::chrono::milliseconds(0), at_once);
  CHECK(std::get<std::string>(again) == "never mind");
  CHECK(gate.stats().hits == 1);
  CHECK(gate.stats().entries == 3);
}

TEST_CASE("the kept outcomes are bounded: the least recently used go first") {
  detail::MeshImportGate gate(1, 3 * 64 + 3 * 10);  // room for three short reasons
  const MeshLimits limits;
  const auto reason = []() -> detail::MeshImportGate::Imported {
    return {std::string("0123456789"), true};
  };
  for (const char* bytes : {"a", "b", "c"})
    gate.outcome(bytes, MeshFormat::kObj, limits, {}, reason);
  gate.outcome("a", MeshFormat::kObj, limits, {}, reason);  // a is the newest now
  gate.outcome("d", MeshFormat::kObj, limits, {}, reason);  // b goes
  CHECK(gate.stats().entries == 3);
  const auto misses = gate.stats().misses;
  gate.outcome("a", MeshFormat::kObj, limits, {}, reason);
  CHECK(gate.stats().misses == misses);
  gate.outcome("b", MeshFormat::kObj, limits, {}, reason);
  CHECK(gate.stats().misses == misses + 1);
  // An outcome of the machine, not of the bytes, is not kept.
  const auto timed_out = []() -> detail::MeshImportGate::Imported {
    return {std::string("took too long"), false};
  };
  gate.outcome("e", MeshFormat::kObj, limits, {}, timed_out);
  gate.outcome("e", MeshFormat::kObj, limits, {}, timed_out);
  CHECK(gate.stats().misses == misses + 3);
}

TEST_CASE("mesh format names") {
  MeshFormat format;
  CHECK(parseMeshFormat("dae", &format));
  CHECK(format == MeshFormat::kCollada);
  CHECK_FALSE(parseMeshFormat("fbx", &format));
}

}  // namespace
}  // namespace reachgraph
