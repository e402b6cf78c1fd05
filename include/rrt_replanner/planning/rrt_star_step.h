// One step of RRT* (S. Karaman and E. Frazzoli, "Sampling-based algorithms for optimal motion
// planning", IJRR 30(7), 2011, Algorithm 6), the one RrtStar (informed or not) and DynamicRrt
// grow their trees with: steer from the nearest node towards a sample, choose the parent that
// gives the new node the lowest cost through a free edge (chooseParent), insert it, and move under
// it every neighbour it makes cheaper (rewire), with the correct test cost(new) + dist(new, n) <
// cost(n) (the report's pseudo-code compared a node's cost with itself plus a distance, always
// true). Tree::reparent carries the new costs down the moved subtrees.
//
// The tree's direction is the only thing the step does not know: costs are lengths from the root
// or to it, and which way an edge is driven, and when, is what the EdgeChecks of the tree's
// direction answer (tree_checks.h). NearestRule says what a variant asks of the nearest node.
#pragma once

#include <utility>
#include <vector>

#include "rrt_replanner/planning/tree.h"
#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {

enum class NearestRule {
  // The report's RRT*: the new node is added only if the nearest node reaches it, and that edge
  // is checked first; a neighbour is a parent only if it is cheaper than the nearest node.
  kCheckedFirst,
  // The same, checked lazily: the nearest node's edge is checked only if no cheaper neighbour's
  // is free (informed RRT*).
  kCheckedLast,
  // Dynamic RRT: the nearest node is one neighbour among the others (and joins them when outside
  // the radius), and the cheapest neighbour with a free edge is the parent, whatever it costs:
  // a repair grows where the robot is boxed in, and takes any way out.
  kAnyNeighbour,
};

class RrtStarStep {
 public:
  RrtStarStep(double step_length, NearestRule rule) : step_length_(step_length), rule_(rule) {}

  // Grows `tree` towards `target` by at most one node, taking its neighbours within `radius`,
  // with the edge checks of the tree's direction. Returns the new node, or -1 if none was added.
  int extend(Tree& tree, const Point2& target, double radius, const EdgeChecks& checks);

 private:
  // The cheapest candidate parent of a new node at `at` with a free edge; -1 if none.
  int chooseParent(const Tree& tree, const Point2& at, int nearest, const EdgeChecks& checks);
  // Whether candidate n's edge to a new node at `at` is free.
  bool reaches(const Tree& tree, const Point2& at, int n, int nearest,
               const EdgeChecks& checks) const;
  void rewire(Tree& tree, int added, const EdgeChecks& checks) const;

  double step_length_;
  NearestRule rule_;
  // Scratch, reused between steps: the neighbours, their distances to the new node and the
  // new node's cost through each, and the candidate parents with those costs.
  std::vector<int> near_;
  std::vector<double> distances_;
  std::vector<double> costs_through_;
  std::vector<std::pair<double, int>> candidates_;
};

}  // namespace rrt_replanner
