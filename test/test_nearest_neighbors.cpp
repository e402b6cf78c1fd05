// The kd-tree against a linear scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "rrt_replanner/planning/nearest_neighbors.h"

using namespace rrt_replanner;

TEST(NearestNeighbors, AgreesWithLinearScan) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coordinate(-15.0, 15.0), radius(0.1, 6.0);
  NearestNeighbors index;
  EXPECT_EQ(index.nearest(Point2{0, 0}), -1);
  std::vector<int> fast, slow;
  for (int i = 0; i < 3000; ++i) {
    index.add(Point2{coordinate(rng), coordinate(rng)});
    const Point2 query{coordinate(rng), coordinate(rng)};
    ASSERT_EQ(index.nearest(query), index.nearestByScan(query)) << i;
    const double r = radius(rng);
    index.withinRadius(query, r, fast);
    index.withinRadiusByScan(query, r, slow);
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, slow) << i;
  }
  EXPECT_EQ(index.size(), 3000);
  index.clear();
  EXPECT_EQ(index.size(), 0);
  EXPECT_EQ(index.nearest(Point2{0, 0}), -1);
}
