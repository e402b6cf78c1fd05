#include "rrt_replanner/planning/nearest_neighbors.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rrt_replanner {

// A bucket kd-tree with midpoint splits: each cell holds up to kBucket points and, when full,
// splits in the middle of its longer side. Its depth depends on how close points are, not on the
// order they arrive in, which matters here: a tree grows outwards from its root, an order that
// degenerates a kd-tree that splits at the inserted points. (nanoflann's dynamic index, a forest of
// static trees, was tried first; its queries cost about three times as much at RRT* sizes.)
// When a point falls outside the root cell, the root doubles towards it.
struct NearestNeighbors::Index {
  static constexpr size_t kBucket = 12;
  struct Cell {
    Box2 box;
    int child[2]{-1, -1};  // lower, upper half; -1: a leaf
    bool split_x{true};
    double split{0.0};
    std::vector<int> points;     // leaves only
    std::vector<Point2> coords;  // leaves only: where each of `points` is, read without a lookup
  };
  std::vector<Point2> points;
  std::vector<Cell> cells;
  int root{-1};

  void clear() {
    points.clear();
    cells.clear();
    root = -1;
  }

  void growRootTowards(const Point2& p) {
    while (!cells[root].box.contains(p)) {
      const Cell old = cells[root];
      const double w = old.box.length(), h = old.box.width();
      Cell parent{old.box, {-1, -1}, w <= h, 0.0, {}, {}};
      const bool grow_x = w <= h;
      const bool towards_low = grow_x ? p.x < old.box.min_x : p.y < old.box.min_y;
      if (grow_x) {
        parent.box.min_x = towards_low ? old.box.min_x - w : old.box.min_x;
        parent.box.max_x = towards_low ? old.box.max_x : old.box.max_x + w;
        parent.split = towards_low ? old.box.min_x : old.box.max_x;
      } else {
        parent.box.min_y = towards_low ? old.box.min_y - h : old.box.min_y;
        parent.box.max_y = towards_low ? old.box.max_y : old.box.max_y + h;
        parent.split = towards_low ? old.box.min_y : old.box.max_y;
      }
      Cell sibling = parent;
      sibling.child[0] = sibling.child[1] = -1;
      if (grow_x) {
        (towards_low ? sibling.box.max_x : sibling.box.min_x) = parent.split;
      } else {
        (towards_low ? sibling.box.max_y : sibling.box.min_y) = parent.split;
      }
      cells.push_back(sibling);
      const int sibling_id = static_cast<int>(cells.size()) - 1;
      parent.child[0] = towards_low ? sibling_id : root;
      parent.child[1] = towards_low ? root : sibling_id;
      cells.push_back(parent);
      root = static_cast<int>(cells.size()) - 1;
    }
  }

  void splitLeaf(const int id) {
    Cell& c = cells[id];
    const bool split_x = c.box.length() >= c.box.width();
    const double split =
        split_x ? 0.5 * (c.box.min_x + c.box.max_x) : 0.5 * (c.box.min_y + c.box.max_y);
    if ((split_x ? c.box.length() : c.box.width()) < 1e-9) return;  // coincident points
    Cell low{c.box, {-1, -1}, true, 0.0, {}, {}};
    Cell high = low;
    (split_x ? low.box.max_x : low.box.max_y) = split;
    (split_x ? high.box.min_x : high.box.min_y) = split;
    for (const int i : c.points) {
      Cell& half = (split_x ? points[i].x : points[i].y) < split ? low : high;
      half.points.push_back(i);
      half.coords.push_back(points[i]);
    }
    cells.push_back(std::move(low));
    cells.push_back(std::move(high));
    Cell& parent = cells[id];  // the pushes may have moved it
    parent.points = {};
    parent.coords = {};
    parent.split_x = split_x;
    parent.split = split;
    parent.child[0] = static_cast<int>(cells.size()) - 2;
    parent.child[1] = static_cast<int>(cells.size()) - 1;
  }

  void add(const Point2& p) {
    const int id = static_cast<int>(points.size());
    points.push_back(p);
    if (root < 0) {
      cells.push_back(Cell{Box2::around(p).grown(1.0), {-1, -1}, true, 0.0, {}, {}});
      root = 0;
    }
    growRootTowards(p);
    int cell = root;
    while (cells[cell].child[0] >= 0) {
      const Cell& c = cells[cell];
      cell = c.child[(c.split_x ? p.x : p.y) < c.split ? 0 : 1];
    }
    cells[cell].points.push_back(id);
    cells[cell].coords.push_back(p);
    if (cells[cell].points.size() > kBucket) splitLeaf(cell);
  }

