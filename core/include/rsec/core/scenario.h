#pragma once
// A motion-planning problem: the space, the collision world, start and goal.
#include <cstdint>
#include <memory>
#include <string>

#include "rsec/core/collision_world.h"
#include "rsec/core/se3_space.h"

namespace rsec {

struct Scenario {
  std::string name;
  std::string source;        // the .cfg it was read from
  std::uint64_t hash = 0;    // of the .cfg and its meshes: tells roadmaps of different scenarios apart
  SE3Space space;
  std::unique_ptr<const CollisionWorld> world;
  State start;
  State goal;

  // The drift bound and the query rules are relative to this.
  double workspaceDiagonal() const { return space.bounds().diagonal(); }
};

}  // namespace rsec
