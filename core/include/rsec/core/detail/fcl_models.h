#pragma once
// FCL's BVH model of a triangle mesh and the distance between two placed
// models: what the rigid-body and the robot collision worlds share.
#include <fcl/geometry/bvh/BVH_model.h>

#include "rsec/core/mesh.h"

namespace rsec::detail {

using BvhModel = fcl::BVHModel<fcl::OBBRSSd>;

// The mesh must have triangles.
void buildBvh(BvhModel& model, const TriangleMesh& mesh);

bool inContact(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b);

// A lower bound on the distance within a factor 1 + rel_err of it (0 in
// contact); rel_err = 0 gives the distance.
double distanceLowerBound(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b,
                          const fcl::Transform3d& pose_b, double rel_err);

}  // namespace rsec::detail
