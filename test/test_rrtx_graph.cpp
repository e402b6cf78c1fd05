// RRTX's graph on hand-built graphs, against an independent Dijkstra.
//
// The costs are compared exactly with epsilon = 0: both sides then add the same edge lengths
// along the same shortest path, and the fixed point of the Bellman equation that an emptied queue
// leaves is unique, so any difference is a bug and not rounding. With epsilon > 0 the paper
// promises only epsilon-consistency: each node may lag its cheapest neighbour by epsilon, so g
// lies between Dijkstra's cost and that cost plus epsilon per edge of the shortest path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "rrt_replanner/planning/rrtx_graph.h"
#include "rrtx_graph_checks.h"

using namespace rrt_replanner;
using namespace rrt_replanner::rrtx_test;

namespace {

constexpr double kInf = RrtxNode::kInfinity;

// The node farthest from the root by cost, where a change on the way matters most.
int farthestNode(const RrtxGraph& graph) {
  int far = 0;
  for (int v = 1; v < graph.size(); ++v) {
    if (std::isfinite(graph.node(v).g) && graph.node(v).g > graph.node(far).g) {
      far = v;
    }
  }
  return far;
}

// The ids of the edges near the middle node of v's path to the goal, which include its path's.
std::vector<int> discOnPath(const RrtxGraph& graph, const int v, const double radius) {
  const std::vector<int> path = graph.pathToGoal(v);
  return edgesNearDisc(graph, graph.node(path[path.size() / 2]).position, radius);
}

}  // namespace

TEST(RrtxGraph, GridCostsAreDijkstrasExactly) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    RrtxGraph graph(0.0);
    buildGrid(graph, 12, seed);
    ASSERT_EQ(graph.size(), 144);
    EXPECT_EQ(shortestPathTreeViolation(graph), "") << "seed " << seed;
    // The corner opposite the root: 11 diagonal steps.
    const int far = farthestNode(graph);
    EXPECT_NEAR(graph.node(far).g, 11.0 * std::sqrt(2.0), 1e-9);
  }
}

TEST(RrtxGraph, RandomGeometricCostsAreDijkstrasExactly) {
  std::mt19937_64 rng(11);
  RrtxGraph graph(0.0);
  buildRandomGeometric(graph, 300, 20.0, 2.5, rng);
  EXPECT_GT(graph.size(), 250);
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
}

TEST(RrtxGraph, EpsilonConsistencyBoundsTheCostsPerEdge) {
  for (const double eps : {0.01, 0.1, 0.5}) {
    std::mt19937_64 rng(5);
    RrtxGraph graph(eps);
    buildRandomGeometric(graph, 300, 20.0, 2.5, rng);
    EXPECT_EQ(shortestPathTreeViolation(graph), "") << "epsilon " << eps;
    const std::vector<int> disc = discOnPath(graph, farthestNode(graph), 1.5);
    graph.updateEdgeIds(disc, {});
    EXPECT_EQ(shortestPathTreeViolation(graph), "") << "epsilon " << eps << ", blocked";
    graph.updateEdgeIds({}, disc);
    EXPECT_EQ(shortestPathTreeViolation(graph), "") << "epsilon " << eps << ", freed";
  }
}

TEST(RrtxGraph, ObstacleOnTheBestPathAndBackGivesDijkstrasCostsBothWays) {
  std::mt19937_64 rng(3);
  RrtxGraph graph(0.0);
  buildRandomGeometric(graph, 300, 20.0, 2.5, rng);
  const std::vector<NodeState> before = snapshot(graph);
  const int far = farthestNode(graph);
  const std::vector<int> old_path = graph.pathToGoal(far);
  const std::vector<int> disc = discOnPath(graph, far, 2.0);
  graph.updateEdges(endsOf(graph, disc), {});
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  EXPECT_GT(graph.node(far).g, before[far].g) << "the obstacle was on the best path";
  EXPECT_NE(graph.pathToGoal(far), old_path);
  graph.updateEdges({}, endsOf(graph, disc));
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  const std::vector<NodeState> after = snapshot(graph);
  for (int v = 0; v < graph.size(); ++v) {
    ASSERT_EQ(after[v].g, before[v].g) << "node " << v;
  }
}

