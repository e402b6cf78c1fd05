// RRTX's shortest-path graph: M. Otte and E. Frazzoli, "RRTX: Asymptotically optimal
// single-query sampling-based motion planning with quick replanning", IJRR 2016.
//
// The graph is rooted at the goal; the robot drives along an edge from a node v to its parent
// p+(v) and on up to the root. Edges are directed (v -> u: the robot drives from v to u). Each
// node keeps its cost-to-go g and its one-step look-ahead lmc = d(v, p+(v)) + lmc(p+(v)); a node
// is inconsistent when g and lmc differ by more than epsilon, and the inconsistent nodes wait in
// a queue keyed (min(g, lmc), g). reduceInconsistency pops them in order and rewires their
// in-neighbours (rewireNeighbours), the cascade that keeps the graph a shortest-path tree while
// nodes are added and edges become blocked (an obstacle on them: infinite cost) or free again.
//
// Neighbour sets. A node's original neighbours N0+ / N0- are the ones it met when it was added;
// its running neighbours Nr+ / Nr- are the nodes added later that met it. Only running
// out-neighbours farther than the current (shrinking) radius are culled, never the parent edge,
// so the graph stays sparse as it grows while every node keeps the edges it was born with. Every
// directed edge is one record in an edge table, listed in its tail's out-list and its head's
// in-list; an edge v -> u is original for whichever end was added last (the larger index).
//
// The graph is pure: no collision checker, no randomness. The caller checks edges (statically
// when a node is added, against the predictions every cycle) and tells the graph which are
// blocked. All iteration is over vectors in insertion order, so a run is reproducible.
#pragma once

#include <limits>
#include <utility>
#include <vector>

#include "rrt_replanner/planning/rrtx_queue.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// What a reader of the graph sees of a node.
struct RrtxNode {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  Point2 position;
  double g{kInfinity};    // cost-to-go (m)
  double lmc{kInfinity};  // one-step look-ahead cost-to-go (m)
  int parent{-1};         // p+(v): -1 for the root and for nodes with no way to the goal
};

// A statically free edge between a node being added and an existing `node`, as the caller found
// it: its length, and whether an obstacle blocks it already.
struct RrtxNeighbour {
  int node{-1};
  double length{0.0};
  bool blocked{false};
};

// A directed edge of the graph: the robot drives from `from` to `to`.
struct RrtxEdge {
  int from{-1};
  int to{-1};
  double length{0.0};  // static length (m)
  bool blocked{false};
  double cost() const { return blocked ? RrtxNode::kInfinity : length; }
};

class RrtxGraph {
 public:
  // epsilon: the graph's epsilon-consistency (m); 0 keeps every node exactly consistent.
  explicit RrtxGraph(double epsilon);

  void clear();
  // Starts the graph at the goal (node 0, g = lmc = 0). Clears what was there.
  int addRoot(const Point2& goal);
  // The paper's extend(v, r) once the caller has found the statically free edges between the new
  // node and its neighbours within the ball of `radius` (which becomes the graph's radius):
  // `out` new -> u, `in` u -> new, each node at most once per list, each length positive and
  // finite. The node is kept only if one of its unblocked out-edges gives it a parent
  // (findParent); then its in-neighbours are rewired through it and reduceInconsistency runs.
  // Returns its index, or -1. Throws std::invalid_argument, changing nothing, on bad input.
  int addNode(const Point2& position, const std::vector<RrtxNeighbour>& out,
              const std::vector<RrtxNeighbour>& in, double radius);
  // The paper's updateObstacles with the edges (from, to) whose blocked flag changes: freed edges
  // first (removeObstacle, then reduceInconsistency), then blocked ones (addNewObstacle,
  // propagateDescendants, verifyQueue(v_bot), reduceInconsistency). An edge listed in both ends
  // up blocked; an edge already in the state asked for is left alone, and so is a pair of nodes
  // with no edge between them (it may have been culled since the caller saw it). Throws
  // std::invalid_argument, changing nothing, for a node the graph does not have.
  void updateEdges(const std::vector<std::pair<int, int>>& blocked,
                   const std::vector<std::pair<int, int>>& freed);
  // The same with edge ids (outEdges / inEdges), for a caller that walks the edge lists: the id of
  // a culled edge is skipped, an id never handed out throws std::invalid_argument.
  void updateEdgeIds(const std::vector<int>& blocked, const std::vector<int>& freed);

