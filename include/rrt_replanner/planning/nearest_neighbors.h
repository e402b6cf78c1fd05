// Nearest and radius queries over a growing set of planar points: an incremental kd-tree of our
// own, with a linear scan as the reference the tests compare it with.
#pragma once

#include <memory>
#include <vector>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

class NearestNeighbors {
 public:
  NearestNeighbors();
  ~NearestNeighbors();
  NearestNeighbors(const NearestNeighbors&) = delete;
  NearestNeighbors& operator=(const NearestNeighbors&) = delete;

  void clear();
  // Points are numbered in the order they are added, from 0.
  void add(const Point2& p);
  // Drops the points whose entry in `renumbered` is -1 and numbers the others as it says (in the
  // same order: renumbered[i] counts the points kept before i). The cells stay as they are, so
  // this costs a pass over the points, not a rebuild.
  void removeAndRenumber(const std::vector<int>& renumbered);
  int size() const;
  // Index of the closest point (the lowest index among equals); -1 when empty.
  int nearest(const Point2& p) const;
  // Indices of the points closer than `radius`, in an order that depends only on the points
  // added (deterministic). Not safe to call from several threads at once (a reused buffer).
  void withinRadius(const Point2& p, double radius, std::vector<int>& out) const;

  // The same queries by linear scan: the tests' reference.
  int nearestByScan(const Point2& p) const;
  void withinRadiusByScan(const Point2& p, double radius, std::vector<int>& out) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace rrt_replanner
