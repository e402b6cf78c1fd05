// Conversions between the cores' planar poses and geometry_msgs (REP 103: yaw about z). The
// geometry itself (composition, inverses, rotations) is the cores' world/geometry.h; ROS code
// only converts at its edges.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// The rotation by `yaw` about z.
geometry_msgs::Quaternion yawQuaternion(double yaw);
// The yaw of a rotation (its rotation about z, for a planar one).
double yawOf(const geometry_msgs::Quaternion& q);

// The planar part of a 3D pose or transform.
Pose2 toPose2(const geometry_msgs::Pose& pose);
Pose2 toPose2(const geometry_msgs::Transform& transform);

// The planar pose at height z.
geometry_msgs::Pose toPoseMsg(const Pose2& pose, double z = 0.0);
geometry_msgs::Transform toTransformMsg(const Pose2& pose);

}  // namespace rrt_replanner
