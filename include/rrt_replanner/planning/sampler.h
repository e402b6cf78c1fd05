// Samples of the plane for the RRT family: uniform over the arena with a goal bias, and, once a
// solution of cost c is known, uniform over the informed set, the ellipse of points that could
// lie on a cheaper path (Gammell, Srinivasa & Barfoot, "Informed RRT*", IROS 2014).
#pragma once

#include <random>

#include "rrt_replanner/world/geometry.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

// The arena's interior as sampling bounds.
Box2 samplingBounds(const Arena& arena);

class Sampler {
 public:
  Sampler(const Box2& bounds, const Point2& goal, double goal_bias);

  // The point sampled with probability goal_bias (a goal-rooted tree's is the robot, which moves).
  void setGoal(const Point2& goal) { goal_ = goal; }

  Point2 sample(std::mt19937_64& rng) const { return sample(rng, goal_); }
  // The same with `biased` sampled with probability goal_bias (a goal-rooted tree grown beside a
  // start-rooted one aims at the start).
  Point2 sample(std::mt19937_64& rng, const Point2& biased) const;

  // Area of the region samples come from: the bounds, or the informed ellipse if smaller.
  double measure() const;

  // From now on sample the ellipse with foci `start` and `goal` whose points x satisfy
  // |start - x| + |x - goal| <= major_axis (intersected with the bounds). Infinity: uniform.
  void setInformed(const Point2& start, double major_axis);

 private:
  Point2 uniform(std::mt19937_64& rng) const;

  Box2 bounds_;
  Point2 goal_;
  double goal_bias_;
  Point2 focus_;
  double major_axis_;
};

}  // namespace rrt_replanner