TEST(RrtxGraph, AWallCutsNodesOffAndTheirCostsReturnWhenItGoes) {
  RrtxGraph graph(0.0);
  buildGrid(graph, 10, 4);
  const std::vector<NodeState> before = snapshot(graph);
  // Across the whole grid between x = 4 and x = 5: everything beyond has no way to the root.
  const std::vector<int> wall = edgesCrossing(graph, Point2{4.5, -1.0}, Point2{4.5, 10.0});
  graph.updateEdgeIds(wall, {});
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  int cut_off = 0;
  for (int v = 0; v < graph.size(); ++v) {
    const bool beyond = graph.node(v).position.x > 4.5;
    EXPECT_EQ(std::isinf(graph.node(v).g), beyond) << "node " << v;
    if (beyond) {
      ++cut_off;
      EXPECT_EQ(graph.node(v).parent, -1);
      EXPECT_TRUE(graph.pathToGoal(v).empty());
    }
  }
  EXPECT_EQ(cut_off, 50);
  graph.updateEdgeIds({}, wall);
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  for (int v = 0; v < graph.size(); ++v) {
    EXPECT_EQ(graph.node(v).g, before[v].g) << "node " << v;
  }
}

// root (0,0) - a (1,0), root - b (0,1); c (1,1) reaches both, d (2,1) only c, e (3,1) only d.
class RrtxOrphans : public ::testing::Test {
 protected:
  void SetUp() override {
    graph_.addRoot(Point2{0, 0});
    a_ = link(Point2{1, 0}, {0});
    b_ = link(Point2{0, 1}, {0});
    c_ = link(Point2{1, 1}, {a_, b_});
    d_ = link(Point2{2, 1}, {c_});
    e_ = link(Point2{3, 1}, {d_});
  }
  int link(const Point2& p, const std::vector<int>& neighbours) {
    std::vector<RrtxNeighbour> edges;
    for (const int u : neighbours) {
      edges.push_back({u, planarDistance(p, graph_.node(u).position)});
    }
    return graph_.addNode(p, edges, edges, 10.0);
  }
  RrtxGraph graph_{0.0};
  int a_{}, b_{}, c_{}, d_{}, e_{};
};

TEST_F(RrtxOrphans, AnOrphanWithAnotherWayIsReparentedWithItsSubtree) {
  ASSERT_EQ(graph_.node(c_).parent, a_) << "the first of two equal parents";
  graph_.updateEdges({{c_, a_}}, {});
  EXPECT_EQ(shortestPathTreeViolation(graph_), "");
  EXPECT_EQ(graph_.node(c_).parent, b_);
  EXPECT_EQ(graph_.node(c_).g, 2.0);
  EXPECT_EQ(graph_.node(e_).g, 4.0);
  EXPECT_EQ(graph_.pathToGoal(e_), (std::vector<int>{e_, d_, c_, b_, 0}));
  EXPECT_TRUE(graph_.children(a_).empty());
}

TEST_F(RrtxOrphans, AnOrphanWithNoWayEndsAtInfinityWithNoParent) {
  graph_.updateEdges({{c_, a_}, {c_, b_}}, {});
  EXPECT_EQ(shortestPathTreeViolation(graph_), "");
  for (const int v : {c_, d_, e_}) {
    EXPECT_EQ(graph_.node(v).g, kInf);
    EXPECT_EQ(graph_.node(v).lmc, kInf);
    EXPECT_EQ(graph_.node(v).parent, -1);
    EXPECT_TRUE(graph_.children(v).empty());
  }
  graph_.updateEdges({}, {{c_, b_}});
  EXPECT_EQ(shortestPathTreeViolation(graph_), "");
  EXPECT_EQ(graph_.node(e_).g, 4.0);
  EXPECT_EQ(graph_.node(c_).parent, b_);
}

TEST_F(RrtxOrphans, AnEdgeBlockedAndFreedAtOnceEndsBlocked) {
  graph_.updateEdges({{c_, a_}}, {{c_, a_}});
  EXPECT_TRUE(graph_.blocked(c_, a_));
  EXPECT_EQ(graph_.node(c_).parent, b_);
  EXPECT_EQ(shortestPathTreeViolation(graph_), "");
}

