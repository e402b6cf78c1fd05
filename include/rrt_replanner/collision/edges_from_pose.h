// Many edges that start at one pose at one time: a robot choosing where to go next (Dynamic RRT
// connecting the robot to its tree, a short first move in each direction). Every edge begins by
// turning on the spot, and the turn of a larger angle the same way is the same motion for longer,
// in space and in time: once one edge's turn meets something, every edge that turns further that
// way collides too, and is rejected without a swept check. Next to a block or a Husky most
// candidates fail in their turn, so this is most of the checks a boxed-in robot makes. Answers are
// remembered: a planner that tries the same edges again within one replan gets them for free.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"

namespace rrt_replanner {

class EdgesFromPose {
 public:
  // `checker` must outlive this.
  EdgesFromPose(const MotionChecker& checker, const Pose2& from, double t0);

  // checker.checkEdge(from, to, t0), or, for an edge whose first turn goes beyond where an earlier
  // one met something (by more than the checker's tolerances), that earlier contact.
  CheckResult check(const Pose2& to);

  const Pose2& from() const { return from_; }
  double t0() const { return t0_; }
  // Edges answered without a swept check so far (beyond a known contact, or asked before).
  long skipped() const { return skipped_; }

 private:
  struct Limit {
    double rotation{std::numeric_limits<double>::infinity()};  // rad, turning beyond meets ...
    CheckResult contact;                                       // ... this
  };

  const MotionChecker& checker_;
  Pose2 from_;
  double t0_;
  double slack_;  // rad: the checker's leaf rotation and time tolerance, as a rotation
  Limit left_;    // turning counter-clockwise
  Limit right_;   // turning clockwise
  long skipped_{0};
  std::vector<std::pair<Pose2, CheckResult>> answers_;  // few: a linear search beats hashing
};

// The short first moves a robot may try when no edge from `from` is free (turning on the spot next
// to a block, say): straight drives of `length` in `directions` directions, its heading first, then
// alternately to its right and left, and then the same of half the length.
std::vector<Pose2> shortFirstMoves(const Pose2& from, double length, int directions);

}  // namespace rrt_replanner
