// MoveIt's stored roadmaps: archives that OMPL's own PlannerDataStorage
// writes of a state space that serialises as MoveIt's ModelBasedStateSpace
// does (an int tag, then the group's variables; a space of unknown type),
// read as the Panda's roadmap; and rsec's export in that layout, which the
// same space reads back through OMPL.
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/SpaceInformation.h>

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "files.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

namespace ob = ompl::base;

// As moveit_planners_ompl's model_based_state_space.cpp serialises its states.
class MoveItLikeSpace : public ob::StateSpace {
 public:
  struct StateType : ob::State {
    int tag = 7;
    double* values = nullptr;
  };
  explicit MoveItLikeSpace(unsigned n) : n_(n) {}
  unsigned int getDimension() const override { return n_; }
  double getMaximumExtent() const override { return 1; }
  double getMeasure() const override { return 1; }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State*) const override { return true; }
  void copyState(ob::State* d, const ob::State* s) const override {
    std::memcpy(d->as<StateType>()->values, s->as<StateType>()->values, n_ * sizeof(double));
    d->as<StateType>()->tag = s->as<StateType>()->tag;
  }
  double distance(const ob::State*, const ob::State*) const override { return 0; }
  bool equalStates(const ob::State*, const ob::State*) const override { return false; }
  void interpolate(const ob::State*, const ob::State*, double, ob::State*) const override {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override { return nullptr; }
  ob::State* allocState() const override {
    auto* s = new StateType;
    s->values = new double[n_];
    return s;
  }
  void freeState(ob::State* s) const override {
    delete[] s->as<StateType>()->values;
    delete s->as<StateType>();
  }
  unsigned int getSerializationLength() const override { return n_ * sizeof(double) + sizeof(int); }
  void serialize(void* out, const ob::State* s) const override {
    *reinterpret_cast<int*>(out) = s->as<StateType>()->tag;
    std::memcpy(reinterpret_cast<char*>(out) + sizeof(int), s->as<StateType>()->values, n_ * sizeof(double));
  }
  void deserialize(ob::State* s, const void* in) const override {
    s->as<StateType>()->tag = *reinterpret_cast<const int*>(in);
    std::memcpy(s->as<StateType>()->values, reinterpret_cast<const char*>(in) + sizeof(int), n_ * sizeof(double));
  }

 private:
  unsigned n_;
};

class MoveItArchive : public ::testing::Test {
 protected:
  RobotScenario panda = loadRobotScenario("panda_shelf");
  ob::SpaceInformationPtr si = std::make_shared<ob::SpaceInformation>(std::make_shared<MoveItLikeSpace>(7));
  std::vector<JointState> states{panda.start, panda.goal, 0.5 * (panda.start + panda.goal)};
};

TEST_F(MoveItArchive, MoveItsLayoutIsReadAsTheGroupsJoints) {
  ob::PlannerData data(si);
  std::vector<ob::State*> owned;
  for (const JointState& q : states) {
    owned.push_back(si->allocState());
    std::memcpy(owned.back()->as<MoveItLikeSpace::StateType>()->values, q.data(), 7 * sizeof(double));
    data.addVertex(ob::PlannerDataVertex(owned.back()));
  }
  data.addEdge(0, 2), data.addEdge(2, 0), data.addEdge(2, 1), data.addEdge(1, 2);
  data.decoupleFromPlanner();  // the data clones the states
  for (ob::State* s : owned) si->freeState(s);
  std::ostringstream out;
  ob::PlannerDataStorage().store(data, out);
  const std::string bytes = out.str();
  const auto in = importPlannerDataImage("moveit.ompl", std::as_bytes(std::span(bytes)), panda);
  EXPECT_TRUE(in.moveit_layout);
  ASSERT_EQ(in.roadmap.vertexCount(), 3u);
  EXPECT_EQ(in.roadmap.edgeCount(), 2u);
  for (VertexId v = 0; v < 3; ++v) EXPECT_EQ(in.roadmap.state(v), states[v]) << v;
  // A group of another size is refused, naming both layouts.
  const RobotScenario other = [] {
    test::TempDir d;
    d.write("r.cfg", "[problem]\nurdf=" + std::string(RSEC_DATA_DIR) + "/robots/panda/panda.urdf\nstart=0 0 0 -2 0 1 0\ngoal=0 0 0 -2 0 1 0\n");
    return loadRobotScenario(d.file("r.cfg"), EndpointCheck::Skip);
  }();
  ob::SpaceInformationPtr six = std::make_shared<ob::SpaceInformation>(std::make_shared<MoveItLikeSpace>(6));
  ob::PlannerData small(six);
  std::ostringstream out6;
  ob::PlannerDataStorage().store(small, out6);
  const std::string bytes6 = out6.str();
  try {
    importPlannerDataImage("six.ompl", std::as_bytes(std::span(bytes6)), other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MoveIt's ModelBasedStateSpace of 7 variables"), std::string::npos) << e.what();
  }
}

TEST_F(MoveItArchive, RsecsExportInMoveItsLayoutLoadsInOmplAndBack) {
  JointRoadmap g(panda.space.metric());
  for (const JointState& q : states) g.addVertex(q);
  g.addEdge(0, 2), g.addEdge(1, 2);
  test::TempDir dir;
  exportPlannerData(dir.file("m.ompl"), g, panda, true);
  ob::PlannerData loaded(si);
  ob::PlannerDataStorage().load(dir.file("m.ompl").c_str(), loaded);
  ASSERT_EQ(loaded.numVertices(), 3u);
  EXPECT_EQ(loaded.numEdges(), 4u);  // both directions
  for (unsigned v = 0; v < 3; ++v) {
    const auto* s = loaded.getVertex(v).getState()->as<MoveItLikeSpace::StateType>();
    EXPECT_EQ(s->tag, -1);
    EXPECT_EQ(JointState(Eigen::Map<const JointState>(s->values, 7)), states[v]) << v;
  }
  const auto back = importPlannerData(dir.file("m.ompl"), panda);
  EXPECT_TRUE(back.moveit_layout);
  EXPECT_EQ(back.roadmap.edgeCount(), 2u);
}

}  // namespace
}  // namespace rsec
