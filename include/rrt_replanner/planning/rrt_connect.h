// RRT-Connect: J. J. Kuffner and S. M. LaValle, "RRT-Connect: an efficient approach to
// single-query path planning", ICRA 2000, on the two trees of BidirectionalPlanner. Each
// iteration one tree extends a step towards the sample, the other connects towards the new node
// (steps until it is reached or blocked), and the trees swap roles; where a connect reaches the
// new node the trees are joined. Both grow as extendTowards does, with its detour for blocked
// steps within the search radius. It keeps growing and joining until the budget ends, the
// cheapest joined path kept.
#pragma once

#include "rrt_replanner/planning/bidirectional_planner.h"

namespace rrt_replanner {

class RrtConnect : public BidirectionalPlanner {
 public:
  using BidirectionalPlanner::BidirectionalPlanner;
  std::string name() const override { return "rrt_connect"; }

 protected:
  // Extends one tree a step towards `target` and connects the other towards the new node.
  bool grow(bool in_start_tree, const Point2& target) override;
};

}  // namespace rrt_replanner
