#include "mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>

#include "input_error.h"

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
  return mesh;
}

}  // namespace rsec
