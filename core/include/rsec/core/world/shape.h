#pragma once
// A geometric primitive as URDF and MoveIt describe one: a box, sphere,
// cylinder or cone, posed in its owner's frame. Collision checking uses
// FCL's own shape of it (exact, not tessellated); a tessellation serves only
// for drawing.
#include <Eigen/Geometry>

#include "rsec/core/world/mesh.h"

namespace rsec {

struct Shape {
  enum class Kind { kBox, kSphere, kCylinder, kCone };
  Kind kind = Kind::kBox;
  // box: the side lengths along x, y, z; sphere: the radius in x;
  // cylinder and cone: the radius in x and the length along z in y (the
  // cone's tip at +length/2), as URDF and shape_msgs/SolidPrimitive have them.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();

  // The farthest any point of the shape lies from its owner's origin, or more.
  double reach() const;
  // A mesh that encloses the shape, for drawing it.
  TriangleMesh tessellated() const;
};

}  // namespace rsec
