// Growing a tree towards a point without RRT*'s rewiring, in either direction (the EdgeChecks of
// the tree's direction say which edges are free): RRT's extend, one step from the nearest node,
// and RRT-Connect's connect, steps towards the same point until it is reached or an edge is
// blocked (Kuffner & LaValle, ICRA 2000).
//
// In a narrow bend the nearest node is often one the robot cannot turn at: close to a wall, its
// turn on the spot sweeps a disk of the footprint's half diagonal, and it can be left only
// straight ahead. When the nearest node's step is blocked, the steered point is reached instead
// from another node within `detour_radius` of it, nearest first, along a straight way in steps
// of at most step_length (so no edge is longer than a step, and the nodes on the way need no
// turn): a node further back, where the turn fits, drives through the bend in one line.
#pragma once

#include <functional>

#include "rrt_replanner/planning/tree.h"
#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {

struct Growth {
  double step_length;         // m: longest edge
  double detour_radius{0.0};  // m: where a blocked step looks for another node (0: nowhere)
  const EdgeChecks& checks;   // the edges of the tree's direction
  // Called with every node added.
  std::function<void(int)> added{[](int) {}};
};

// One step from the nearest node towards `target` (or a detour to the same point). Returns the
// last node added, -1 if none was (blocked, or the nearest node is at the target already).
int extendTowards(Tree& tree, const Point2& target, const Growth& growth);

struct Connection {
  int last{-1};         // the node nearest the target when the connect stopped
  bool reached{false};  // whether `last` is at the target
};

// Steps towards `target` until one is blocked or a node is at the target.
Connection connectTowards(Tree& tree, const Point2& target, const Growth& growth);

}  // namespace rrt_replanner
