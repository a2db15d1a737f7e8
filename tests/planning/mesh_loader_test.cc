#include "planning/geometry/mesh_loader.h"

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

namespace reachgraph {
namespace {

const char* kCubeObj =
    "mtllib /etc/passwd\n"  // must never be opened
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

const char* kTrianglePly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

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
  CHECK_THROWS_WITH(loadMesh("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::kPly, 1.0, limits),
                    Catch::Contains("CPU time"));
  // And a child stuck without using CPU is ended by the clock.
  limits.cpu_seconds = 30.0;
  limits.wall_seconds = 0.5;
  CHECK_THROWS_WITH(loadMesh("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::kPly, 1.0, limits),
                    Catch::Contains("CPU time") || Catch::Contains("longer than"));
  // The process that asked goes on reading meshes.
  CHECK(loadMesh(kTrianglePly, MeshFormat::kPly).triangles->triangles.size() == 1);
}

TEST_CASE("a mesh over the byte, vertex or triangle limits is refused") {
  MeshLimits limits;
  limits.max_bytes = 64;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits), Catch::Contains("over the limit of 64"));
  limits = MeshLimits{};
  limits.max_triangles = 11;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits), Catch::Contains("more than 11 triangles"));
  limits = MeshLimits{};
  limits.max_vertices = 7;
  CHECK_THROWS_WITH(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits), Catch::Contains("more than 7 vertices"));
  limits.max_vertices = 8;
  CHECK(loadMesh(kCubeObj, MeshFormat::kObj, 1.0, limits).triangles->vertices.size() == 8);
}

TEST_CASE("the same bytes are imported once: their triangles, or why they have none, are kept") {
  const std::string triangle = std::string(kTrianglePly).replace(4, 17, "format ascii 1.0\ncomment kept\n");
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
  CHECK_THROWS_WITH(loadMesh(triangle, MeshFormat::kPly, 1.0, fewer), Catch::Contains("more than 0 triangles"));
}

TEST_CASE("with every importer busy, a caller that will not wait is refused and one that waits is served") {
  REQUIRE(kMeshImportSlots == 2);
  const std::string hanging = "ply\nformat ascii 1.0\nelement vertex 3\n";
  std::vector<std::thread> spinning;
  for (std::size_t i = 0; i < kMeshImportSlots; ++i) {
    spinning.emplace_back([&, i] {
      MeshLimits limits;
      limits.cpu_seconds = 1.0;
      limits.memory_bytes += i;  // another key: each takes a child of its own
      CHECK_THROWS_AS(loadMesh(hanging, MeshFormat::kPly, 1.0, limits), MeshError);
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string triangle = std::string(kTrianglePly).replace(4, 17, "format ascii 1.0\ncomment waits\n");
  MeshLimits impatient;
  impatient.slot_wait_seconds = 0.0;
  CHECK_THROWS_AS(loadMesh(triangle, MeshFormat::kPly, 1.0, impatient), MeshImporterBusy);
  CHECK(meshCacheStats().busy >= 1);
  MeshLimits patient;
  patient.slot_wait_seconds = 60.0;
  CHECK(loadMesh(triangle, MeshFormat::kPly, 1.0, patient).triangles->triangles.size() == 1);
  for (auto& thread : spinning) thread.join();
}

TEST_CASE("mesh format names") {
  MeshFormat format;
  CHECK(parseMeshFormat("dae", &format));
  CHECK(format == MeshFormat::kCollada);
  CHECK_FALSE(parseMeshFormat("fbx", &format));
}

}  // namespace
}  // namespace reachgraph
