// Every committed fuzz input (seeds, and each input that once crashed or
// hung) read once, in the ordinary test build: a regression test of both
// fuzz targets.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fuzz_inputs.h"
#include "worlds.h"

namespace rsec::fuzz {
namespace {

void replay(const char* target, void (*input)(const std::uint8_t*, std::size_t)) {
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RSEC_FUZZ_CORPUS) + "/" + target)) {
    const std::string bytes = test::readText(e.path().string());
    SCOPED_TRACE(e.path().string());
    input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++files;
  }
  EXPECT_GT(files, 3u) << target;
}

TEST(FuzzCorpus, ScenarioInputsAllReadOrFailCleanly) { replay("scenario", scenarioInput); }
TEST(FuzzCorpus, RoadmapInputsAllReadOrFailCleanly) { replay("roadmap", roadmapInput); }

}  // namespace
}  // namespace rsec::fuzz
