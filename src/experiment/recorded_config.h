// planner_node's /planner/config as a recording has it, of this version or an older one. The
// message only ever grows at its end, so an older one is the current one without its last fields:
// those read as empty or zero (an older config names no robot: the replay then drives the one
// planner_node would have, see replay_command.cpp).
#pragma once

#include <rosbag/message_instance.h>
#include <rrt_replanner/PlannerConfig.h>

namespace rrt_replanner::experiment {

// Throws UsageError for a message that is no PlannerConfig of any version.
rrt_replanner::PlannerConfig recordedConfig(const rosbag::MessageInstance& m);

}  // namespace rrt_replanner::experiment
