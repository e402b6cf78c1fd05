// RRTX's graph: its nodes and edges, extend (addNode) and the accessors. The rewiring cascade and
// the obstacle updates are in rrtx_rewiring.cpp.
#include "rrt_replanner/planning/rrtx_graph.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rrt_replanner {

RrtxGraph::RrtxGraph(const double epsilon) : epsilon_(epsilon) {
  if (!(epsilon >= 0.0 && epsilon < RrtxNode::kInfinity)) {
    throw std::invalid_argument("RrtxGraph: epsilon must be finite and non-negative");
  }
}

void RrtxGraph::clear() {
  robot_ = -1;
  nodes_.clear();
  links_.clear();
  edges_.clear();
  edge_count_ = 0;
  queue_.clear();
  orphan_.clear();
  orphans_.clear();
  mark_.clear();
  marked_.clear();
}

int RrtxGraph::addRoot(const Point2& goal) {
  if (!(std::isfinite(goal.x) && std::isfinite(goal.y))) {
    throw std::invalid_argument("RrtxGraph::addRoot: the goal must be finite");
  }
  clear();
  nodes_.push_back(RrtxNode{goal, 0.0, 0.0, -1});
  links_.emplace_back();
  orphan_.push_back(0);
  mark_.push_back(0);
  return 0;
}

int RrtxGraph::addNode(const Point2& position, const std::vector<RrtxNeighbour>& out,
                       const std::vector<RrtxNeighbour>& in, const double radius) {
  if (nodes_.empty()) {
    throw std::logic_error("RrtxGraph::addNode: the graph has no root (call addRoot first)");
  }
  if (!(std::isfinite(position.x) && std::isfinite(position.y))) {
    throw std::invalid_argument("RrtxGraph::addNode: the position must be finite");
  }
  checkNeighbours(out, "out");
  checkNeighbours(in, "in");
  setRadius(radius);
  const int best = findParent(out);
  if (best < 0) {
    return -1;
  }
  const int v = size();
  nodes_.push_back(RrtxNode{position});
  links_.emplace_back();
  orphan_.push_back(0);
  mark_.push_back(0);
  for (const RrtxNeighbour& u : out) {
    addEdge(v, u.node, u);
  }
  for (const RrtxNeighbour& u : in) {
    addEdge(u.node, v, u);
  }
  nodes_[v].lmc = out[best].length + nodes_[out[best].node].lmc;
  makeParentOf(out[best].node, v);
  rewireNeighbours(v);
  // Its in-neighbours have just been rewired through it: v is consistent, with no need to wait
  // in the queue for the same rewiring again.
  nodes_[v].g = nodes_[v].lmc;
  reduceInconsistency();
  return v;
}