  void removeAndRenumber(const std::vector<int>& renumbered) {
    for (Cell& c : cells) {
      if (c.child[0] >= 0) continue;
      size_t kept = 0;
      for (size_t j = 0; j < c.points.size(); ++j) {
        if (renumbered[c.points[j]] < 0) continue;
        c.coords[kept] = c.coords[j];
        c.points[kept++] = renumbered[c.points[j]];
      }
      c.points.resize(kept);
      c.coords.resize(kept);
    }
    size_t kept = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      if (renumbered[i] >= 0) points[kept++] = points[i];
    }
    points.resize(kept);
    if (points.empty()) clear();
  }

  void nearest(const int cell, const Point2& q, int& best, double& best_squared) const {
    const Cell& c = cells[cell];
    if (c.child[0] < 0) {
      for (size_t j = 0; j < c.points.size(); ++j) {
        const int i = c.points[j];
        const double dx = q.x - c.coords[j].x, dy = q.y - c.coords[j].y;
        const double squared = dx * dx + dy * dy;
        if (squared < best_squared || (squared == best_squared && i < best)) {
          best = i;
          best_squared = squared;
        }
      }
      return;
    }
    const int first = (c.split_x ? q.x : q.y) < c.split ? 0 : 1;
    for (const int side : {first, 1 - first}) {
      const Cell& child = cells[c.child[side]];
      if (child.box.squaredDistanceTo(q) <= best_squared)
        nearest(c.child[side], q, best, best_squared);
    }
  }

  void withinRadius(const int cell, const Point2& q, const double squared_radius,
                    std::vector<int>& out) const {
    const Cell& c = cells[cell];
    if (c.box.squaredDistanceTo(q) >= squared_radius) return;
    // A cell wholly inside the radius: its points all pass the test below (the distances, rounded,
    // are at most the farthest corner's), in the same order.
    if (squaredFarthest(c.box, q) < squared_radius) {
      appendAll(cell, out);
      return;
    }
    if (c.child[0] < 0) {
      // Without a branch per point: inside or not is a coin toss near the radius.
      size_t n = out.size();
      out.resize(n + c.points.size());
      for (size_t j = 0; j < c.points.size(); ++j) {
        const double dx = q.x - c.coords[j].x, dy = q.y - c.coords[j].y;
        out[n] = c.points[j];
        n += dx * dx + dy * dy < squared_radius ? 1 : 0;
      }
      out.resize(n);
      return;
    }
    withinRadius(c.child[0], q, squared_radius, out);
    withinRadius(c.child[1], q, squared_radius, out);
  }

  static double squaredFarthest(const Box2& box, const Point2& q) {
    const double dx = std::max(q.x - box.min_x, box.max_x - q.x);
    const double dy = std::max(q.y - box.min_y, box.max_y - q.y);
    return dx * dx + dy * dy;
  }

  void appendAll(const int cell, std::vector<int>& out) const {
    const Cell& c = cells[cell];
    if (c.child[0] < 0) {
      out.insert(out.end(), c.points.begin(), c.points.end());
      return;
    }
    appendAll(c.child[0], out);
    appendAll(c.child[1], out);
  }
};

NearestNeighbors::NearestNeighbors() : index_(std::make_unique<Index>()) {}
NearestNeighbors::~NearestNeighbors() = default;

void NearestNeighbors::clear() { index_->clear(); }

void NearestNeighbors::add(const Point2& p) { index_->add(p); }

void NearestNeighbors::removeAndRenumber(const std::vector<int>& renumbered) {
  if (renumbered.size() != index_->points.size()) {
    throw std::invalid_argument("removeAndRenumber: one entry per point expected");
  }
  index_->removeAndRenumber(renumbered);
}

int NearestNeighbors::size() const { return static_cast<int>(index_->points.size()); }

int NearestNeighbors::nearest(const Point2& p) const {
  int best = -1;
  double best_squared = std::numeric_limits<double>::infinity();
  if (index_->root >= 0) index_->nearest(index_->root, p, best, best_squared);
  return best;
}

void NearestNeighbors::withinRadius(const Point2& p, const double radius,
                                    std::vector<int>& out) const {
  out.clear();
  if (index_->root >= 0) index_->withinRadius(index_->root, p, radius * radius, out);
}

int NearestNeighbors::nearestByScan(const Point2& p) const {
  int best = -1;
  double best_squared = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double dx = p.x - index_->points[i].x, dy = p.y - index_->points[i].y;
    if (dx * dx + dy * dy < best_squared) best = i, best_squared = dx * dx + dy * dy;
  }
  return best;
}

void NearestNeighbors::withinRadiusByScan(const Point2& p, const double radius,
                                          std::vector<int>& out) const {
  out.clear();
  for (int i = 0; i < size(); ++i) {
    const double dx = p.x - index_->points[i].x, dy = p.y - index_->points[i].y;
    if (dx * dx + dy * dy < radius * radius) out.push_back(i);
  }
}

}  // namespace rrt_replanner
