// RRT*: S. Karaman and E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
// IJRR 30(7), 2011 (Algorithm 6), grown from the start one RrtStarExtension at a time (the
// report's step, and a detour through any neighbour when it is blocked): each new node
// takes the cheapest parent within the search radius, then the neighbours it makes cheaper move
// under it. A rewired node's heading changes, so the turns at it towards its children are checked
// again before the move (StartTreeChecks::reparentFree).
//
// With PlannerParams::informed, once a solution exists samples come from its informed ellipse
// (Gammell, Srinivasa & Barfoot, IROS 2014); with PlannerParams::shrinking_radius the neighbourhood
// shrinks as Karaman & Frazzoli prescribe, over the area actually sampled. Both together are the
// algorithm "informed_rrt_star", which also checks lazily: a new pose in collision is dropped
// at once, and the edge from the nearest node is checked only if no cheaper parent is free.
#pragma once

#include <random>

#include "rrt_replanner/planning/rrt_star_extension.h"
#include "rrt_replanner/planning/tree_planner.h"

namespace rrt_replanner {

class RrtStar : public TreePlanner {
 public:
  RrtStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
          const PlannerParams& params, std::mt19937_64& rng);
  std::string name() const override { return params().informed ? "informed_rrt_star" : "rrt_star"; }

 protected:
  void iterate() override;

 private:
  double searchRadius() const;

  RrtStarExtension step_;
};

}  // namespace rrt_replanner
