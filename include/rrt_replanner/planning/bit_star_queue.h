// BIT*'s search queue: the tree nodes waiting to be searched from and the candidate edges
// waiting to be checked, each ordered by the cost of the best solution they could be part of
// (Gammell et al., IJRR 2020, Section 3.3). Ties are broken by indices, so the order, and with it
// the planner, depends only on what was queued.
#pragma once

#include <queue>
#include <vector>

namespace rrt_replanner {

struct QueuedEdge {
  double key{0.0};      // g(from) + c(from, to) + h(to) when queued
  double to_cost{0.0};  // g(from) + c(from, to): the cost it gives its target
  int from{-1};         // a tree node
  int to{-1};           // a sample (to_sample) or a tree node (rewiring)
  bool to_sample{true};

  bool operator>(const QueuedEdge& other) const;
};

class SearchQueue {
 public:
  // `key`: g(v) + h(v), a lower bound on the key of every edge from v.
  void pushVertex(double key, int v) { vertices_.emplace(key, v); }
  void pushEdge(const QueuedEdge& edge) { edges_.push(edge); }
  // Whether the best vertex comes before the best edge (searching from it may queue better
  // edges), as BIT* expands vertices until the best edge is at least as good.
  bool vertexFirst() const;
  int popVertex();
  QueuedEdge popEdge();
  bool empty() const { return vertices_.empty() && edges_.empty(); }
  bool hasEdges() const { return !edges_.empty(); }
  void clear();

 private:
  using Vertex = std::pair<double, int>;
  std::priority_queue<Vertex, std::vector<Vertex>, std::greater<Vertex>> vertices_;
  std::priority_queue<QueuedEdge, std::vector<QueuedEdge>, std::greater<QueuedEdge>> edges_;
};

}  // namespace rrt_replanner
