#include "rsec/core/robot/robot_collision_world.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "rsec/core/world/detail/fcl_models.h"

namespace rsec {

struct RobotCollisionWorld::Models {
  std::vector<std::unique_ptr<const detail::Geometry>> links;    // none for a link without geometry
  std::vector<std::unique_ptr<const detail::Geometry>> objects;  // none for an object without geometry
};

namespace {

std::unique_ptr<const detail::Geometry> modelOf(const TriangleMesh& mesh, const std::vector<Shape>& shapes) {
  auto model = std::make_unique<const detail::Geometry>(mesh, shapes);
  return model->empty() ? nullptr : std::move(model);
}

std::pair<int, int> ordered(std::pair<int, int> p) { return {std::min(p.first, p.second), std::max(p.first, p.second)}; }

const fcl::Transform3d kIdentity = fcl::Transform3d::Identity();

}  // namespace

TriangleMesh WorldObject::displayMesh() const {
  TriangleMesh out = mesh;
  for (const Shape& s : shapes) out.append(s.tessellated());
  return out;
}

RobotCollisionWorld::RobotCollisionWorld(RobotModel robot, std::vector<WorldObject> environment,
                                         AllowedContacts allowed)
    : robot_(std::move(robot)), limits_(robot_.jointLimits()), objects_(std::move(environment)) {
  auto models = std::make_unique<Models>();
  for (const RobotLink& link : robot_.links()) models->links.push_back(modelOf(link.collision, link.shapes));
  for (const WorldObject& o : objects_) models->objects.push_back(modelOf(o.mesh, o.shapes));
  auto& disabled = allowed.links;
  for (auto& p : disabled) p = ordered(p);
  for (const auto& p : robot_.adjacentLinks()) disabled.push_back(p);
  std::sort(disabled.begin(), disabled.end());
  std::sort(allowed.link_objects.begin(), allowed.link_objects.end());
  const int n = static_cast<int>(models->links.size()), m = static_cast<int>(models->objects.size());
  for (int a = 0; a < n; ++a) {
    if (!models->links[a]) continue;
    for (int b = a + 1; b < n; ++b)
      if (models->links[b] && !std::binary_search(disabled.begin(), disabled.end(), std::pair{a, b}))
        self_pairs_.emplace_back(a, b);
    for (int o = 0; o < m; ++o)
      if (models->objects[o] &&
          !std::binary_search(allowed.link_objects.begin(), allowed.link_objects.end(), std::pair{a, o}))
        object_pairs_.emplace_back(a, o);
  }
  models_ = std::move(models);
}

RobotCollisionWorld::RobotCollisionWorld(RobotModel robot, const TriangleMesh& environment,
                                         std::vector<std::pair<int, int>> disabled)
    : RobotCollisionWorld(std::move(robot), {WorldObject{"world", environment, {}}}, {std::move(disabled), {}}) {}

RobotCollisionWorld::~RobotCollisionWorld() = default;

std::optional<std::pair<int, int>> RobotCollisionWorld::firstContact(const std::vector<Eigen::Isometry3d>& poses) const {
  const auto& links = models_->links;
  for (const auto& [l, o] : object_pairs_)
    if (detail::inContact(*links[l], poses[l], *models_->objects[o], kIdentity)) return std::pair{l, -1 - o};
  for (const auto& [a, b] : self_pairs_)
    if (detail::inContact(*links[a], poses[a], *links[b], poses[b])) return std::pair{a, b};
  return std::nullopt;
}

bool RobotCollisionWorld::isValid(const JointState& q) const {
  return limits_.inBounds(q) && !firstContact(robot_.linkPoses(q));
}

std::string RobotCollisionWorld::whyInvalid(const JointState& q) const {
  if (q.size() != limits_.dimension())
    return std::to_string(q.size()) + " values for " + std::to_string(limits_.dimension()) + " joints";
  if (const int i = limits_.firstOutOfBounds(q); i >= 0) {
    const JointLimits& j = limits_.joints()[i];
    std::ostringstream out;
    out << j.name << " = " << q[i] << " beyond ";
    if (j.continuous) out << "[-pi, pi)";
    else out << "[" << j.lower << ", " << j.upper << "]";
    return out.str();
  }
  const auto contact = firstContact(robot_.linkPoses(q));
  if (!contact) return {};
  const auto [a, b] = *contact;
  return robot_.links()[a].name + " - " + (b < 0 ? objects_[-1 - b].name : robot_.links()[b].name);
}

double RobotCollisionWorld::clearanceLowerBound(const JointState& q, double rel_err, double enough) const {
  const auto poses = robot_.linkPoses(q);
  const auto& links = models_->links;
  // The least distance so far is all a pair must beat: each is asked only up to it.
  double c = enough;
  for (const auto& [l, o] : object_pairs_)
    if (robot_.linkMoves(l))
      c = std::min(c, detail::distanceLowerBound(*links[l], poses[l], *models_->objects[o], kIdentity, rel_err, c));
  for (const auto& [a, b] : self_pairs_) {
    const int moving = robot_.linkMoves(a) + robot_.linkMoves(b);
    if (moving > 0)
      c = std::min(c,
                   detail::distanceLowerBound(*links[a], poses[a], *links[b], poses[b], rel_err, c * moving) / moving);
  }
  return c;
}

}  // namespace rsec
