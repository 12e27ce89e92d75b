// The local planner's stretch cutoff tuner: each cutoff measured in turn,
// then the fastest served, and another tried now and then.
#include <gtest/gtest.h>

#include "rsec/core/motion/detail/stretch_cutoff_tuner.h"

namespace rsec {
namespace {

TEST(StretchCutoffTuner, ServesTheFastestCutoffOnceEachIsMeasured) {
  using detail::StretchCutoffTuner;
  const StretchCutoffTuner tuner;
  constexpr std::size_t k = StretchCutoffTuner::kCutoffs.size();
  const auto seconds = [](std::size_t c) { return c == 5 ? 1e-6 : 1e-5; };
  for (std::size_t i = 0; i < 32 * k; ++i) {
    const std::size_t c = tuner.choose();
    EXPECT_EQ(c, i % k);
    tuner.record(c, seconds(c));
  }
  EXPECT_EQ(tuner.best(), 5u);
  int fastest = 0;
  for (int i = 0; i < 320; ++i) fastest += tuner.choose() == 5;
  EXPECT_GE(fastest, 310 - 10);
  EXPECT_LT(fastest, 320);
  for (int i = 0; i < 200; ++i) tuner.record(5, 1e-4);
  EXPECT_NE(tuner.best(), 5u);
}

}  // namespace
}  // namespace rsec
