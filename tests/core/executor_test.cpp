// The serial Executor, the reference every parallel one is held to: each
// piece once, allOf stopping at the first failure, firstFailure the lowest.
#include "rsec/core/base/executor.h"

#include <gtest/gtest.h>

#include <vector>

namespace rsec {
namespace {

const SerialExecutor kSerial;

TEST(SerialExecutor, ForEachCallsEveryPieceOnceInOrder) {
  std::vector<std::size_t> seen;
  kSerial.forEach(5, [&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(kSerial.concurrency(), 1);
}

TEST(SerialExecutor, AllOfStopsAtTheFirstFailure) {
  std::size_t started = 0;
  std::vector<std::size_t> ran;
  const auto pred = [&](std::size_t i, const std::atomic<bool>&) {
    ran.push_back(i);
    return i != 2;
  };
  EXPECT_FALSE(kSerial.allOf(6, pred, &started));
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(started, 3u);
  EXPECT_TRUE(kSerial.allOf(0, pred));
  EXPECT_TRUE(kSerial.allOf(2, pred));
}

TEST(SerialExecutor, FirstFailureIsTheLowestFailingPiece) {
  const auto pred = [](std::size_t i, const std::atomic<bool>&) { return i < 3 || i == 4; };
  EXPECT_EQ(kSerial.firstFailure(8, pred), std::optional<std::size_t>(3));
  EXPECT_EQ(kSerial.firstFailure(3, pred), std::nullopt);
}

}  // namespace
}  // namespace rsec