// The out-neighbour through which the new node's cost-to-go is smallest (the first of equals, in
// the caller's order), or -1 if every one is blocked or has no way to the goal.
int RrtxGraph::findParent(const std::vector<RrtxNeighbour>& out) const {
  int best = -1;
  double best_lmc = RrtxNode::kInfinity;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].blocked) {
      continue;
    }
    const double lmc = out[i].length + nodes_[out[i].node].lmc;
    if (lmc < best_lmc) {
      best_lmc = lmc;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void RrtxGraph::setRobotNode(const int v) {
  if (v != -1) {
    checkNode(v, "setRobotNode");
  }
  robot_ = v;
}

void RrtxGraph::setRadius(const double radius) {
  if (!(radius > 0.0)) {
    throw std::invalid_argument("RrtxGraph: the radius must be positive");
  }
  radius_ = radius;
}

const RrtxNode& RrtxGraph::node(const int v) const {
  checkNode(v, "node");
  return nodes_[v];
}

const std::vector<int>& RrtxGraph::children(const int v) const {
  checkNode(v, "children");
  return links_[v].children;
}

const std::vector<int>& RrtxGraph::outEdges(const int v) const {
  checkNode(v, "outEdges");
  return links_[v].out;
}

const std::vector<int>& RrtxGraph::inEdges(const int v) const {
  checkNode(v, "inEdges");
  return links_[v].in;
}

const RrtxEdge& RrtxGraph::edge(const int id) const {
  if (!hasEdge(id)) {
    throw std::out_of_range("RrtxGraph::edge: no edge " + std::to_string(id));
  }
  return edges_[id];
}

bool RrtxGraph::hasEdge(const int id) const {
  return id >= 0 && id < static_cast<int>(edges_.size()) && edges_[id].from >= 0;
}

int RrtxGraph::findEdge(const int from, const int to) const {
  checkNode(from, "findEdge");
  checkNode(to, "findEdge");
  for (const int id : links_[from].out) {
    if (edges_[id].to == to) {
      return id;
    }
  }
  return -1;
}

bool RrtxGraph::blocked(const int from, const int to) const {
  const int id = findEdge(from, to);
  return id < 0 || edges_[id].blocked;
}

std::vector<int> RrtxGraph::pathToGoal(const int v) const {
  checkNode(v, "pathToGoal");
  std::vector<int> path;
  if (!std::isfinite(nodes_[v].lmc)) {
    return path;
  }
  for (int u = v; u >= 0; u = nodes_[u].parent) {
    if (static_cast<int>(path.size()) == size()) {
      throw std::logic_error("RrtxGraph::pathToGoal: the parents make a cycle");
    }
    path.push_back(u);
  }
  if (path.back() != 0) {
    path.clear();
  }
  return path;
}

void RrtxGraph::checkNode(const int v, const char* what) const {
  if (v < 0 || v >= size()) {
    throw std::out_of_range(std::string("RrtxGraph::") + what + ": no node " + std::to_string(v) +
                            " (the graph has " + std::to_string(size()) + ")");
  }
}

// Each neighbour an existing node, once, at a positive finite distance: a zero-length edge would
// let two nodes each be the other's parent.
void RrtxGraph::checkNeighbours(const std::vector<RrtxNeighbour>& neighbours, const char* which) {
  std::string error;
  for (const RrtxNeighbour& u : neighbours) {
    if (u.node < 0 || u.node >= size()) {
      error = "no node " + std::to_string(u.node);
    } else if (!(u.length > 0.0 && u.length < RrtxNode::kInfinity)) {
      error = "the edge to " + std::to_string(u.node) + " must have a positive finite length";
    } else if (mark_[u.node] != 0) {
      error = "node " + std::to_string(u.node) + " is listed twice";
    } else {
      mark_[u.node] = 1;
      continue;
    }
    break;
  }
  for (const RrtxNeighbour& u : neighbours) {
    if (u.node >= 0 && u.node < size()) {
      mark_[u.node] = 0;
    }
  }
  if (!error.empty()) {
    throw std::invalid_argument(std::string("RrtxGraph::addNode: ") + which +
                                "-neighbours: " + error);
  }
}

void RrtxGraph::addEdge(const int from, const int to, const RrtxNeighbour& found) {
  const int id = static_cast<int>(edges_.size());
  edges_.push_back(RrtxEdge{from, to, found.length, found.blocked});
  links_[from].out.push_back(id);
  links_[to].in.push_back(id);
  ++edge_count_;
}

// Takes the edge out of its head's in-list and out of the table; the caller, walking the tail's
// out-list, takes it out of that.
void RrtxGraph::retireEdge(const int id) {
  RrtxEdge& e = edges_[id];
  std::vector<int>& in = links_[e.to].in;
  in.erase(std::find(in.begin(), in.end(), id));
  e.from = -1;
  e.to = -1;
  --edge_count_;
}

void RrtxGraph::makeParentOf(const int parent, const int child) {
  if (nodes_[child].parent == parent) {
    return;
  }
  detachFromParent(child);
  nodes_[child].parent = parent;
  links_[parent].children.push_back(child);
}

void RrtxGraph::detachFromParent(const int v) {
  const int parent = nodes_[v].parent;
  if (parent < 0) {
    return;
  }
  std::vector<int>& siblings = links_[parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), v));
  nodes_[v].parent = -1;
}

}  // namespace rrt_replanner
