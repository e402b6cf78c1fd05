#include "rrt_replanner/planning/rrt_connect.h"

#include "rrt_replanner/planning/tree_extension.h"

namespace rrt_replanner {

bool RrtConnect::grow(const bool in_start_tree, const Point2& target) {
  const double detour = params().search_radius;
  const StartTreeChecks start_checks = edgeChecks(true);
  const GoalTreeChecks goal_checks = goalChecks();
  const Growth start{params().step_length, detour, start_checks,
                     [this](const int n) { noteNode(n); }};
  const Growth goal{params().step_length, detour, goal_checks};
  const auto position = [](const Tree& tree, const int n) {
    return Point2{tree.node(n).pose.x, tree.node(n).pose.y};
  };
  if (in_start_tree) {
    const int a = extendTowards(tree_, target, start);
    if (a < 0) return false;
    const Connection b = connectTowards(goal_tree_, position(tree_, a), goal);
    if (b.reached) join(a, b.last);
    return true;
  }
  const int b = extendTowards(goal_tree_, target, goal);
  if (b < 0) return false;
  const Connection a = connectTowards(tree_, position(goal_tree_, b), start);
  if (a.reached) join(a.last, b);
  return true;
}

}  // namespace rrt_replanner
