// rsec view's page without a browser: what goes in, thinning of large
// roadmaps, and names that could end the page's script.
#include "view/view_page.h"
#include "view/view_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rsec/core/base/random.h"
#include "rsec/io/scenario_file.h"

namespace {

TEST(ViewPage, EmbedsThreeJsAndTheDataWithoutLeavingMarkers) {
  const rsec::Scenario s = rsec::loadScenario("easy");
  const auto meshes = rsec::loadScenarioMeshes(rsec::parseScenarioFile(rsec::resolveScenarioPath("easy")));
  rsec::Roadmap g;
  g.addVertex(s.start);
  g.addVertex(s.goal);
  g.addEdge(0, 1);
  rsec::app::ViewScene scene = rsec::app::viewSceneOf(s, meshes.robot, meshes.world);
  scene.roadmaps.push_back(
      rsec::app::viewRoadmapOf(s, "a</script><b>", g, 1.0, std::optional(std::vector<rsec::State>{s.start, s.goal})));
  const std::string page = rsec::app::viewPage(scene, "/*the three.js source*/");
  EXPECT_NE(page.find("/*the three.js source*/"), std::string::npos);
  EXPECT_EQ(page.find("/*RSEC_SCENE_DATA*/"), std::string::npos);
  EXPECT_EQ(page.find("/*RSEC_THREE_JS*/"), std::string::npos);
  EXPECT_EQ(page.find("a</script>"), std::string::npos);  // written a<\/script>, as JSON allows
  EXPECT_NE(page.find(R"("name":"a<\/script><b>")"), std::string::npos);
  EXPECT_NE(page.find(R"("vertex_count":2)"), std::string::npos);
  EXPECT_NE(page.find(R"("path":")"), std::string::npos);
}

TEST(ViewPage, ThinsTheEdgesOfALargeRoadmapAndSaysSo) {
  const rsec::Scenario s = rsec::loadScenario("easy");
  const rsec::TriangleMesh none = rsec::makeBox({0, 0, 0}, {1, 1, 1});
  rsec::Roadmap g;  // 800 vertices, all pairs: 319,600 edges
  rsec::Rng rng(1);
  for (int i = 0; i < 800; ++i) g.addVertex(s.space.sampleUniform(rng));
  for (rsec::VertexId u = 0; u < 800; ++u)
    for (rsec::VertexId v = u + 1; v < 800; ++v) g.addEdge(u, v);
  ASSERT_GT(g.edgeCount(), rsec::app::kMaxViewEdges);
  rsec::app::ViewScene scene = rsec::app::viewSceneOf(s, none, none);
  scene.roadmaps.push_back(rsec::app::viewRoadmapOf(s, "big", g, std::nullopt, std::nullopt));
  const std::string page = rsec::app::viewPage(scene, "");
  EXPECT_NE(page.find("showing 159800 of 319600 edges (one in 2)"), std::string::npos);
  EXPECT_NE(page.find(R"("edges_shown":159800)"), std::string::npos);
  EXPECT_EQ(page.find(R"("path":")"), std::string::npos);  // no query answer, no animation
}

// A robot arm: its links with geometry, posed along the path by forward
// kinematics, frames a joint-space step of at most 1 % of the diagonal apart;
// its vertices at the wrist, its states the joint values.
TEST(ViewPage, AnArmIsItsLinksPosedAlongTheMotion) {
  rsec::TriangleMesh world;
  const rsec::RobotScenario s = rsec::loadRobotScenario("panda_shelf", rsec::EndpointCheck::Require, &world);
  EXPECT_FALSE(world.vertices.empty());
  const rsec::app::ViewScene scene = rsec::app::viewSceneOf(s, world);
  const auto& robot = s.world->robot();
  std::size_t with_geometry = 0;
  for (const auto& link : robot.links()) with_geometry += !link.collision.vertices.empty();
  EXPECT_EQ(scene.links.size(), with_geometry);
  EXPECT_EQ(scene.state_names.size(), 7u);
  EXPECT_NE(scene.points_are.find("panda_link7"), std::string::npos) << scene.points_are;
  rsec::JointRoadmap g(s.space);
  g.addVertex(s.start), g.addVertex(s.goal);
  g.addEdge(0, 1);
  const auto v = rsec::app::viewRoadmapOf(s, "arm", g, std::nullopt, std::optional(std::vector{s.start, s.goal}));
  ASSERT_TRUE(v.path);
  const double d = s.space.distance(s.start, s.goal);
  EXPECT_EQ(v.path->size(), static_cast<std::size_t>(std::ceil(d / (0.01 * s.diagonal()))) + 1);
  const auto last = robot.linkPoses(s.goal);
  std::size_t drawn = 0;
  for (std::size_t link = 0; link < robot.links().size(); ++link) {
    if (robot.links()[link].collision.vertices.empty()) continue;
    EXPECT_LT((v.path->back()[drawn].t - last[link].translation()).norm(), 1e-12);
    EXPECT_LT(v.path->back()[drawn++].q.angularDistance(Eigen::Quaterniond(last[link].rotation())), 1e-9);
  }
  EXPECT_EQ(v.states.size(), 14u);
  EXPECT_EQ(v.states[7], s.goal[0]);
  EXPECT_NEAR(v.path_length, d, 1e-12);
  const std::string page = rsec::app::viewPage({scene.name, scene.box, world, scene.links, scene.state_names,
                                                scene.points_are, {v}}, "");
  EXPECT_NE(page.find(R"("state_names":["panda_joint1")"), std::string::npos);
}

}  // namespace
