// What an RRT* does with a sample: one RrtStarStep of the variant's NearestRule, and, when that
// adds nothing (the nearest node's edge is blocked, or no cheaper neighbour's edge is free), the
// step again with every neighbour a candidate parent, whatever it costs (NearestRule::
// kAnyNeighbour), its new pose screened first. In a narrow bend the nearest node is often one the
// robot cannot turn at (close to a wall its turn on the spot sweeps a disk of the footprint's
// half diagonal) while a neighbour further back drives through in a straight line; the report's
// rule would drop the sample, and the bend would wait for one nearly straight ahead of the node.
// Samples whose step is free are grown exactly as the variant's rule grows them.
#pragma once

#include "rrt_replanner/planning/rrt_star_step.h"

namespace rrt_replanner {

class RrtStarExtension {
 public:
  RrtStarExtension(double step_length, NearestRule rule)
      : step_(step_length, rule), detour_(step_length, NearestRule::kAnyNeighbour) {}

  // `checks`: the variant's edge checks; `screened`: the same with new poses in collision dropped
  // before any edge. Returns the new node, or -1 if none was added.
  int extend(Tree& tree, const Point2& target, double radius, const EdgeChecks& checks,
             const EdgeChecks& screened) {
    const int added = step_.extend(tree, target, radius, checks);
    return added >= 0 ? added : detour_.extend(tree, target, radius, screened);
  }

 private:
  RrtStarStep step_;
  RrtStarStep detour_;
};

}  // namespace rrt_replanner
