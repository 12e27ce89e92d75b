// Every committed fuzz input (seeds, and each input that once crashed or
// hung) read once, in the ordinary test build: a regression test of every
// fuzz target.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "files.h"
#include "fuzz_inputs.h"
#include "worlds.h"

namespace rsec::fuzz {
namespace {

// Replays every file of a corpus directory; returns which ones read.
std::set<std::string> replay(const char* target, bool (*input)(const std::uint8_t*, std::size_t)) {
  std::set<std::string> read;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RSEC_FUZZ_CORPUS) + "/" + target)) {
    const std::string bytes = test::readText(e.path().string());
    SCOPED_TRACE(e.path().string());
    if (input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) read.insert(e.path().stem().string());
    ++files;
  }
  EXPECT_GT(files, 3u) << target;
  return read;
}

// The good seeds read, and every input that once crashed or hung is refused.
const std::set<std::string> kGood{"prm", "rsec", "spanner", "greedy"};

TEST(FuzzCorpus, ScenarioInputsAllReadOrFailCleanly) {
  EXPECT_EQ(replay("scenario", scenarioInput), (std::set<std::string>{"valid", "robot-mesh", "outside-path"}));
}
TEST(FuzzCorpus, RoadmapRecordsAllReadOrFailCleanly) { EXPECT_EQ(replay("roadmap", roadmapInput), kGood); }
TEST(FuzzCorpus, RoadmapFilesAllReadOrFailCleanly) { EXPECT_EQ(replay("roadmap-files", roadmapImageInput), kGood); }

// The importers' seeds (make_import_seeds) import, but for the cut ones.
const std::set<std::string> kImported{"prmstar", "rsec-export", "two-components", "empty"};
TEST(FuzzCorpus, ArchivesAllImportOrFailCleanly) { EXPECT_EQ(replay("archive", archiveInput), kImported); }
TEST(FuzzCorpus, GraphmlAllImportsOrFailsCleanly) { EXPECT_EQ(replay("graphml", graphmlInput), kImported); }

// MoveIt's scenes and requests: the seeds read, the broken ones are refused.
TEST(FuzzCorpus, ScenesAllReadOrFailCleanly) {
  EXPECT_EQ(replay("scene", sceneInput), (std::set<std::string>{"cell", "box", "empty-world"}));
}
TEST(FuzzCorpus, RequestsAllReadOrFailCleanly) {
  EXPECT_EQ(replay("request", requestInput), (std::set<std::string>{"request", "mapping-style"}));
}

}  // namespace
}  // namespace rsec::fuzz
