// RRT: S. M. LaValle, "Rapidly-exploring random trees: a new tool for path planning", TR 98-11,
// Iowa State University, 1998. The report's Algorithm "RRT": sample (with a goal bias), extend the
// nearest node by at most one step, keep the extension if its edge is free; a blocked step is
// taken instead from another node nearby, in steps along a straight way (extendTowards, for
// narrow bends where the nearest node cannot turn). It keeps growing until the budget ends and
// returns the cheapest path into the goal region found so far, as the report's costs (falling with
// iterations) imply.
#pragma once

#include "rrt_replanner/planning/tree_planner.h"

namespace rrt_replanner {

class Rrt : public TreePlanner {
 public:
  using TreePlanner::TreePlanner;
  std::string name() const override { return "rrt"; }

 protected:
  void iterate() override;
};

}  // namespace rrt_replanner
