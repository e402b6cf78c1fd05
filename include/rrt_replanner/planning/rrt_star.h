// RRT*: S. Karaman and E. Frazzoli, "Sampling-based algorithms for optimal motion planning",
// IJRR 30(7), 2011 (Algorithm 6). Each new node takes the parent among its neighbours within
// the search radius that gives it the lowest cost through a free edge (chooseParent), then every
// neighbour that would be cheaper through the new node is moved under it (rewire), with the
// correct test cost(new) + dist(new, n) < cost(n) (the report's pseudo-code compared a node's cost
// with itself plus a distance, always true). A rewired node's heading changes, so the
// turns at it towards its children are checked again before the move.
//
// With PlannerParams::informed, once a solution exists samples come from its informed ellipse
// (Gammell, Srinivasa & Barfoot, IROS 2014); with PlannerParams::shrinking_radius the neighbourhood
// shrinks as Karaman & Frazzoli prescribe, over the area actually sampled. Both together are the
// algorithm "informed_rrt_star", which also checks lazily: a new pose in collision is dropped
// at once, and the edge from the nearest node is checked only if no cheaper parent is free.
#pragma once

#include <vector>

#include "rrt_replanner/planning/tree_planner.h"

namespace rrt_replanner {

class RrtStar : public TreePlanner {
 public:
  using TreePlanner::TreePlanner;
  std::string name() const override { return params().informed ? "informed_rrt_star" : "rrt_star"; }

 protected:
  void iterate() override;

 private:
  double searchRadius() const;
  // The cheapest neighbour with a free edge to new_pose; -1 if none. The nearest node's edge is
  // checked only if it is not known to be free.
  int chooseParent(const Pose2& new_pose, int nearest, bool nearest_free,
                   const std::vector<int>& near);
  void rewire(int new_node, const std::vector<int>& near);
  // Whether every edge below `node` is free when the robot is at `node` with `pose` at `time`.
  bool subtreeFreeFrom(int node, const Pose2& pose, double time) const;

  std::vector<int> near_;  // scratch, reused between iterations
  std::vector<std::pair<double, int>> candidates_;
};

}  // namespace rrt_replanner
