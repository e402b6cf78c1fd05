#include "rrt_replanner/planning/rrtx_graph.h"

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
  free_edges_.clear();
  queue_.clear();
  orphan_.clear();
  orphans_.clear();
}

int RrtxGraph::addRoot(const Point2& goal) {
  clear();
  nodes_.push_back(RrtxNode{goal, 0.0, 0.0, -1});
  links_.emplace_back();
  orphan_.push_back(0);
  return 0;
}

int RrtxGraph::addNode(const Point2& /*position*/, const std::vector<RrtxNeighbour>& /*out*/,
                       const std::vector<RrtxNeighbour>& /*in*/, const double /*radius*/) {
  return -1;
}

void RrtxGraph::updateEdges(const std::vector<std::pair<int, int>>& /*blocked*/,
                            const std::vector<std::pair<int, int>>& /*freed*/) {}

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

void RrtxGraph::reduceInconsistency() {}

void RrtxGraph::reduceInconsistencyFully() {}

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
  if (id < 0 || id >= static_cast<int>(edges_.size()) || edges_[id].from < 0) {
    throw std::out_of_range("RrtxGraph::edge: no edge " + std::to_string(id));
  }
  return edges_[id];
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
  return path;
}

void RrtxGraph::checkNode(const int v, const char* what) const {
  if (v < 0 || v >= size()) {
    throw std::out_of_range(std::string("RrtxGraph::") + what + ": no node " + std::to_string(v) +
                            " (the graph has " + std::to_string(size()) + ")");
  }
}

}  // namespace rrt_replanner
