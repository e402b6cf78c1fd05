// BIT*'s samples not yet in the tree, with the batch each was drawn for, indexed for radius
// queries.
#pragma once

#include <functional>
#include <vector>

#include "rrt_replanner/planning/nearest_neighbors.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

class BitStarSamples {
 public:
  struct Sample {
    Point2 at;
    int batch{0};  // the batch it was drawn for
    int node{-1};  // its tree node once connected
  };

  void clear();
  // A sample for batch `batch`, indexed when that batch starts.
  void add(const Point2& p, int batch);
  // Starts batch `batch`: drops the connected samples and those `keep` rejects, and indexes the
  // rest. Indices of samples change here, and only here.
  void startBatch(int batch, const std::function<bool(const Point2&)>& keep);
  // The unconnected samples closer than `radius` to p drawn for batches after `after`.
  void near(const Point2& p, double radius, int after, std::vector<int>& out) const;
  // The current batch's samples.
  const std::vector<int>& fresh() const { return fresh_; }

  Sample& operator[](const int i) { return samples_[i]; }
  const Sample& operator[](const int i) const { return samples_[i]; }
  int size() const { return static_cast<int>(samples_.size()); }

 private:
  std::vector<Sample> samples_;
  int indexed_{0};  // samples_[0, indexed_) are in index_
  NearestNeighbors index_;
  std::vector<int> fresh_;
  mutable std::vector<int> scratch_;
};

}  // namespace rrt_replanner
