// What a new user meets first, tried as one would: outputs that would
// replace an input, old option spellings, --help and --version, a robot
// roadmap whose scenario changed, and progress on long work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "command.h"
#include "files.h"

namespace {

namespace fs = std::filesystem;
using Result = rsec::test::CommandResult;
Result rsec(const std::string& args) { return ::rsec::test::runRsec(args); }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class FirstContact : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"easy.cfg", "easy_env.obj", "easy_robot.obj"})
      fs::copy_file(std::string(RSEC_DATA_DIR) + "/scenarios/" + f, dir.file(f));
    ASSERT_EQ(rsec("generate -q -s " + cfg() + " -n 100 -o " + dir.file("e.h5")).code, 0);
  }
  std::string cfg() const { return dir.file("easy.cfg"); }
  // The command is refused with exit 2 and the message, and the file is as it was.
  void expectRefusedKeeping(const std::string& args, const std::string& file, const std::string& message) {
    const std::string before = rsec::test::readText(file);
    const Result r = rsec(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "rsec: error: ")) << r.output;
    EXPECT_TRUE(contains(r.output, message)) << args << "\n" << r.output;
    EXPECT_EQ(rsec::test::readText(file), before) << file;
  }
  rsec::test::TempDir dir;
};

TEST_F(FirstContact, NoOutputReplacesAnInputOrAnotherOutput) {
  const std::string e = dir.file("e.h5");
  const std::string is_input = "is also an input of this command";
  expectRefusedKeeping("generate -q -s " + cfg() + " -n 100 -o " + cfg(), cfg(), is_input);
  expectRefusedKeeping("generate -q -s " + cfg() + " -n 100 -o " + dir.file("easy_env.obj"), dir.file("easy_env.obj"), is_input);
  expectRefusedKeeping("sparsify -q " + e + " -o " + cfg(), cfg(), is_input);
  expectRefusedKeeping("sparsify -q " + e + " -o " + dir.file("easy_robot.obj"), dir.file("easy_robot.obj"), is_input);
  expectRefusedKeeping("sparsify -q " + e + " -o " + dir.file("s.h5") + " --profile " + dir.file("s.h5"), e,
                       "given for two outputs");
  expectRefusedKeeping("export " + e + " --ompl " + dir.file("x") + " --graphml " + dir.file("x"), e, "given for two outputs");
  expectRefusedKeeping("view --scenario " + cfg() + " " + e + " -o " + dir.file("easy_env.obj"), dir.file("easy_env.obj"),
                       is_input);
  EXPECT_FALSE(fs::exists(dir.file("s.h5")));
  EXPECT_FALSE(fs::exists(dir.file("x")));
  // The scenario still loads: nothing was replaced.
  EXPECT_EQ(rsec("roadmap check " + e).code, 0);
}

TEST_F(FirstContact, EvaluateChecksEveryInputBeforeAnyWork) {
  ASSERT_EQ(rsec("generate -q -s cubicles -n 100 -o " + dir.file("c.h5")).code, 0);
  const Result r = rsec("evaluate --original " + dir.file("e.h5") + " --sparse " + dir.file("c.h5"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "c.h5: attribute scenario_hash: built for another scenario")) << r.output;
  EXPECT_FALSE(contains(r.output, "compression")) << "no row before the refusal:\n" << r.output;
  EXPECT_EQ(rsec("evaluate --original " + dir.file("e.h5") + " --queries 0").code, 2);
}

TEST_F(FirstContact, OldSpellingsAreRefusedNamingTheNewOnes) {
  const std::string e = dir.file("e.h5"), out = dir.file("o.h5");
  const std::vector<std::pair<std::string, std::string>> renamed{
      {"sparsify " + e + " -o " + out + " --method spanner --k 3", "--spanner-k"},
      {"sparsify " + e + " -o " + out + " --method hybrid --spanner-k 3", "taken by spanner, not by the hybrid method"},
      {"generate -s easy -n 50 -o " + out + " --preset quick", "now --setting"},
      {"generate -s easy -n 50 -o " + out + " --planner ompl-prmstar", "now --generator (rsec or ompl)"},
      {"plan " + e + " --queries " + dir.file("q.txt"), "now --query-file"},
      {"batch --quick --generator knn --dry-run --out " + dir.file("b"), "'knn' is now 'rsec'"},
      {"sparsify " + e + " -o " + out + " --drift 5", "drift: 5.0 is outside (0, 1]"},
      {"sparsify " + e + " -o " + out + " --method spanner --seed 3", "its seed is --spanner-seed"},
      {"sparsify " + e + " -o " + out + " --method greedy_spanner --stretch 2", "--greedy-stretch"},
  };
  for (const auto& [args, message] : renamed) {
    const Result r = rsec(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "rsec: error: ")) << r.output;
    EXPECT_TRUE(contains(r.output, message)) << args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(rsec("sparsify -q " + e + " -o " + out + " --method spanner --spanner-k 3").code, 0);
  EXPECT_EQ(rsec("sparsify -q " + e + " -o " + dir.file("h.h5") + " --method hybrid --hybrid-k 2").code, 0);
}

