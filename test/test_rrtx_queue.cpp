// RRTX's queue of inconsistent nodes against its own bookkeeping of keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "rrt_replanner/planning/rrtx_queue.h"

using namespace rrt_replanner;

TEST(RrtxQueue, PopsInKeyOrderThroughUpdatesAndRemovals) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> cost(0.0, 10.0);
  std::uniform_int_distribution<int> node(0, 199), action(0, 3);
  RrtxQueue queue;
  std::vector<RrtxKey> keys(200);
  std::vector<bool> queued(200, false);
  for (int step = 0; step < 5000; ++step) {
    const int v = node(rng);
    if (action(rng) == 0) {
      queue.remove(v);
      queued[v] = false;
    } else {
      // Few distinct values, so that equal keys are common.
      keys[v] = RrtxKey{std::floor(cost(rng)), std::floor(cost(rng))};
      queue.insertOrUpdate(v, keys[v]);
      queued[v] = true;
    }
    ASSERT_EQ(queue.contains(v), queued[v]);
  }
  int previous = -1;
  while (!queue.empty()) {
    const RrtxKey key = queue.topKey();
    const int v = queue.pop();
    ASSERT_TRUE(queued[v]);
    queued[v] = false;
    EXPECT_EQ(key.first, keys[v].first);
    if (previous >= 0) {
      // The order spelled out independently of the queue's own comparison.
      const auto order = [&](const int u) {
        return std::make_tuple(keys[u].first, keys[u].second, u);
      };
      EXPECT_LT(order(previous), order(v)) << "out of order at " << v;
    }
    previous = v;
  }
  EXPECT_EQ(std::count(queued.begin(), queued.end(), true), 0);
}
