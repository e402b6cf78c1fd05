#include "rrt_replanner/planning/nearest_neighbors.h"

#include <limits>

namespace rrt_replanner {

// An incremental 2-d tree: each point is a node that splits its cell at its own coordinate, on x
// at even depths and y at odd ones. No rebalancing: the RRT family inserts points in random order,
// which keeps the expected depth logarithmic. (nanoflann's dynamic index, a forest of static
// trees, was tried first; its queries cost three times as much at RRT* sizes.)
struct NearestNeighbors::Index {
  struct Node {
    Point2 p;
    int child[2]{-1, -1};  // below, above the split
  };
  std::vector<Node> nodes;

  void add(const Point2& p) {
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(Node{p, {-1, -1}});
    if (id == 0) return;
    int current = 0;
    for (int depth = 0;; ++depth) {
      Node& n = nodes[current];
      const bool above = depth % 2 == 0 ? p.x >= n.p.x : p.y >= n.p.y;
      int& next = n.child[above ? 1 : 0];
      if (next < 0) {
        next = id;
        return;
      }
      current = next;
    }
  }

  void nearest(const int node, const int depth, const Point2& q, int& best,
               double& best_squared) const {
    if (node < 0) return;
    const Node& n = nodes[node];
    const double dx = q.x - n.p.x, dy = q.y - n.p.y;
    const double squared = dx * dx + dy * dy;
    if (squared < best_squared || (squared == best_squared && node < best)) {
      best = node;
      best_squared = squared;
    }
    const double offset = depth % 2 == 0 ? dx : dy;
    const int near_side = offset >= 0.0 ? 1 : 0;
    nearest(n.child[near_side], depth + 1, q, best, best_squared);
    if (offset * offset <= best_squared) {
      nearest(n.child[1 - near_side], depth + 1, q, best, best_squared);
    }
  }

  void withinRadius(const int node, const int depth, const Point2& q, const double squared_radius,
                    const double radius, std::vector<int>& out) const {
    if (node < 0) return;
    const Node& n = nodes[node];
    const double dx = q.x - n.p.x, dy = q.y - n.p.y;
    if (dx * dx + dy * dy < squared_radius) out.push_back(node);
    const double offset = depth % 2 == 0 ? dx : dy;
    if (offset >= -radius) withinRadius(n.child[1], depth + 1, q, squared_radius, radius, out);
    if (offset < radius) withinRadius(n.child[0], depth + 1, q, squared_radius, radius, out);
  }
};

NearestNeighbors::NearestNeighbors() : index_(std::make_unique<Index>()) {}
NearestNeighbors::~NearestNeighbors() = default;

void NearestNeighbors::clear() { index_->nodes.clear(); }

void NearestNeighbors::add(const Point2& p) { index_->add(p); }

int NearestNeighbors::size() const { return static_cast<int>(index_->nodes.size()); }

int NearestNeighbors::nearest(const Point2& p) const {
  int best = -1;
  double best_squared = std::numeric_limits<double>::infinity();
  if (!index_->nodes.empty()) index_->nearest(0, 0, p, best, best_squared);
  return best;
}

void NearestNeighbors::withinRadius(const Point2& p, const double radius,
                                    std::vector<int>& out) const {
  out.clear();
  if (index_->nodes.empty()) return;
  index_->withinRadius(0, 0, p, radius * radius, radius, out);
}

int NearestNeighbors::nearestByScan(const Point2& p) const {
  int best = -1;
  double best_squared = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double dx = p.x - index_->nodes[i].p.x, dy = p.y - index_->nodes[i].p.y;
    if (dx * dx + dy * dy < best_squared) best = i, best_squared = dx * dx + dy * dy;
  }
  return best;
}

void NearestNeighbors::withinRadiusByScan(const Point2& p, const double radius,
                                          std::vector<int>& out) const {
  out.clear();
  for (int i = 0; i < size(); ++i) {
    const double dx = p.x - index_->nodes[i].p.x, dy = p.y - index_->nodes[i].p.y;
    if (dx * dx + dy * dy < radius * radius) out.push_back(i);
  }
}

}  // namespace rrt_replanner
