#include "rrt_replanner/planning/bit_star_samples.h"

namespace rrt_replanner {

void BitStarSamples::clear() {
  samples_.clear();
  indexed_ = 0;
  index_.clear();
  fresh_.clear();
}

void BitStarSamples::add(const Point2& p, const int batch) {
  samples_.push_back(Sample{p, batch, -1});
}

void BitStarSamples::startBatch(const int batch, const std::function<bool(const Point2&)>& keep) {
  // The index keeps its cells and renumbers what stays; only the new samples are inserted.
  std::vector<int> renumbered(indexed_, -1);
  std::vector<Sample> kept;
  kept.reserve(samples_.size());
  for (int i = 0; i < size(); ++i) {
    const Sample& s = samples_[i];
    if (s.node >= 0 || !keep(s.at)) continue;
    if (i < indexed_) renumbered[i] = static_cast<int>(kept.size());
    kept.push_back(s);
  }
  index_.removeAndRenumber(renumbered);
  samples_.swap(kept);
  fresh_.clear();
  for (int i = index_.size(); i < size(); ++i) index_.add(samples_[i].at);
  for (int i = 0; i < size(); ++i) {
    if (samples_[i].batch == batch) fresh_.push_back(i);
  }
  indexed_ = size();
}

void BitStarSamples::near(const Point2& p, const double radius, const int after,
                          std::vector<int>& out) const {
  out.clear();
  index_.withinRadius(p, radius, scratch_);
  for (const int i : scratch_) {
    if (samples_[i].node < 0 && samples_[i].batch > after) out.push_back(i);
  }
}

}  // namespace rrt_replanner
