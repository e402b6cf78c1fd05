// RRTX's rewiring cascade (Otte & Frazzoli, IJRR 2016): how a change of cost travels
// through the graph, in the order of the queue of inconsistent nodes.
//
// Invariant between calls, for every edge w -> u: lmc(w) <= d(w, u) + g(u), and
// lmc(v) >= d(v, p+(v)) + lmc(p+(v)). A node whose lmc drops by more than epsilon below its g is
// queued; popping it rewires its in-neighbours through it (rewireNeighbours) and sets g = lmc.
// Costs only rise through orphans: a node whose parent edge becomes blocked loses its whole
// subtree (propagateDescendants), every node of which restarts at infinity and is reached again
// from the out-neighbours of the subtree, which are queued with g = infinity to announce their
// costs once more. With epsilon = 0 the queue empties at the shortest-path costs exactly.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rrt_replanner/planning/rrtx_graph.h"

namespace rrt_replanner {

RrtxKey RrtxGraph::key(const int v) const {
  const RrtxNode& n = nodes_[v];
  return RrtxKey{std::min(n.g, n.lmc), n.g};
}

void RrtxGraph::verifyQueue(const int v) { queue_.insertOrUpdate(v, key(v)); }

void RrtxGraph::verifyOrphan(const int v) {
  queue_.remove(v);
  if (orphan_[v] == 0) {
    orphan_[v] = 1;
    orphans_.push_back(v);
  }
}

// Drops v's running out-edges (to nodes added after v) that are longer than the current radius,
// except the edge to its parent. The edges v was born with stay, so that v keeps a way to the
// neighbours it met first however small the ball gets.
void RrtxGraph::cullNeighbours(const int v) {
  std::vector<int>& out = links_[v].out;
  size_t kept = 0;
  for (const int id : out) {
    const RrtxEdge& e = edges_[id];
    if (e.to < v || e.length <= radius_ || e.to == nodes_[v].parent) {
      out[kept++] = id;
    } else {
      retireEdge(id);
    }
  }
  out.resize(kept);
}

// lmc(v) lowered to the best of its out-neighbours' lmc plus the edge, among the neighbours that
// are not orphans and not v's own children; the parent follows.
void RrtxGraph::updateLmc(const int v) {
  if (v == 0) {
    return;
  }
  cullNeighbours(v);
  int best = -1;
  for (const int id : links_[v].out) {
    const RrtxEdge& e = edges_[id];
    const RrtxNode& u = nodes_[e.to];
    if (orphan_[e.to] != 0 || u.parent == v) {
      continue;
    }
    const double through_u = e.cost() + u.lmc;
    if (nodes_[v].lmc > through_u) {
      nodes_[v].lmc = through_u;
      best = e.to;
    }
  }
  if (best >= 0) {
    makeParentOf(best, v);
  }
}

// Offers v's lmc to its in-neighbours, when v's cost has dropped by more than epsilon.
void RrtxGraph::rewireNeighbours(const int v) {
  if (!(nodes_[v].g - nodes_[v].lmc > epsilon_)) {
    return;
  }
  cullNeighbours(v);
  const double lmc_v = nodes_[v].lmc;
  for (const int id : links_[v].in) {
    const RrtxEdge& e = edges_[id];
    const int u = e.from;
    if (u == 0 || u == nodes_[v].parent) {
      continue;
    }
    RrtxNode& n = nodes_[u];
    const double through_v = e.cost() + lmc_v;
    if (n.lmc > through_v) {
      n.lmc = through_v;
      makeParentOf(v, u);
      // A queued node's key follows its lmc even when the drop alone would not queue it.
      if (n.g - n.lmc > epsilon_ || queue_.contains(u)) {
        verifyQueue(u);
      }
    }
  }
}

bool RrtxGraph::robotSettled() const {
  const RrtxNode& robot = nodes_[robot_];
  return !(queue_.topKey() < key(robot_)) && robot.g == robot.lmc && std::isfinite(robot.g) &&
         !queue_.contains(robot_);
}

void RrtxGraph::reduceInconsistency() {
  while (!queue_.empty() && (robot_ < 0 || !robotSettled())) {
    const int v = queue_.pop();
    RrtxNode& n = nodes_[v];
    if (n.g - n.lmc > epsilon_) {
      updateLmc(v);
      rewireNeighbours(v);
    }
    n.g = n.lmc;
  }
}

void RrtxGraph::reduceInconsistencyFully() {
  const int robot = robot_;
  robot_ = -1;
  reduceInconsistency();
  robot_ = robot;
}

void RrtxGraph::updateEdges(const std::vector<std::pair<int, int>>& blocked,
                            const std::vector<std::pair<int, int>>& freed) {
  const auto to_ids = [this](const std::vector<std::pair<int, int>>& ends, std::vector<int>& ids) {
    ids.clear();
    for (const auto& [from, to] : ends) {
      if (from < 0 || from >= size() || to < 0 || to >= size()) {
        throw std::invalid_argument("RrtxGraph::updateEdges: no edge " + std::to_string(from) +
                                    " -> " + std::to_string(to) + " (the graph has " +
                                    std::to_string(size()) + " nodes)");
      }
      const int id = findEdge(from, to);
      if (id >= 0) {
        ids.push_back(id);
      }
    }
  };
  to_ids(blocked, blocked_ids_);
  to_ids(freed, freed_ids_);
  updateEdgeIds(blocked_ids_, freed_ids_);
}

void RrtxGraph::updateEdgeIds(const std::vector<int>& blocked, const std::vector<int>& freed) {
  checkEdgeIds(blocked);
  checkEdgeIds(freed);
  if (!freed.empty()) {
    removeObstacle(freed);
    reduceInconsistency();
  }
  if (addNewObstacle(blocked)) {
    propagateDescendants();
    if (robot_ >= 0) {
      verifyQueue(robot_);
    }
    reduceInconsistency();
  }
}

void RrtxGraph::checkEdgeIds(const std::vector<int>& ids) const {
  for (const int id : ids) {
    if (id < 0 || id >= static_cast<int>(edges_.size())) {
      throw std::invalid_argument("RrtxGraph::updateEdgeIds: no edge " + std::to_string(id));
    }
  }
}

// The edges an obstacle no longer blocks: their tails look for a better parent through them
// (each tail once, in the order the edges were given).
void RrtxGraph::removeObstacle(const std::vector<int>& freed) {
  marked_.clear();
  for (const int id : freed) {
    RrtxEdge& e = edges_[id];
    if (e.from < 0 || !e.blocked) {
      continue;
    }
    e.blocked = false;
    if (mark_[e.from] == 0) {
      mark_[e.from] = 1;
      marked_.push_back(e.from);
    }
  }
  for (const int v : marked_) {
    mark_[v] = 0;
    updateLmc(v);
    if (nodes_[v].lmc != nodes_[v].g) {
      verifyQueue(v);
    }
  }
}

// The edges an obstacle now blocks; a node whose parent edge is one of them becomes an orphan.
// Returns whether any edge changed.
bool RrtxGraph::addNewObstacle(const std::vector<int>& blocked) {
  bool changed = false;
  for (const int id : blocked) {
    RrtxEdge& e = edges_[id];
    if (e.from < 0 || e.blocked) {
      continue;
    }
    e.blocked = true;
    changed = true;
    if (nodes_[e.from].parent == e.to) {
      verifyOrphan(e.from);
    }
  }
  return changed;
}

// Every descendant of an orphan is an orphan too. Their non-orphan out-neighbours (and parents)
// are queued with g = infinity, so that popping them offers their costs to the orphans again;
// then every orphan restarts at infinity, with no parent.
void RrtxGraph::propagateDescendants() {
  for (size_t i = 0; i < orphans_.size(); ++i) {
    for (const int child : links_[orphans_[i]].children) {
      verifyOrphan(child);
    }
  }
  for (const int v : orphans_) {
    for (const int id : links_[v].out) {
      const int u = edges_[id].to;
      if (orphan_[u] == 0) {
        nodes_[u].g = RrtxNode::kInfinity;
        verifyQueue(u);
      }
    }
    const int parent = nodes_[v].parent;
    if (parent >= 0 && orphan_[parent] == 0) {
      nodes_[parent].g = RrtxNode::kInfinity;
      verifyQueue(parent);
    }
  }
  for (const int v : orphans_) {
    orphan_[v] = 0;
    detachFromParent(v);
    nodes_[v].g = RrtxNode::kInfinity;
    nodes_[v].lmc = RrtxNode::kInfinity;
  }
  orphans_.clear();
}

}  // namespace rrt_replanner
