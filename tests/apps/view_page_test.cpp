// rsec view's page without a browser: what goes in, thinning of large
// roadmaps, and names that could end the page's script.
#include "view/view_page.h"

#include <gtest/gtest.h>

#include "rsec/core/random.h"
#include "rsec/io/scenario_file.h"

namespace {

TEST(ViewPage, EmbedsThreeJsAndTheDataWithoutLeavingMarkers) {
  const rsec::Scenario s = rsec::loadScenario("easy");
  const auto meshes = rsec::loadScenarioMeshes(rsec::parseScenarioFile(rsec::resolveScenarioPath("easy")));
  rsec::Roadmap g;
  g.addVertex(s.start);
  g.addVertex(s.goal);
  g.addEdge(0, 1);
  const std::string page = rsec::app::viewPage(s, meshes.robot, meshes.world,
                                               {{"a</script><b>", &g, 1.0, std::vector<rsec::State>{s.start, s.goal}}},
                                               "/*the three.js source*/");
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
  const std::string page = rsec::app::viewPage(s, none, none, {{"big", &g, std::nullopt, std::nullopt}}, "");
  EXPECT_NE(page.find("showing 159800 of 319600 edges (one in 2)"), std::string::npos);
  EXPECT_NE(page.find(R"("edges_shown":159800)"), std::string::npos);
  EXPECT_EQ(page.find(R"("path":")"), std::string::npos);  // no query answer, no animation
}

}  // namespace
