#include "util/deferred.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

using vlf::Deferred;

TEST(Deferred, AValueGivenIsThereAtOnce) {
  const Deferred<std::vector<int>> deferred(std::vector<int>{1, 2, 3});
  ASSERT_NE(deferred.ifMade(), nullptr);
  EXPECT_EQ(*deferred, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(deferred->size(), 3u);
}

TEST(Deferred, IsMadeOnceOnFirstUseWhateverTheNumberOfThreadsAsking) {
  // Two threads at least, so that uses do meet while the value is made.
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 4);
  // Long enough to make that the other threads ask while it is being made.
  constexpr std::size_t count = std::size_t(1) << 22;
  std::atomic<int> made{0};
  const auto deferred = Deferred<std::vector<int>>::later([&] {
    ++made;
    std::vector<int> values(count);
    std::iota(values.begin(), values.end(), 0);
    return values;
  });
  EXPECT_EQ(deferred.ifMade(), nullptr);
  EXPECT_EQ(made, 0);
  std::atomic<long> sum{0};
  tbb::parallel_for(0, 10000, [&](int i) { sum += (*deferred)[std::size_t(i % 1000)]; });
  EXPECT_EQ(made, 1);
  EXPECT_EQ(sum, 10L * 999 * 1000 / 2);
  EXPECT_EQ(deferred->size(), count);
  EXPECT_NE(deferred.ifMade(), nullptr);
}

TEST(Deferred, AFailureReachesTheCallerAndTheNextUseTriesAgain) {
  int attempts = 0;
  const auto deferred = Deferred<int>::later([&] {
    if (++attempts == 1) throw std::runtime_error("the file went bad");
    return 7;
  });
  EXPECT_THROW(*deferred, std::runtime_error);
  EXPECT_EQ(deferred.ifMade(), nullptr);
  EXPECT_EQ(*deferred, 7);
  EXPECT_EQ(attempts, 2);
}

TEST(Deferred, CopiesShareTheValueAndWhatMakesItIsReleased) {
  auto resource = std::make_shared<int>(5); // stands for the open file
  std::weak_ptr<int> watch = resource;
  int made = 0;
  const auto original = Deferred<int>::later([&made, held = std::move(resource)] {
    ++made;
    return *held * 2;
  });
  const Deferred<int> copy = original;
  EXPECT_FALSE(watch.expired());
  EXPECT_EQ(*copy, 10);
  ASSERT_NE(original.ifMade(), nullptr);
  EXPECT_EQ(*original, 10);
  EXPECT_EQ(made, 1);
  EXPECT_TRUE(watch.expired());
}
