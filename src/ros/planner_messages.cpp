#include "planner_messages.h"

namespace rrt_replanner {
namespace {

geometry_msgs::Point point(const double x, const double y, const double z = 0.0) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

visualization_msgs::Marker marker(const std::string& ns, const int id, const int type,
                                  const ros::Time& stamp, const std::string& frame) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0;
  return m;
}

}  // namespace

LaserScanData toScanData(const sensor_msgs::LaserScan& scan, const Pose2& sensor) {
  LaserScanData data;
  data.ranges = scan.ranges;
  data.angle_min = scan.angle_min;
  data.angle_increment = scan.angle_increment;
  data.range_min = scan.range_min;
  data.range_max = scan.range_max;
  data.sensor = sensor;
  data.time = scan.header.stamp.toSec();
  return data;
}

nav_msgs::Path toPathMsg(const std::vector<Pose2>& path, const ros::Time& stamp,
                         const std::string& frame) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  for (const Pose2& pose : path) {
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    p.pose = toPoseMsg(pose);
    msg.poses.push_back(p);
  }
  return msg;
}

visualization_msgs::Marker treeMarker(const Tree* tree, const ros::Time& stamp,
                                      const std::string& frame) {
  visualization_msgs::Marker m =
      marker("tree", 0, visualization_msgs::Marker::LINE_LIST, stamp, frame);
  m.scale.x = 0.02;
  m.color.r = 0.3;
  m.color.g = 0.6;
  m.color.b = 1.0;
  m.color.a = 0.6;
  if (tree == nullptr) return m;
  for (int i = 0; i < tree->size(); ++i) {
    const TreeNode& node = tree->node(i);
    if (node.parent < 0) continue;
    const Pose2& parent = tree->node(node.parent).pose;
    m.points.push_back(point(parent.x, parent.y, 0.05));
    m.points.push_back(point(node.pose.x, node.pose.y, 0.05));
  }
  return m;
}

visualization_msgs::MarkerArray obstacleMarkers(const std::vector<MovingObstacleModel>& predictions,
                                                const double now, const double horizon,
                                                const ros::Time& stamp, const std::string& frame) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (const MovingObstacleModel& model : predictions) {
    const Pose2 at = model.trajectory->pose(now);
    const Pose2 later = model.trajectory->pose(now + horizon);

    visualization_msgs::Marker box =
        marker("tracked", id, visualization_msgs::Marker::CUBE, stamp, frame);
    box.pose = toPoseMsg(at, 0.25);
    box.scale.x = model.footprint.length();
    box.scale.y = model.footprint.width();
    box.scale.z = 0.5;
    box.color.r = 1.0;
    box.color.g = 0.5;
    box.color.a = 0.35;
    array.markers.push_back(box);

    visualization_msgs::Marker sweep =
        marker("prediction", id, visualization_msgs::Marker::LINE_STRIP, stamp, frame);
    sweep.scale.x = 0.06;
    sweep.color.r = 1.0;
    sweep.color.g = 0.3;
    sweep.points = {point(at.x, at.y, 0.3), point(later.x, later.y, 0.3)};
    array.markers.push_back(sweep);

    visualization_msgs::Marker label =
        marker("label", id, visualization_msgs::Marker::TEXT_VIEW_FACING, stamp, frame);
    label.pose.position = point(at.x, at.y, 0.9);
    label.scale.z = 0.4;
    label.color.r = label.color.g = label.color.b = 1.0;
    label.text = model.name;
    array.markers.push_back(label);
    ++id;
  }
  return array;
}

}  // namespace rrt_replanner