TEST_F(RrtxOrphans, BadInputIsRefusedAndChangesNothing) {
  const std::vector<NodeState> before = snapshot(graph_);
  EXPECT_THROW(graph_.updateEdges({{c_, a_}, {e_, 99}}, {}), std::invalid_argument);
  EXPECT_THROW(graph_.updateEdges({}, {{0, 99}}), std::invalid_argument);
  EXPECT_THROW(graph_.updateEdgeIds({12345}, {}), std::invalid_argument);
  EXPECT_FALSE(graph_.blocked(c_, a_));
  EXPECT_EQ(snapshot(graph_), before);
  graph_.updateEdges({{e_, 0}}, {{0, e_}});  // no such edges: nothing to change
  EXPECT_EQ(snapshot(graph_), before);
  EXPECT_THROW(graph_.addNode(Point2{5, 5}, {{42, 1.0}}, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(graph_.addNode(Point2{5, 5}, {{e_, 0.0}}, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(graph_.addNode(Point2{5, 5}, {{e_, 1.0}, {e_, 1.0}}, {}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(graph_.addNode(Point2{NAN, 5}, {}, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(graph_.addNode(Point2{5, 5}, {}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(graph_.node(-1), std::out_of_range);
  EXPECT_THROW(graph_.setRobotNode(99), std::out_of_range);
  EXPECT_THROW(RrtxGraph(-1.0), std::invalid_argument);
  EXPECT_THROW(RrtxGraph(0.0).addNode(Point2{}, {}, {}, 1.0), std::logic_error);
  EXPECT_EQ(graph_.size(), 6);
  EXPECT_EQ(snapshot(graph_), before);
}

TEST(RrtxGraph, ANodeWithNoFreeWayToTheGraphIsNotAdded) {
  RrtxGraph graph(0.0);
  graph.addRoot(Point2{0, 0});
  EXPECT_EQ(graph.addNode(Point2{5, 0}, {}, {}, 1.0), -1);
  EXPECT_EQ(graph.addNode(Point2{1, 0}, {{0, 1.0, true}}, {{0, 1.0}}, 2.0), -1);
  EXPECT_EQ(graph.size(), 1);
  EXPECT_EQ(graph.edgeCount(), 0);
}

namespace {

// A run of the planner's kind on one seed: 300 nodes, then obstacles appearing and vanishing,
// checked against Dijkstra after every update. At most three discs stand at a time.
std::vector<NodeState> obstacleCycles(const unsigned seed, const int cycles, const bool check) {
  std::mt19937_64 rng(seed);
  RrtxGraph graph(0.0);
  buildRandomGeometric(graph, 300, 20.0, 2.5, rng);
  std::uniform_real_distribution<double> coordinate(0.0, 20.0), radius(0.5, 3.0);
  std::vector<std::vector<int>> standing;
  std::vector<int> blocked_count(graph.edgeCount(), 0);  // no edge is culled at a fixed radius
  for (int cycle = 0; cycle < cycles; ++cycle) {
    std::vector<int> freed, blocked;
    if (standing.size() == 3) {
      for (const int id : standing.front()) {
        if (--blocked_count[id] == 0) {
          freed.push_back(id);
        }
      }
      standing.erase(standing.begin());
    }
    const double x = coordinate(rng), y = coordinate(rng);
    standing.push_back(edgesNearDisc(graph, Point2{x, y}, radius(rng)));
    for (const int id : standing.back()) {
      if (blocked_count[id]++ == 0) {
        blocked.push_back(id);
      }
    }
    graph.updateEdgeIds(blocked, freed);
    if (check) {
      const std::string error = shortestPathTreeViolation(graph);
      EXPECT_EQ(error, "") << "seed " << seed << ", cycle " << cycle;
      if (!error.empty()) {
        break;
      }
    }
  }
  return snapshot(graph);
}

}  // namespace

TEST(RrtxGraph, ManyObstacleCyclesKeepDijkstrasCosts) { obstacleCycles(21, 200, true); }

TEST(RrtxGraph, TheSameSeedGivesTheSameGraphAndAnotherSeedAnother) {
  const std::vector<NodeState> first = obstacleCycles(8, 40, false);
  EXPECT_EQ(obstacleCycles(8, 40, false), first);
  EXPECT_NE(obstacleCycles(9, 40, false), first);
}

TEST(RrtxGraph, CullingKeepsTheParentEdgeHoweverLong) {
  // a's original edge to the root is blocked, so a hangs from b, added later, by a running edge
  // of 1.5 m; the ball then shrinks to 1 m and a culls when c, hanging from a, is cut off.
  RrtxGraph graph(0.0);
  graph.addRoot(Point2{0, 0});
  const auto both_ways = [&](const Point2& p, const std::vector<int>& neighbours) {
    std::vector<RrtxNeighbour> edges;
    for (const int u : neighbours) {
      edges.push_back({u, planarDistance(p, graph.node(u).position)});
    }
    return graph.addNode(p, edges, edges, 3.5);
  };
  const int a = both_ways(Point2{3, 0}, {0});
  graph.updateEdges({{a, 0}}, {});
  const int b = both_ways(Point2{1.5, 0}, {0, a});
  const int c = both_ways(Point2{4, 0}, {a});
  const int d = both_ways(Point2{3, 1.2}, {a, b});
  ASSERT_EQ(graph.node(a).parent, b);
  ASSERT_EQ(graph.node(c).parent, a);
  graph.setRadius(1.0);
  graph.updateEdges({{c, a}}, {});
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  EXPECT_EQ(graph.node(a).parent, b);
  EXPECT_GE(graph.findEdge(a, b), 0) << "the parent edge stays";
  EXPECT_EQ(graph.findEdge(a, d), -1) << "a running edge of 1.2 m goes";
  EXPECT_GE(graph.findEdge(d, a), 0) << "d's original edge stays";
  EXPECT_GE(graph.findEdge(a, c), 0) << "a running edge of 1 m stays";
}

TEST(RrtxGraph, CullingDropsLongRunningEdgesButNeverTheParentOrTheOriginalOnes) {
  // The planner's shrinking ball: each sample steered to within 1 m of its nearest node, as an
  // RRT steers, and inserted with a radius that shrinks as the graph grows, culling as it goes.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coordinate(0.0, 20.0);
  RrtxGraph graph(0.0);
  graph.addRoot(Point2{10.0, 10.0});
  long edges_offered = 0;
  std::vector<size_t> original_out(1, 0);  // per node: its out-edges when it was added
  for (int i = 0; i < 400; ++i) {
    const double n = graph.size() + 1.0;
    const double radius = 6.0 * std::sqrt(std::log(n) / n) + 1.05;
    const double x = coordinate(rng);
    const Point2 sample = steer(graph, Point2{x, coordinate(rng)}, 1.0);
    const int before = graph.edgeCount();
    const int v = insertWithin(graph, sample, radius);
    ASSERT_GE(v, 0);
    edges_offered += graph.edgeCount() - before;
    original_out.push_back(graph.outEdges(v).size());
  }
  // Then a smaller ball, and obstacles sweeping the whole graph, so that every node updates its
  // lmc and culls.
  graph.setRadius(1.2);
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      const std::vector<int> disc = edgesNearDisc(graph, Point2{2.0 * i, 2.0 * j}, 1.5);
      graph.updateEdgeIds(disc, {});
      graph.updateEdgeIds({}, disc);
    }
  }
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
  EXPECT_LT(graph.edgeCount(), edges_offered * 3 / 4) << "a quarter of the edges were culled";
  for (int v = 0; v < graph.size(); ++v) {
    size_t original = 0;
    for (const int id : graph.outEdges(v)) {
      const RrtxEdge& e = graph.edge(id);
      EXPECT_EQ(e.from, v);
      const bool in_head = std::count(graph.inEdges(e.to).begin(), graph.inEdges(e.to).end(), id);
      EXPECT_TRUE(in_head) << "edge " << id << " is listed at its tail only";
      original += e.to < v ? 1 : 0;
    }
    EXPECT_EQ(original, original_out[v]) << "node " << v << " lost an original out-edge";
  }
}

TEST(RrtxGraph, TheRobotsNodeIsRightWhenTheBoundedQueueStops) {
  std::mt19937_64 rng(29);
  RrtxGraph graph(0.0);
  buildRandomGeometric(graph, 300, 20.0, 2.5, rng);
  const int robot = farthestNode(graph);
  graph.setRobotNode(robot);
  const std::vector<int> disc = discOnPath(graph, robot, 2.0);
  graph.updateEdgeIds(disc, {});
  EXPECT_EQ(graph.node(robot).g, dijkstra(graph).cost[robot]);
  const std::vector<int> path = graph.pathToGoal(robot);
  ASSERT_FALSE(path.empty());
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_FALSE(graph.blocked(path[i], path[i + 1]));
  }
  graph.updateEdgeIds({}, disc);
  EXPECT_EQ(graph.node(robot).g, dijkstra(graph).cost[robot]);
  graph.reduceInconsistencyFully();
  EXPECT_EQ(shortestPathTreeViolation(graph), "");
}
