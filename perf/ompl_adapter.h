#pragma once
// OMPL set up on an rsec scenario: SE3StateSpace with the scenario's bounds,
// our collision world as validity checker, OMPL's default motion resolution.
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "scenario.h"

namespace rsec::perf {

inline State fromOmpl(const ompl::base::State* s) {
  const auto* se3 = s->as<ompl::base::SE3StateSpace::StateType>();
  const auto& r = se3->rotation();
  State out;
  out.t = {se3->getX(), se3->getY(), se3->getZ()};
  out.q = Eigen::Quaterniond(r.w, r.x, r.y, r.z);
  return out;
}

inline ompl::base::SpaceInformationPtr omplSpaceFor(const Scenario& s) {
  auto space = std::make_shared<ompl::base::SE3StateSpace>();
  ompl::base::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) bounds.setLow(i, s.space.bounds().min[i]), bounds.setHigh(i, s.space.bounds().max[i]);
  space->setBounds(bounds);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([&s](const ompl::base::State* st) { return s.world->isValid(fromOmpl(st)); });
  si->setStateValidityCheckingResolution(SE3Space::kDefaultSegmentFraction);
  si->setup();
  return si;
}

}  // namespace rsec::perf