  // v_bot: reduceInconsistency stops once this node is consistent and no queued key is below its
  // own; -1 (the default) runs it to an empty queue.
  void setRobotNode(int v);
  int robotNode() const { return robot_; }
  // The shrinking ball's radius; cullNeighbours drops running out-edges longer than it.
  void setRadius(double radius);
  double radius() const { return radius_; }
  double epsilon() const { return epsilon_; }

  // The paper's rule (bounded by the robot node's key, see setRobotNode).
  void reduceInconsistency();
  // Until the queue is empty: every node then consistent.
  void reduceInconsistencyFully();
  int queueSize() const { return queue_.size(); }

  int size() const { return static_cast<int>(nodes_.size()); }
  const RrtxNode& node(int v) const;
  const std::vector<int>& children(int v) const;
  // Edge ids of v's out-edges (N0+ and Nr+) and in-edges (N0- and Nr-), for edge(). An id stays
  // valid until its edge is culled; ids are never reused.
  const std::vector<int>& outEdges(int v) const;
  const std::vector<int>& inEdges(int v) const;
  const RrtxEdge& edge(int id) const;
  bool hasEdge(int id) const;                    // false once the edge is culled
  int edgeCount() const { return edge_count_; }  // edges in the graph (culled ones not counted)
  // The id of the edge from -> to, or -1 if the graph has none.
  int findEdge(int from, int to) const;
  bool blocked(int from, int to) const;
  // v, p+(v), ..., the root; empty if v has no way to the goal.
  std::vector<int> pathToGoal(int v) const;

 private:
  struct NodeLinks {
    std::vector<int> out;       // edge ids, N0+ and Nr+
    std::vector<int> in;        // edge ids, N0- and Nr-
    std::vector<int> children;  // C-(v): nodes whose parent is v
  };

  void checkNode(int v, const char* what) const;
  void checkNeighbours(const std::vector<RrtxNeighbour>& neighbours, const char* which);
  void checkEdgeIds(const std::vector<int>& ids) const;
  RrtxKey key(int v) const;
  void addEdge(int from, int to, const RrtxNeighbour& found);
  void retireEdge(int id);
  void detachFromParent(int v);

  // The paper's procedures.
  int findParent(const std::vector<RrtxNeighbour>& out) const;
  void cullNeighbours(int v);
  void rewireNeighbours(int v);
  void updateLmc(int v);
  void makeParentOf(int parent, int child);
  void verifyQueue(int v);
  void verifyOrphan(int v);
  void propagateDescendants();
  void removeObstacle(const std::vector<int>& freed);
  bool addNewObstacle(const std::vector<int>& blocked);
  bool robotSettled() const;

  double epsilon_;
  double radius_{RrtxNode::kInfinity};
  int robot_{-1};
  std::vector<RrtxNode> nodes_;
  std::vector<NodeLinks> links_;
  std::vector<RrtxEdge> edges_;  // by id; a culled edge keeps its slot with from = to = -1
  int edge_count_{0};
  RrtxQueue queue_;
  std::vector<char> orphan_;  // per node: in V_T^c, the orphans of the current update
  std::vector<int> orphans_;  // the same, in the order they were found
  // Scratch reused by every call, so that the per-cycle updates do not allocate.
  std::vector<char> mark_;  // per node
  std::vector<int> marked_;
  std::vector<int> blocked_ids_;
  std::vector<int> freed_ids_;
};

}  // namespace rrt_replanner
