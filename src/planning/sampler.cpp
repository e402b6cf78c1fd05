#include "rrt_replanner/planning/sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrt_replanner {

Box2 samplingBounds(const Arena& arena) { return arena.interior(); }

Sampler::Sampler(const Box2& bounds, const Point2& goal, const double goal_bias)
    : bounds_(bounds),
      goal_(goal),
      goal_bias_(goal_bias),
      focus_(goal),
      major_axis_(std::numeric_limits<double>::infinity()) {}

void Sampler::setInformed(const Point2& start, const double major_axis) {
  focus_ = start;
  major_axis_ = major_axis;
}

Point2 Sampler::uniform(std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> x(bounds_.min_x, bounds_.max_x);
  std::uniform_real_distribution<double> y(bounds_.min_y, bounds_.max_y);
  const double focal = planarDistance(focus_, goal_);
  if (!std::isfinite(major_axis_) || major_axis_ <= focal) {
    const double px = x(rng);
    return Point2{px, y(rng)};
  }
  // Uniform in the unit disk, stretched to the ellipse and turned onto the foci's axis. Rejected
  // while outside the bounds; falls back to the bounds if the ellipse barely meets them.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double a = 0.5 * major_axis_;
  const double b = 0.5 * std::sqrt(major_axis_ * major_axis_ - focal * focal);
  const double angle = std::atan2(goal_.y - focus_.y, goal_.x - focus_.x);
  const Transform2 ellipse(Pose2{0.5 * (goal_.x + focus_.x), 0.5 * (goal_.y + focus_.y), angle});
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double r = std::sqrt(unit(rng));
    const double theta = 2.0 * M_PI * unit(rng);
    const Point2 p = ellipse.apply(Point2{a * r * std::cos(theta), b * r * std::sin(theta)});
    if (bounds_.contains(p)) return p;
  }
  const double px = x(rng);
  return Point2{px, y(rng)};
}

double Sampler::measure() const {
  const double bounds_area = bounds_.length() * bounds_.width();
  const double focal = norm(goal_.x - focus_.x, goal_.y - focus_.y);
  if (!std::isfinite(major_axis_) || major_axis_ <= focal) return bounds_area;
  const double a = 0.5 * major_axis_;
  const double b = 0.5 * std::sqrt(major_axis_ * major_axis_ - focal * focal);
  return std::min(bounds_area, M_PI * a * b);
}

Point2 Sampler::sample(std::mt19937_64& rng, const Point2& biased) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng) < goal_bias_) return biased;
  return uniform(rng);
}

}  // namespace rrt_replanner
