// What the RRTX graph's tests build graphs with and check them against: a builder that inserts
// points with every edge within a radius (as the planner would after its static checks), an
// independent Dijkstra over the graph's unblocked edges, and the invariants of a shortest-path
// tree.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rrt_replanner/planning/rrtx_graph.h"

namespace rrt_replanner::rrtx_test {

// Inserts `point` with an edge each way to every node within `radius`; the edges for which
// `blocked_now` holds start blocked. Returns addNode's answer.
int insertWithin(RrtxGraph& graph, const Point2& point, double radius,
                 const std::function<bool(const Point2&, const Point2&)>& blocked_now = {});

// The sample moved to within `step` of the graph's nearest node, as an RRT steers.
Point2 steer(const RrtxGraph& graph, const Point2& sample, double step);

// A side x side grid of spacing 1 m, the root at its corner (0, 0), with the 8-neighbour edges:
// the nodes are inserted in a shuffled order (from `seed`), each as soon as it touches the graph.
void buildGrid(RrtxGraph& graph, int side, unsigned seed);

// `count` points drawn uniformly in [0, extent]^2 after the root at the centre, each inserted
// with its edges within `radius` once the graph has grown near it (addNode rejects a point with
// no neighbour; the points that never get one are left out).
void buildRandomGeometric(RrtxGraph& graph, int count, double extent, double radius,
                          std::mt19937_64& rng);

struct ShortestPaths {
  std::vector<double> cost;  // to the root over unblocked edges; infinity when cut off
  std::vector<int> hops;     // edges on the shortest path found
};
ShortestPaths dijkstra(const RrtxGraph& graph);

// The ids of the edges whose segment passes within `radius` of `centre`.
std::vector<int> edgesNearDisc(const RrtxGraph& graph, const Point2& centre, double radius);
// The ids of the edges crossing the segment a-b.
std::vector<int> edgesCrossing(const RrtxGraph& graph, const Point2& a, const Point2& b);
// The (from, to) pairs of those ids.
std::vector<std::pair<int, int>> endsOf(const RrtxGraph& graph, const std::vector<int>& ids);

// Empty when the graph, its queue emptied, is a shortest-path tree: every g within epsilon per
// edge of Dijkstra's cost (exactly equal when epsilon is 0), cut-off nodes at infinity with no
// parent, parents reaching the root without cycles over unblocked edges, g(v) = d(v, p) + g(p)
// within epsilon, and children lists the inverse of the parents. Otherwise the first violation.
std::string shortestPathTreeViolation(const RrtxGraph& graph);

// Every node's (g, lmc, parent), for comparing two runs.
struct NodeState {
  double g;
  double lmc;
  int parent;
  bool operator==(const NodeState& other) const {
    return g == other.g && lmc == other.lmc && parent == other.parent;
  }
};
std::vector<NodeState> snapshot(const RrtxGraph& graph);

}  // namespace rrt_replanner::rrtx_test
