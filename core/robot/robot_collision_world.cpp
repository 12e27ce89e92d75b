#include "rsec/core/robot/robot_collision_world.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "rsec/core/world/detail/fcl_models.h"

namespace rsec {

struct RobotCollisionWorld::Models {
  std::vector<std::unique_ptr<const detail::Geometry>> links;  // none for a link without geometry
  std::unique_ptr<const detail::Geometry> environment;
};

namespace {

std::unique_ptr<const detail::Geometry> modelOf(const TriangleMesh& mesh, const std::vector<Shape>& shapes) {
  auto model = std::make_unique<const detail::Geometry>(mesh, shapes);
  return model->empty() ? nullptr : std::move(model);
}

std::pair<int, int> ordered(std::pair<int, int> p) { return {std::min(p.first, p.second), std::max(p.first, p.second)}; }

}  // namespace

RobotCollisionWorld::RobotCollisionWorld(RobotModel robot, const TriangleMesh& environment,
                                         std::vector<std::pair<int, int>> disabled)
    : robot_(std::move(robot)), limits_(robot_.jointLimits()) {
  auto models = std::make_unique<Models>();
  for (const RobotLink& link : robot_.links()) models->links.push_back(modelOf(link.collision, link.shapes));
  models->environment = modelOf(environment, {});
  for (auto& p : disabled) p = ordered(p);
  for (const auto& p : robot_.adjacentLinks()) disabled.push_back(p);
  std::sort(disabled.begin(), disabled.end());
  const int n = static_cast<int>(models->links.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (models->links[a] && models->links[b] && !std::binary_search(disabled.begin(), disabled.end(), std::pair{a, b}))
        self_pairs_.emplace_back(a, b);
  models_ = std::move(models);
}

RobotCollisionWorld::~RobotCollisionWorld() = default;

bool RobotCollisionWorld::isValid(const JointState& q) const {
  if (!limits_.inBounds(q)) return false;
  const auto poses = robot_.linkPoses(q);
  const auto& links = models_->links;
  if (models_->environment)
    for (std::size_t l = 0; l < links.size(); ++l)
      if (links[l] && detail::inContact(*links[l], poses[l], *models_->environment, fcl::Transform3d::Identity()))
        return false;
  for (const auto& [a, b] : self_pairs_)
    if (detail::inContact(*links[a], poses[a], *links[b], poses[b])) return false;
  return true;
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
  const auto poses = robot_.linkPoses(q);
  const auto& links = models_->links;
  const auto name = [&](std::size_t l) { return robot_.links()[l].name; };
  if (models_->environment)
    for (std::size_t l = 0; l < links.size(); ++l)
      if (links[l] && detail::inContact(*links[l], poses[l], *models_->environment, fcl::Transform3d::Identity()))
        return name(l) + " - world";
  for (const auto& [a, b] : self_pairs_)
    if (detail::inContact(*links[a], poses[a], *links[b], poses[b])) return name(a) + " - " + name(b);
  return {};
}

double RobotCollisionWorld::clearanceLowerBound(const JointState& q, double rel_err) const {
  const auto poses = robot_.linkPoses(q);
  const auto& links = models_->links;
  double c = std::numeric_limits<double>::infinity();
  if (models_->environment)
    for (std::size_t l = 0; l < links.size(); ++l)
      if (links[l] && robot_.linkMoves(static_cast<int>(l)))
        c = std::min(c, detail::distanceLowerBound(*links[l], poses[l], *models_->environment,
                                                   fcl::Transform3d::Identity(), rel_err));
  for (const auto& [a, b] : self_pairs_) {
    const int moving = robot_.linkMoves(a) + robot_.linkMoves(b);
    if (moving > 0)
      c = std::min(c, detail::distanceLowerBound(*links[a], poses[a], *links[b], poses[b], rel_err) / moving);
  }
  return c;
}

}  // namespace rsec
