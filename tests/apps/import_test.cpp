// `rsec import` on damaged and hostile files: a refusal exits 2 and writes
// nothing; whatever it writes passes `rsec roadmap check`; no input under
// 10 MB makes it use much more memory than an ordinary import.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "command.h"
#include "files.h"
#include "ompl_archives.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

using test::runRsec;

class Import : public test::EasyOmplFiles {
 protected:
  // Imports `bytes` written as `name`; the output is checked when written
  // and must not exist when refused (nor any temporary beside it).
  test::CommandResult importOf(const std::string& name, const std::string& bytes, const std::string& flags = "") {
    std::filesystem::remove_all(dir_.file("out"));
    std::filesystem::create_directory(dir_.file("out"));
    dir_.write(name, bytes);
    const bool archive = !name.ends_with(".graphml");
    const std::string out = dir_.file("out/r.h5");
    auto r = test::runRsecMeasured(std::string("import ") + (archive ? "--ompl " : "--graphml ") + dir_.file(name) +
                                   " -s easy -o " + out + " " + flags);
    if (r.code == 0) {
      const auto check = runRsec("roadmap check " + out);
      EXPECT_EQ(check.code, 0) << name << ": " << check.output;
    } else {
      EXPECT_EQ(r.code, 2) << name << ": " << r.output;
      EXPECT_TRUE(std::filesystem::is_empty(dir_.file("out"))) << name << " left a file";
    }
    return r;
  }

  test::TempDir dir_;
};

// OMPL's PRMstar grows by the clock, so the files (and which mutations
// survive) differ from run to run: the unmutated files are the accepted ones
// every run has, and each mutation is refused or passes the check.
TEST_F(Import, RefusalsExitTwoAndWriteNothingAndAcceptedFilesPassTheCheck) {
  EXPECT_EQ(importOf("m.ompl", files_->archive).code, 0);
  EXPECT_EQ(importOf("m.graphml", files_->graphml).code, 0);
  std::mt19937_64 rng(5);
  int refused = 0;
  for (int i = 0; i < 30; ++i) {
    const bool archive = i % 2 == 0;
    const auto r = importOf(archive ? "m.ompl" : "m.graphml", test::mutated(archive ? files_->archive : files_->graphml, rng));
    refused += r.code != 0;
  }
  EXPECT_GT(refused, 10);
  const auto cut = importOf("cut.ompl", files_->archive.substr(0, files_->archive.size() / 2));
  EXPECT_NE(cut.output.find("cut.ompl: offset "), std::string::npos) << cut.output;
  EXPECT_NE(cut.output.find("cut short"), std::string::npos) << cut.output;
}

TEST_F(Import, InvalidVerticesAndMotionsAreRefusedOrDroppedOnRequest) {
  Roadmap g;
  State far = scenario_->start;
  far.t.x() = 1e308;
  for (const State& s : {scenario_->start, far, scenario_->goal}) g.addVertex(s);
  g.addEdge(0, 1), g.addEdge(1, 2);
  exportPlannerData(dir_.file("far.ompl"), g, *scenario_);
  const std::string bytes = test::readText(dir_.file("far.ompl"));
  const auto refused = importOf("far.ompl", bytes);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.output.find("vertex 1 lies outside the scenario's bounds (1 such; --drop-invalid"), std::string::npos)
      << refused.output;
  const auto dropped = importOf("far.ompl", bytes, "--drop-invalid");
  ASSERT_EQ(dropped.code, 0) << dropped.output;
  EXPECT_NE(dropped.output.find("2 vertices, 0 edges"), std::string::npos) << dropped.output;
  EXPECT_NE(dropped.output.find("after dropping 1 vertices out of bounds"), std::string::npos) << dropped.output;
}

TEST_F(Import, NoInputMakesItAllocateWhatTheFileCannotDescribe) {
  const long ordinary = importOf("prm.ompl", files_->archive).peak_rss_kb;
  ASSERT_GT(ordinary, 0);
  std::string big_count = files_->archive, big_state = files_->archive;
  const std::uint64_t huge = 1ULL << 40;
  std::memcpy(&big_count[0x35], &huge, 8);   // vertex count
  std::memcpy(&big_state[0x7d], &huge, 8);   // vertex 0's state length
  std::string deep;
  while (deep.size() < 9'000'000) deep += "<graph>";
  std::string wide = files_->graphml;  // 9 MB of comments: read, but nothing held for them
  wide.insert(wide.find("<graph "), std::string(9'000'000, ' ').replace(0, 4, "<!--").replace(8'999'996, 3, "-->"));
  for (const auto& [name, bytes] : {std::pair{"count.ompl", big_count}, {"state.ompl", big_state},
                                    {"deep.graphml", deep}, {"wide.graphml", wide}}) {
    const auto r = importOf(name, bytes);
    EXPECT_LT(r.peak_rss_kb, ordinary + 200'000) << name << " (ordinary import: " << ordinary << " kB)";
  }
}

}  // namespace
}  // namespace rsec
