#include "rsec/io/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <algorithm>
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

bool hasArea(const TriangleMesh& mesh) {
  return std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const auto& t) {
    const auto& v = mesh.vertices;
    return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).squaredNorm() > 0;
  });
}

}  // namespace

TriangleMesh loadMesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "mesh file not found");
  Assimp::Importer importer;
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
