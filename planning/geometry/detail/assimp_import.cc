#include "planning/geometry/detail/assimp_import.h"

#include <cmath>
#include <cstring>
#include <memory>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace reachgraph::detail {

namespace {

constexpr const char* kMemoryFileStem = "reachgraph_mesh";

// A read-only stream over the caller's bytes.
class ByteStream : public Assimp::IOStream {
 public:
  explicit ByteStream(std::string_view bytes) : bytes_(bytes) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t available = (bytes_.size() - position_) / size;
    const size_t items = std::min(count, available);
    std::memcpy(buffer, bytes_.data() + position_, items * size);
    position_ += items * size;
    return items;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? position_ : bytes_.size();
    if (base + offset > bytes_.size()) return aiReturn_FAILURE;
    position_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string_view bytes_;
  size_t position_ = 0;
};

// Serves the one in-memory file and nothing else: an OBJ's `mtllib` or a
// Collada's external reference can never reach the file system.
class MemoryOnlyIoSystem : public Assimp::IOSystem {
 public:
  MemoryOnlyIoSystem(std::string name, std::string_view bytes)
      : name_(std::move(name)), bytes_(bytes) {}
  bool Exists(const char* file) const override { return name_ == file; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (name_ != file || std::strchr(mode, 'w') != nullptr) return nullptr;
    return new ByteStream(bytes_);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::string name_;
  std::string_view bytes_;
};

}  // namespace

const char* meshExtension(MeshFormat format) {
  switch (format) {
    case MeshFormat::kStl:
      return "stl";
    case MeshFormat::kObj:
      return "obj";
    case MeshFormat::kPly:
      return "ply";
    case MeshFormat::kCollada:
      return "dae";
  }
  return "stl";
}

TriangleMesh importMeshBytes(std::string_view bytes, MeshFormat format, const MeshLimits& limits) {
  const std::string name = std::string(kMemoryFileStem) + "." + meshExtension(format);
  Assimp::Importer importer;
  importer.SetIOHandler(new MemoryOnlyIoSystem(name, bytes));  // the importer owns it
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_FindDegenerates | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw MeshError(std::string("not a readable ") + meshExtension(format) +
                    " mesh: " + importer.GetErrorString());
  }
  TriangleMesh triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const std::size_t base = triangles.vertices.size();
    if (base + mesh->mNumVertices > limits.max_vertices) {
      throw MeshError("mesh has more than " + std::to_string(limits.max_vertices) + " vertices");
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d vertex(p.x, p.y, p.z);
      if (!vertex.allFinite()) throw MeshError("mesh has a vertex that is not a finite number");
      triangles.vertices.push_back(vertex);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      if (triangles.triangles.size() >= limits.max_triangles) {
        throw MeshError("mesh has more than " + std::to_string(limits.max_triangles) +
                        " triangles");
      }
      std::array<int, 3> triangle{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw MeshError("mesh has a face with a vertex it does not hold");
        triangle[k] = static_cast<int>(base + face.mIndices[k]);
      }
      triangles.triangles.push_back(triangle);
    }
  }
  if (triangles.triangles.empty()) {
    throw MeshError(std::string("the ") + meshExtension(format) + " data holds no triangles");
  }
  return triangles;
}

}  // namespace reachgraph::detail
