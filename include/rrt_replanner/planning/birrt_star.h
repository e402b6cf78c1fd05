// A bidirectional RRT* on the two trees of BidirectionalPlanner: the trees take turns to grow one
// RrtStarExtension towards the sample (the report's rule and fixed search radius, each tree its
// own chooseParent and rewire), and each new node is joined to the other tree's nodes within the
// search radius, cheapest joined path first, the first free join kept. Anytime: joins go on as
// both trees improve, and only a cheaper path replaces the best (in the spirit of Akgun &
// Stilman's B-RRT*, IROS 2011, and of Klemm et al.'s RRT*-Connect, ROBIO 2015).
#pragma once

#include <utility>
#include <vector>

#include "rrt_replanner/planning/bidirectional_planner.h"
#include "rrt_replanner/planning/rrt_star_extension.h"

namespace rrt_replanner {

class BiRrtStar : public BidirectionalPlanner {
 public:
  BiRrtStar(std::shared_ptr<const MotionChecker> checker, const PlanningProblem& problem,
            const PlannerParams& params, std::mt19937_64& rng);
  std::string name() const override { return "birrt_star"; }

 protected:
  // One RRT* step of one tree towards `target`, the new node joined to the other tree.
  bool grow(bool in_start_tree, const Point2& target) override;

 private:
  // Joins the new node `added` of the tree grown (the start tree if `in_start_tree`) to the other
  // tree's nodes near it, cheapest joined path first.
  void joinNear(int added, bool in_start_tree);

  RrtStarExtension step_;
  std::vector<int> near_;  // scratch, reused between iterations
  std::vector<std::pair<double, int>> candidates_;
};

}  // namespace rrt_replanner
