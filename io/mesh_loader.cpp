#include "rsec/io/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "rsec/io/errors.h"

namespace rsec {

namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D v = transform * mesh.mVertices[i];
      out.vertices.emplace_back(v.x, v.y, v.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines, sorted apart by SortByPType
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

// assimp may open other files than the mesh (a COLLADA file's external
// references, an OBJ's material library): only the mesh itself is read, so
// what a scenario loads is what its hash covers, and nothing else on the
// machine is touched.
class OnlyTheMesh : public Assimp::DefaultIOSystem {
 public:
  explicit OnlyTheMesh(std::filesystem::path mesh) : mesh_(std::filesystem::absolute(mesh).lexically_normal()) {}
  bool Exists(const char* file) const override { return allowed(file) && DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return allowed(file) && std::string_view(mode).find_first_of("wa+") == std::string_view::npos
               ? DefaultIOSystem::Open(file, mode)
               : nullptr;
  }

 private:
  bool allowed(const char* file) const { return std::filesystem::absolute(file).lexically_normal() == mesh_; }
  std::filesystem::path mesh_;
};

// assimp holds about 15 times a mesh file's size while it loads (a binary
// STL of 10^6 triangles, 50 MB, peaks at 750 MB), so larger files are
// refused before it starts, unless RSEC_MAX_MESH_MB allows them.
std::uintmax_t meshByteLimit() {
  constexpr std::uintmax_t kDefaultMegabytes = 64;
  const char* env = std::getenv("RSEC_MAX_MESH_MB");
  std::uintmax_t mb = kDefaultMegabytes;
  if (env && *env) {
    const auto [end, ec] = std::from_chars(env, env + std::strlen(env), mb);
    if (ec != std::errc{} || *end) throw InputError("RSEC_MAX_MESH_MB", "", "not a whole number of megabytes");
  }
  return mb << 20;
}

bool hasArea(const TriangleMesh& mesh) {
  return std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const auto& t) {
    const auto& v = mesh.vertices;
    return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).squaredNorm() > 0;
  });
}

}  // namespace

TriangleMesh loadMesh(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(path))
    throw InputError(path, "", fs::exists(path) ? "not a regular file (a directory, FIFO or device)" : "mesh file not found");
  if (const auto bytes = fs::file_size(path), limit = meshByteLimit(); bytes > limit)
    throw InputError(path, "", "a mesh file of " + std::to_string(bytes >> 20) + " MB, beyond the limit of " +
                                   std::to_string(limit >> 20) + " MB (loading needs about 15 times its size in "
                                   "memory; RSEC_MAX_MESH_MB raises the limit)");
  Assimp::Importer importer;
  importer.SetIOHandler(new OnlyTheMesh(path));  // the importer owns it
  // The flags OMPL.app's RigidBodyGeometry uses.
  const aiScene* scene = importer.ReadFile(path, aiProcess_GenNormals | aiProcess_Triangulate |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                                     aiProcess_OptimizeGraph);
  if (!scene || !scene->mRootNode)
    throw InputError(path, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw InputError(path, "", "mesh has no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throw InputError(path, "vertex " + std::to_string(i), "not finite");
  if (!hasArea(mesh)) throw InputError(path, "", "every triangle is degenerate (zero area)");
  return mesh;
}

}  // namespace rsec
