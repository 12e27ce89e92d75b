// A stats struct's figures print and serialise from its one list.
#include "rsec/sparsify/figures.h"

#include <gtest/gtest.h>

#include "rsec/core/contraction/rsec.h"
#include "rsec/core/contraction/stretch_repair.h"

namespace rsec::sparsify {
namespace {

TEST(Figures, EveryListedFieldIsRecordedAndPrintedUnderItsName) {
  RsecStats st;
  st.attempts = 7, st.contractions = 3, st.stopped_early = true, st.checks.drift_failures = 2;
  const Figures f = figuresOf(st);
  const nlohmann::json j = f.toJson();
  EXPECT_EQ(j["attempts"], 7);
  EXPECT_EQ(j["contractions"], 3);
  EXPECT_EQ(j["stopped_early"], true);
  EXPECT_EQ(j["checks"]["drift_failures"], 2);
  const auto lines = f.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("attempts 7, contractions 3, ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("stopped_early yes"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].rfind("checks: motion_checks 0, ", 0), 0u) << lines[1];
}

TEST(Figures, NumbersKeepTheirKind) {
  StretchRepairStats st;
  st.seconds = 0.25, st.passes = 2;
  const nlohmann::json j = figuresOf(st).toJson();
  EXPECT_TRUE(j["seconds"].is_number_float());
  EXPECT_TRUE(j["passes"].is_number_unsigned());
  EXPECT_TRUE(Figures{}.empty());
  EXPECT_EQ(Figures{}.toJson(), nlohmann::json::object());
}

}  // namespace
}  // namespace rsec::sparsify