TEST_F(FirstContact, HelpFitsA100ColumnTerminalAndNamesTypes) {
  const Result version = rsec("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_TRUE(version.output.starts_with("rsec ")) << version.output;
  for (const char* cmd : {"", "generate", "sparsify", "evaluate", "plan", "batch", "repair", "import", "export", "view"}) {
    const Result help = rsec(std::string(cmd) + " --help");
    EXPECT_EQ(help.code, 0) << cmd;
    std::istringstream lines(help.output);
    for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 100u) << cmd << ": " << line;
  }
  const std::string sparsify = rsec("sparsify --help").output;
  EXPECT_TRUE(contains(sparsify, "--drift FLOAT")) << sparsify;
  EXPECT_TRUE(contains(sparsify, "--spanner-k UINT")) << sparsify;
  EXPECT_FALSE(contains(sparsify, "--k ")) << sparsify;
}

// A robot's roadmap is read for info without its scenario, whose files may have changed since.
TEST_F(FirstContact, ARobotRoadmapsInfoNeedsNoUnchangedScenario) {
  const std::string data = RSEC_DATA_DIR;
  fs::copy_file(data + "/scenarios/panda_shelf_env.obj", dir.file("shelf.obj"));
  std::ofstream(dir.file("arm.cfg")) << "[problem]\nurdf=" << data << "/robots/panda/panda.urdf\nsrdf=" << data
                                     << "/robots/panda/panda.srdf\nworld=shelf.obj\n"
                                        "start=0 -0.785 0 -2.356 0 1.571 0.785\ngoal=-1.278 1.723 1.36 -1.825 -2.723 2.645 -0.696\n";
  const std::string arm = dir.file("arm.h5");
  ASSERT_EQ(rsec("generate -q -s " + dir.file("arm.cfg") + " -n 60 -o " + arm).code, 0);
  std::ofstream(dir.file("shelf.obj"), std::ios::app) << "# a comment\n";
  const Result info = rsec("roadmap info " + arm);
  EXPECT_EQ(info.code, 0) << info.output;
  EXPECT_TRUE(contains(info.output, "R7 (panda_joint1 panda_joint2")) << info.output;
  const Result check = rsec("roadmap check " + arm);
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_TRUE(contains(check.output, "another scenario")) << check.output;
  const std::string cfg = fs::weakly_canonical(dir.file("arm.cfg")).string();
  EXPECT_EQ(check.output.find(cfg), check.output.rfind(cfg)) << "the scenario named once:\n" << check.output;
}

// Long work says how far it is, with an ETA only once it can know one.
TEST_F(FirstContact, ProgressLinesSayWhatTheyCount) {
  const Result generate = rsec("generate -s easy -n 500 -o " + dir.file("g.h5") + " --generator ompl");
  ASSERT_EQ(generate.code, 0) << generate.output;
  EXPECT_TRUE(contains(generate.output, "OMPL's PRMstar: ")) << generate.output;
  EXPECT_TRUE(contains(generate.output, " milestones")) << generate.output;
  EXPECT_FALSE(contains(generate.output, "ETA 0.0 s")) << generate.output;
  const Result sparsify = rsec("sparsify " + dir.file("g.h5") + " -o " + dir.file("s.h5"));
  ASSERT_EQ(sparsify.code, 0) << sparsify.output;
  EXPECT_TRUE(contains(sparsify.output, " attempts, ETA ")) << sparsify.output;
  EXPECT_TRUE(contains(sparsify.output, " contractions, |V| ")) << sparsify.output;
  const Result spars2 = rsec("sparsify " + dir.file("g.h5") + " -o " + dir.file("p.h5") + " --method spars2 --max-failures 50");
  ASSERT_EQ(spars2.code, 0) << spars2.output;
  EXPECT_TRUE(contains(spars2.output, "SPARS2 sampling: ")) << spars2.output;
  EXPECT_TRUE(contains(spars2.output, "failures in a row end it")) << spars2.output;
}

}  // namespace
