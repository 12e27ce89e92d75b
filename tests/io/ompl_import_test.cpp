// Importing roadmaps that OMPL wrote, damaged: whatever the damage, an
// import either refuses with an InputError or gives a roadmap that, screened
// for defects as `rsec import` does, rsec's own reader and roadmap check
// accept. Held-out inputs: seeded mutations of OMPL PRMstar's own archive
// and GraphML, and hostile XML.
#include <gtest/gtest.h>

#include "files.h"
#include "ompl_archives.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

enum class Format { Archive, GraphML };

ImportedRoadmap import(Format f, const std::string& bytes, const Scenario& s) {
  return f == Format::Archive ? importPlannerDataImage("in", std::as_bytes(std::span(bytes)), s)
                              : importGraphMLImage("in", bytes, s);
}

// Imports, screens and stores as `rsec import --drop-invalid` does, then
// reads the file back and checks it; false when the import refused.
bool importStoreAndCheck(Format f, const std::string& bytes, const Scenario& s, const test::TempDir& dir) {
  ImportedRoadmap in;
  try {
    in = import(f, bytes, s);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("in: ", 0), 0u) << e.what();
    return false;
  }
  const SerialExecutor serial;
  const Roadmap g = withoutDefects(in.roadmap, findDefects(s, in.roadmap, serial));
  saveRoadmap(dir.file("out.h5"), g, {"easy", s.hash, "ompl_import", "{}", 0, rsecVersion(), ""});
  const StoredRoadmap back = loadRoadmap(dir.file("out.h5"));  // throws if rsec's reader refuses it
  const auto problems = checkRoadmap(s, back.roadmap, serial);
  EXPECT_TRUE(problems.empty()) << problems.front();
  return true;
}

using OmplImport = test::EasyOmplFiles;

TEST_F(OmplImport, PrmStarsOwnFilesImportWhole) {
  for (Format f : {Format::Archive, Format::GraphML}) {
    const ImportedRoadmap in = import(f, f == Format::Archive ? files_->archive : files_->graphml, *scenario_);
    EXPECT_EQ(in.roadmap.vertexCount(), in.archive_vertices);
    EXPECT_EQ(2 * in.roadmap.edgeCount(), in.archive_edges);
    EXPECT_TRUE(findDefects(*scenario_, in.roadmap, SerialExecutor()).empty());
  }
}

TEST_F(OmplImport, EveryMutationIsRefusedOrGivesAFileRsecAccepts) {
  const test::TempDir dir;
  for (Format f : {Format::Archive, Format::GraphML}) {
    std::mt19937_64 rng(f == Format::Archive ? 1 : 2);
    std::size_t accepted = 0;
    for (int i = 0; i < 200; ++i)
      accepted += importStoreAndCheck(f, test::mutated(f == Format::Archive ? files_->archive : files_->graphml, rng),
                                      *scenario_, dir);
    EXPECT_GT(accepted, 10u);
  }
}

TEST_F(OmplImport, StatesOutOfBoundsInCollisionOrNotUnitAreCaught) {
  Roadmap g;
  State far = scenario_->start;
  far.t.x() = 1e308;
  for (const State& s : {scenario_->start, far, scenario_->goal}) g.addVertex(s);
  g.addEdge(0, 1), g.addEdge(1, 2), g.addEdge(0, 2);
  const RoadmapDefects d = findDefects(*scenario_, g, SerialExecutor());
  EXPECT_EQ(d.out_of_bounds, std::vector<VertexId>{1});
  const Roadmap kept = withoutDefects(g, d);
  EXPECT_EQ(kept.vertexCount(), 2u);
  EXPECT_EQ(kept.edgeCount(), d.blocked_edges.empty() ? 1u : 0u);
  EXPECT_EQ(kept.ancestors(1)[0], 1u);  // renumbered, each its own ancestor

  // A quaternion far from unit norm in GraphML is refused, not normalised.
  std::string text = files_->graphml;
  const std::string coords = "<data key=\"key0\">";
  const std::size_t qx = text.find(',', text.find(',', text.find(',', text.find(coords)) + 1) + 1) + 1;
  text.replace(qx, text.find(',', qx) - qx, "7");
  EXPECT_NE(test::inputErrorOf([&] { import(Format::GraphML, text, *scenario_); }).find("unit quaternion"),
            std::string::npos);
}

TEST_F(OmplImport, HostileXmlIsRefusedBeforeBoostParsesIt) {
  const auto refusal = [&](const std::string& xml) {
    return test::inputErrorOf([&] { import(Format::GraphML, xml, *scenario_); });
  };
  EXPECT_NE(refusal("<!DOCTYPE g [<!ENTITY a \"aaaa\">]><graphml>&a;</graphml>").find("document type declaration"),
            std::string::npos);
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<graph>";
  EXPECT_NE(refusal(deep).find("nested deeper than 16"), std::string::npos);
  EXPECT_NE(refusal("<graphml><graph><node id=").find("not GraphML: unterminated tag"), std::string::npos);
  // Two nodes of one id, and an edge to an undeclared node.
  const std::string text = files_->graphml;
  const std::size_t first = text.find("<node"), second = text.find("<node", first + 1);
  const std::string node = text.substr(first, second - first);
  EXPECT_NE(refusal(text.substr(0, second) + node + text.substr(second)).find("repeated node ids"), std::string::npos);
  const std::size_t edge = text.find("<edge");
  EXPECT_NE(refusal(text.substr(0, edge) + "<edge source=\"n0\" target=\"n999999\"/>" + text.substr(edge))
                .find("repeated node ids, or edges to undeclared nodes"),
            std::string::npos);
  // A weight beyond a double's range.
  const std::size_t weight = text.find("<data key=\"key1\">", edge) + std::string("<data key=\"key1\">").size();
  EXPECT_NE(refusal(text.substr(0, weight) + "1e999" + text.substr(text.find('<', weight))).find("not GraphML"),
            std::string::npos);
}

}  // namespace
}  // namespace rsec
