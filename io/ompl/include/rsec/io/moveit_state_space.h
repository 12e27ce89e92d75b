#pragma once
// The layout in which MoveIt stores a planning group's states
// (moveit_planners_ompl's ModelBasedStateSpace, model_based_state_space.cpp:
// serialize writes an int tag, then the group's variables as doubles), as
// an OMPL state space: OMPL's own PlannerDataStorage then reads and writes
// MoveIt's roadmap archives (store_planner_data) for rsec. Its signature is
// computeSignature's for a space of unknown type and the group's variable
// count. States are the variables in rsec's joint order, which for a chain
// group is MoveIt's.
#include <ompl/base/StateSpace.h>

namespace rsec {

class MoveItLayoutSpace : public ompl::base::StateSpace {
 public:
  class StateType : public ompl::base::State {
   public:
    int tag = -1;
    double* values = nullptr;
  };

  explicit MoveItLayoutSpace(unsigned variables);
  unsigned int getDimension() const override { return variables_; }
  double getMaximumExtent() const override { return 1.0; }
  double getMeasure() const override { return 1.0; }
  void enforceBounds(ompl::base::State*) const override {}
  bool satisfiesBounds(const ompl::base::State*) const override { return true; }
  void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  bool equalStates(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override { return nullptr; }
  ompl::base::State* allocState() const override;
  void freeState(ompl::base::State* state) const override;
  unsigned int getSerializationLength() const override { return sizeof(int) + variables_ * sizeof(double); }
  void serialize(void* serialization, const ompl::base::State* state) const override;
  void deserialize(ompl::base::State* state, const void* serialization) const override;

 private:
  unsigned variables_;
};

}  // namespace rsec
