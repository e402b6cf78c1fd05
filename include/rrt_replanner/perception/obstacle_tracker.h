// Perception of moving obstacles from laser scans: points the static world (walls, blocks) does
// not explain are clustered, clusters are associated with tracks (nearest within a gate), and each
// track runs a constant-velocity Kalman filter on (x, y, vx, vy). Tracks unseen for max_age are
// dropped. Predictions are constant-velocity trajectories for the motion checker, with a square
// footprint that covers the obstacle whatever its heading, grown with the position uncertainty.
//
// The laser sees the face of an obstacle turned to it: a cluster's centroid is moved away from
// the sensor by half the expected obstacle depth to estimate the centre.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct TrackerParams {
  double static_tolerance{0.15};  // m: points this close to a wall or block are static
  double cluster_distance{0.5};   // m: neighbouring points closer than this join a cluster
  int min_points{3};              // smaller clusters are noise
  double gate{1.5};               // m: farthest association of a cluster with a track
  double accel_noise{1.0};        // m/s^2: process noise of the constant-velocity model
  double measurement_noise{0.1};  // m: cluster centre noise
  double partial_noise{0.5};      // m: ... of a cluster cut by the laser's field of view
  double max_age{1.0};            // s: tracks unseen longer are dropped
  double obstacle_size{1.0};      // m: expected obstacle extent (a Husky is 0.99 x 0.69 m)
  double manoeuvre_time{0.5};     // s: predictions grow by speed times this on every side
  // s: grown predictions also reach back along the velocity by speed times this: where an
  // obstacle that turns back (at the end of a patrol) is before the filter has seen it turn, and
  // long enough for a robot to cross its lane behind it at 1 m/s (2 s was not, on report.yaml).
  // 0: off.
  double reversal_time{3.0};
};

struct LaserScanData {
  std::vector<float> ranges;
  double angle_min{0.0};
  double angle_increment{0.0};
  double range_min{0.0};
  double range_max{30.0};
  Pose2 sensor;  // the laser's pose in the map frame at the scan's time
  double time{0.0};
};

struct TrackedObstacle {
  int id{0};
  Point2 position;
  Point2 velocity;
  Eigen::Matrix4d covariance{Eigen::Matrix4d::Identity()};
  double last_seen{0.0};
  int hits{0};
  bool seen_whole{false};  // false: so far only cut by the edge of the field of view
};

class ObstacleTracker {
 public:
  ObstacleTracker(const World& world, const TrackerParams& params);

  void update(const LaserScanData& scan);
  const std::vector<TrackedObstacle>& tracks() const { return tracks_; }

  // Points of the last scan not explained by the static world (map frame), for markers.
  const std::vector<Point2>& dynamicPoints() const { return dynamic_points_; }

  // Constant-velocity predictions from the latest estimates, for the motion checker; `grown`:
  // footprints grown by the estimates' uncertainty and the obstacles' freedom to manoeuvre, else
  // tight: the expected obstacle at any heading, grown by two standard deviations only.
  std::vector<MovingObstacleModel> predictions(bool grown = true) const;

 private:
  bool isStatic(const Point2& p) const;
  // Fills dynamic_points_ with the scan's points the static world does not explain (map frame,
  // in scan order); returns the ray of each.
  std::vector<size_t> findDynamicPoints(const LaserScanData& scan);

  std::vector<OrientedBox> static_boxes_;
  TrackerParams params_;
  std::vector<TrackedObstacle> tracks_;
  std::vector<Point2> dynamic_points_;
  int next_id_{1};
  double last_time_{0.0};
};

}  // namespace rrt_replanner
