// The resolution at which the replanner takes its inputs, whichever way they come: through ROS
// (tf's quaternions and compositions, ros::Time's whole nanoseconds) or straight from the
// simulator in `experiment episode`. The two ways differ in the last bits of a pose, and one
// last bit of a command becomes millimetres within a control period once the Husky's wheels slip
// (ODE's contacts amplify it); rounding both to the same grid makes the same state give the same
// decisions, so that the lockstep ROS loop and a zero-latency episode are one run. Far below
// anything a sensor resolves.
#pragma once

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

constexpr double kPoseResolution = 1e-9;  // m and rad

// x and y to the nearest kPoseResolution; yaw too, then wrapped to [-pi, pi).
Pose2 atInputResolution(const Pose2& pose);

// Seconds as a ros::Duration holds and converts them: whole nanoseconds, then sec + 1e-9 nsec.
double atStampResolution(double seconds);

}  // namespace rrt_replanner
