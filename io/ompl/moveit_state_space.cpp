#include "rsec/io/moveit_state_space.h"

#include <cmath>
#include <cstring>

namespace rsec {

namespace {
const MoveItLayoutSpace::StateType* stateOf(const ompl::base::State* s) { return s->as<MoveItLayoutSpace::StateType>(); }
MoveItLayoutSpace::StateType* stateOf(ompl::base::State* s) { return s->as<MoveItLayoutSpace::StateType>(); }
}  // namespace

MoveItLayoutSpace::MoveItLayoutSpace(unsigned variables) : variables_(variables) { setName("moveit_group"); }

void MoveItLayoutSpace::copyState(ompl::base::State* destination, const ompl::base::State* source) const {
  std::memcpy(stateOf(destination)->values, stateOf(source)->values, variables_ * sizeof(double));
  stateOf(destination)->tag = stateOf(source)->tag;
}

double MoveItLayoutSpace::distance(const ompl::base::State* a, const ompl::base::State* b) const {
  double d = 0;
  for (unsigned i = 0; i < variables_; ++i) d += std::pow(stateOf(a)->values[i] - stateOf(b)->values[i], 2);
  return std::sqrt(d);
}

bool MoveItLayoutSpace::equalStates(const ompl::base::State* a, const ompl::base::State* b) const {
  return std::memcmp(stateOf(a)->values, stateOf(b)->values, variables_ * sizeof(double)) == 0;
}

void MoveItLayoutSpace::interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                                    ompl::base::State* state) const {
  for (unsigned i = 0; i < variables_; ++i)
    stateOf(state)->values[i] = stateOf(from)->values[i] + t * (stateOf(to)->values[i] - stateOf(from)->values[i]);
}

ompl::base::State* MoveItLayoutSpace::allocState() const {
  auto* s = new StateType();
  s->values = new double[variables_];
  return s;
}

void MoveItLayoutSpace::freeState(ompl::base::State* state) const {
  delete[] stateOf(state)->values;
  delete stateOf(state);
}

void MoveItLayoutSpace::serialize(void* serialization, const ompl::base::State* state) const {
  std::memcpy(serialization, &stateOf(state)->tag, sizeof(int));
  std::memcpy(static_cast<char*>(serialization) + sizeof(int), stateOf(state)->values, variables_ * sizeof(double));
}

void MoveItLayoutSpace::deserialize(ompl::base::State* state, const void* serialization) const {
  std::memcpy(&stateOf(state)->tag, serialization, sizeof(int));
  std::memcpy(stateOf(state)->values, static_cast<const char*>(serialization) + sizeof(int), variables_ * sizeof(double));
}

}  // namespace rsec
