#include "robot_frames.h"

#include <stdexcept>

#include "node_params.h"

namespace rrt_replanner {
namespace {

// ~name, which must be a frame name tf2 takes.
std::string frameParam(const ros::NodeHandle& pnh, const std::string& name,
                       const std::string& fallback) {
  const std::string frame = param(pnh, name, fallback);
  if (frame.empty() || frame.front() == '/') {
    throw std::invalid_argument("~" + name + " must be a tf frame name, not empty and not " +
                                "starting with '/' (got '" + frame + "')");
  }
  return frame;
}

}  // namespace

RobotFrames readRobotFrames(const ros::NodeHandle& pnh, const std::string& laser_link) {
  RobotFrames frames;
  const std::string prefix = param(pnh, "frame_prefix", std::string());
  if (!prefix.empty() && prefix.front() == '/') {
    throw std::invalid_argument("~frame_prefix must not start with '/' (got '" + prefix + "')");
  }
  frames.global = frameParam(pnh, "global_frame", frames.global);
  frames.odom = prefix + frameParam(pnh, "odom_frame", frames.odom);
  frames.base = prefix + frameParam(pnh, "robot_base_frame", frames.base);
  frames.laser = prefix + laser_link;
  if (frames.odom == frames.global || frames.base == frames.global) {
    throw std::invalid_argument("~odom_frame and ~robot_base_frame must differ from ~global_frame");
  }
  return frames;
}

RobotFrames inNamespace(RobotFrames frames, const std::string& ns) {
  if (ns.empty()) return frames;
  const std::string prefix = ns + "/";
  frames.odom = prefix + frames.odom;
  frames.base = prefix + frames.base;
  frames.laser = prefix + frames.laser;
  return frames;
}

}  // namespace rrt_replanner
