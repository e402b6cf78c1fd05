// The kd-tree against a linear scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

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

TEST(NearestNeighbors, RemovingPointsRenumbersTheRestAndAddingGoesOn) {
  // What a tree's trim does to its index: a third of the points go, the rest move down, and
  // queries and later additions agree with a scan over the points kept.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-15.0, 15.0), radius(0.1, 6.0);
  std::bernoulli_distribution drop(1.0 / 3.0);
  NearestNeighbors index, reference;
  std::vector<Point2> points;
  for (int i = 0; i < 2000; ++i) {
    points.push_back(Point2{coordinate(rng), coordinate(rng)});
    index.add(points.back());
  }
  std::vector<int> renumbered(points.size(), -1);
  int kept = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (drop(rng)) continue;
    renumbered[i] = kept++;
    reference.add(points[i]);
  }
  index.removeAndRenumber(renumbered);
  ASSERT_EQ(index.size(), kept);
  std::vector<int> fast, slow;
  for (int i = 0; i < 1000; ++i) {
    if (i % 2 == 0) {
      const Point2 p{coordinate(rng), coordinate(rng)};
      index.add(p);
      reference.add(p);
    }
    const Point2 query{coordinate(rng), coordinate(rng)};
    ASSERT_EQ(index.nearest(query), reference.nearestByScan(query)) << i;
    const double r = radius(rng);
    index.withinRadius(query, r, fast);
    reference.withinRadiusByScan(query, r, slow);
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, slow) << i;
  }
  EXPECT_THROW(index.removeAndRenumber({0, 1}), std::invalid_argument);
  index.removeAndRenumber(std::vector<int>(index.size(), -1));
  EXPECT_EQ(index.size(), 0);
  EXPECT_EQ(index.nearest(Point2{0, 0}), -1);
  index.add(Point2{1, 2});
  EXPECT_EQ(index.nearest(Point2{0, 0}), 0);
}
