// The planning footprint of a robot, computed from the collision geometry of its URDF.
#pragma once

#include <string>

#include "rrt_replanner/world/footprint.h"

namespace rrt_replanner {

struct UrdfRobot;

// Parses `urdf_file` with urdfdom, places every link at zero joint positions, and bounds the
// collision elements (boxes, cylinders, spheres) projected on the ground, in the frame of
// `base_link`. Throws std::runtime_error with a one-line reason for a missing or unparsable file,
// a missing base_link, mesh collision geometry (not supported: its bounds would be a guess), no
// collision geometry at all, or geometry too large to bound or without extent on the ground.
Footprint footprintFromUrdf(const std::string& urdf_file);

// The same from a robot already read (e.g. with parseUrdfRobot); throws std::runtime_error for the
// geometry problems above.
Footprint footprintOf(const UrdfRobot& robot);

}  // namespace rrt_replanner
