#include "pose_messages.h"

#include <tf2/utils.h>

#include <cmath>

namespace rrt_replanner {

geometry_msgs::Quaternion yawQuaternion(const double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

double yawOf(const geometry_msgs::Quaternion& q) { return tf2::getYaw(q); }

Pose2 toPose2(const geometry_msgs::Pose& pose) {
  return Pose2{pose.position.x, pose.position.y, yawOf(pose.orientation)};
}

Pose2 toPose2(const geometry_msgs::Transform& transform) {
  return Pose2{transform.translation.x, transform.translation.y, yawOf(transform.rotation)};
}

geometry_msgs::Pose toPoseMsg(const Pose2& pose, const double z) {
  geometry_msgs::Pose msg;
  msg.position.x = pose.x;
  msg.position.y = pose.y;
  msg.position.z = z;
  msg.orientation = yawQuaternion(pose.yaw);
  return msg;
}

geometry_msgs::Transform toTransformMsg(const Pose2& pose) {
  geometry_msgs::Transform msg;
  msg.translation.x = pose.x;
  msg.translation.y = pose.y;
  msg.rotation = yawQuaternion(pose.yaw);
  return msg;
}

}  // namespace rrt_replanner
