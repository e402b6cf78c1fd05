#include "rrt_replanner/planning/nearest_neighbors.h"

// nanoflann 1.4.3's dynamic index leaves a bounding box uninitialised until its first build,
// which GCC 12 flags where the template is instantiated, here: the warning is about its code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>

#include <algorithm>
#include <limits>

namespace rrt_replanner {
namespace {

struct Cloud {
  std::vector<Point2> points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(const size_t i, const size_t dim) const {
    return dim == 0 ? points[i].x : points[i].y;
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                               2, size_t>;

double squaredDistance(const Point2& a, const Point2& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

}  // namespace

struct NearestNeighbors::Index {
  Cloud cloud;
  std::unique_ptr<KdTree> tree;
  void reset() {
    cloud.points.clear();
    tree = std::make_unique<KdTree>(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }
};

NearestNeighbors::NearestNeighbors() : index_(std::make_unique<Index>()) { index_->reset(); }
NearestNeighbors::~NearestNeighbors() = default;

void NearestNeighbors::clear() { index_->reset(); }

void NearestNeighbors::add(const Point2& p) {
  index_->cloud.points.push_back(p);
  const size_t i = index_->cloud.points.size() - 1;
  index_->tree->addPoints(i, i);
}

int NearestNeighbors::size() const { return static_cast<int>(index_->cloud.points.size()); }

int NearestNeighbors::nearest(const Point2& p) const {
  if (index_->cloud.points.empty()) return -1;
  size_t index = 0;
  double distance = 0.0;
  nanoflann::KNNResultSet<double, size_t> result(1);
  result.init(&index, &distance);
  const double query[2] = {p.x, p.y};
  index_->tree->findNeighbors(result, query, nanoflann::SearchParams());
  return static_cast<int>(index);
}

void NearestNeighbors::withinRadius(const Point2& p, const double radius,
                                    std::vector<int>& out) const {
  out.clear();
  if (index_->cloud.points.empty()) return;
  std::vector<std::pair<size_t, double>> matches;
  nanoflann::RadiusResultSet<double, size_t> result(radius * radius, matches);
  const double query[2] = {p.x, p.y};
  index_->tree->findNeighbors(result, query, nanoflann::SearchParams());
  for (const auto& match : matches) out.push_back(static_cast<int>(match.first));
  std::sort(out.begin(), out.end());
}

int NearestNeighbors::nearestByScan(const Point2& p) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    const double d = squaredDistance(p, index_->cloud.points[i]);
    if (d < best_distance) best = i, best_distance = d;
  }
  return best;
}

void NearestNeighbors::withinRadiusByScan(const Point2& p, const double radius,
                                          std::vector<int>& out) const {
  out.clear();
  for (int i = 0; i < size(); ++i) {
    if (squaredDistance(p, index_->cloud.points[i]) < radius * radius) out.push_back(i);
  }
}

}  // namespace rrt_replanner

#pragma GCC diagnostic pop
