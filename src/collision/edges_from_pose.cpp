#include "rrt_replanner/collision/edges_from_pose.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {

EdgesFromPose::EdgesFromPose(const MotionChecker& checker, const Pose2& from, const double t0)
    : checker_(checker),
      from_(from),
      t0_(t0),
      slack_(checker.params().max_leaf_rotation +
             checker.params().time_tolerance * checker.params().timing.angular_speed) {}

CheckResult EdgesFromPose::check(const Pose2& to) {
  if (!isFinite(from_) || !isFinite(to) || !std::isfinite(t0_)) {
    return checker_.checkEdge(from_, to, t0_);  // the checker's own answer to bad input
  }
  for (const auto& [asked, answer] : answers_) {
    if (asked.x == to.x && asked.y == to.y && asked.yaw == to.yaw) {
      ++skipped_;
      return answer;
    }
  }
  const EdgeMotion motion(from_, to, t0_, checker_.params().timing);
  const MotionPhase& first = motion.phase(0);
  const double turn = first.rotation();  // 0 unless the edge starts with a turn on the spot
  const bool turns = turn != 0.0 && first.begin.x == first.end.x && first.begin.y == first.end.y;
  Limit& limit = turn > 0.0 ? left_ : right_;
  if (turns && std::abs(turn) > limit.rotation + slack_) {
    ++skipped_;
    return limit.contact;
  }
  const CheckResult result = checker_.checkMotion(motion);
  if (turns && result.collides && result.time_of_contact <= first.t_end) {
    // The turn itself met something: at the angle reached by then.
    const double reached = (result.time_of_contact - t0_) * checker_.params().timing.angular_speed;
    if (reached < limit.rotation) limit = Limit{std::max(0.0, reached), result};
  }
  answers_.emplace_back(to, result);
  return result;
}

std::vector<Pose2> shortFirstMoves(const Pose2& from, const double length, const int directions) {
  std::vector<Pose2> moves;
  for (const double fraction : {1.0, 0.5}) {
    for (int k = 0; k < directions; ++k) {
      const int side = (k + 1) / 2 * (k % 2 == 0 ? 1 : -1);  // 0, -1, 1, -2, 2, ...
      const double yaw = wrapAngle(from.yaw + side * 2.0 * M_PI / directions);
      moves.push_back(ahead(Pose2{from.x, from.y, yaw}, fraction * length));
    }
  }
  return moves;
}

}  // namespace rrt_replanner
