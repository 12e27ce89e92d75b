#pragma once
// Meshes through assimp, with OMPL.app's post-processing and node transforms,
// so a pose places the robot where OMPL.app would.
#include <string>

#include "rsec/core/world/mesh.h"

namespace rsec {

// Triangles of every mesh of every node, node transforms accumulated from the
// root. Throws InputError for a missing, unreadable or triangle-free file.
TriangleMesh loadMesh(const std::string& path);

}  // namespace rsec
