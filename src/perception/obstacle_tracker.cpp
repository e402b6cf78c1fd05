#include "rrt_replanner/perception/obstacle_tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "rrt_replanner/world/constant_velocity_trajectory.h"

namespace rrt_replanner {
namespace {

double distanceToBox(const OrientedBox& box, const Point2& p) {
  return Box2::centered(box.size_x, box.size_y).distanceTo(inFrame(box.center, p));
}

// A track's covariance when only its position is known, with variance r.
Eigen::Matrix4d newTrackCovariance(const double r) {
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  covariance(0, 0) = covariance(1, 1) = r;
  covariance(2, 2) = covariance(3, 3) = 1.0;  // speed unknown: about 1 m/s
  return covariance;
}

// A cluster of the scan's dynamic points, seen as an obstacle.
struct Detection {
  Point2 centre;  // where the obstacle's centre is estimated to be
  bool partial;   // cut by the edge of the laser's field of view
};

// The variance of a detection's centre: a cluster cut by the field of view's edge is part of an
// obstacle, its centroid less precise.
double measurementVariance(const TrackerParams& params, const bool partial) {
  const double noise = partial ? params.partial_noise : params.measurement_noise;
  return noise * noise;
}

// Clusters: consecutive points closer than cluster_distance (a scan is ordered by angle), each of
// at least min_points a detection. `rays`: the ray of each point, of `ray_count`.
std::vector<Detection> detect(const std::vector<Point2>& points, const std::vector<size_t>& rays,
                              const size_t ray_count, const Pose2& sensor,
                              const TrackerParams& params) {
  struct Cluster {
    Point2 sum{0, 0};
    int count{0};
    bool partial{false};  // cut by the edge of the laser's field of view
  };
  std::vector<Cluster> clusters;
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    if (i == 0 || norm(p.x - points[i - 1].x, p.y - points[i - 1].y) > params.cluster_distance) {
      clusters.emplace_back();
    }
    clusters.back().sum.x += p.x;
    clusters.back().sum.y += p.y;
    ++clusters.back().count;
    if (rays[i] == 0 || rays[i] + 1 == ray_count) clusters.back().partial = true;
  }
  std::vector<Detection> detections;
  for (const Cluster& cluster : clusters) {
    if (cluster.count < params.min_points) continue;
    Point2 centroid{cluster.sum.x / cluster.count, cluster.sum.y / cluster.count};
    // The laser sees the near face: the centre lies about half a size farther away.
    const double dx = centroid.x - sensor.x, dy = centroid.y - sensor.y;
    const double d = norm(dx, dy);
    if (d > 1e-6) {
      const double shift = 0.35 * params.obstacle_size;
      centroid = Point2{centroid.x + shift * dx / d, centroid.y + shift * dy / d};
    }
    detections.push_back(Detection{centroid, cluster.partial});
  }
  return detections;
}

// Every track `dt` later: constant velocity, white acceleration noise.
void predict(std::vector<TrackedObstacle>& tracks, const double dt, const double accel_noise) {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = accel_noise * accel_noise;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  const double dt2 = dt * dt, dt3 = dt2 * dt / 2.0, dt4 = dt2 * dt2 / 4.0;
  Q(0, 0) = Q(1, 1) = dt4 * q;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = dt3 * q;
  Q(2, 2) = Q(3, 3) = dt2 * q;
  for (TrackedObstacle& track : tracks) {
    Eigen::Vector4d x(track.position.x, track.position.y, track.velocity.x, track.velocity.y);
    x = F * x;
    track.covariance = F * track.covariance * F.transpose() + Q;
    track.position = Point2{x(0), x(1)};
    track.velocity = Point2{x(2), x(3)};
  }
}

// (track, detection) pairs, greedily: the closest within the gate first, each track and each
// detection in one pair at most.
std::vector<std::pair<size_t, size_t>> associate(const std::vector<TrackedObstacle>& tracks,
                                                 const std::vector<Detection>& detections,
                                                 const double gate) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t t = 0; t < tracks.size(); ++t) {
    for (size_t k = 0; k < detections.size(); ++k) {
      const Point2& centre = detections[k].centre;
      const double d = norm(centre.x - tracks[t].position.x, centre.y - tracks[t].position.y);
      if (d <= gate) pairs.emplace_back(d, t, k);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_used(tracks.size(), false), detection_used(detections.size(), false);
  std::vector<std::pair<size_t, size_t>> matches;
  for (const auto& [d, t, k] : pairs) {
    if (track_used[t] || detection_used[k]) continue;
    track_used[t] = detection_used[k] = true;
    matches.emplace_back(t, k);
  }
  return matches;
}

// Kalman update of `track` with the position `seen`. A partial detection's centroid slides along
// the obstacle as the robot turns, a velocity that is not there. It still says that something is
// there, less precisely: it corrects the position (with more noise), not the velocity.
void correct(TrackedObstacle& track, const Detection& seen, const double r) {
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix2d S = H * track.covariance * H.transpose() + r * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 4, 2> K = track.covariance * H.transpose() * S.inverse();
  if (seen.partial) K.bottomRows<2>().setZero();
  Eigen::Vector4d x(track.position.x, track.position.y, track.velocity.x, track.velocity.y);
  x += K * (Eigen::Vector2d(seen.centre.x, seen.centre.y) - H * x);
  // Joseph form: right for any gain, the optimal one or the position-only one.
  const Eigen::Matrix4d I_KH = Eigen::Matrix4d::Identity() - K * H;
  track.covariance = I_KH * track.covariance * I_KH.transpose() + r * K * K.transpose();
  track.position = Point2{x(0), x(1)};
  track.velocity = Point2{x(2), x(3)};
}

// `track` seen again at `time`, as `seen`.
void observe(TrackedObstacle& track, const Detection& seen, const double time,
             const TrackerParams& params) {
  track.last_seen = time;
  ++track.hits;
  if (!seen.partial && !track.seen_whole) {
    // The first whole view of a track that began at the edge of the field of view: where it
    // is, from now on; its velocity is still unknown.
    track.seen_whole = true;
    track.position = seen.centre;
    track.velocity = Point2{0.0, 0.0};
    track.covariance = newTrackCovariance(measurementVariance(params, false));
    return;
  }
  correct(track, seen, measurementVariance(params, seen.partial));
}

// A track for a detection no track explains.
TrackedObstacle newTrack(const int id, const Detection& seen, const double time,
                         const TrackerParams& params) {
  TrackedObstacle track;
  track.id = id;
  track.position = seen.centre;
  track.covariance = newTrackCovariance(measurementVariance(params, seen.partial));
  track.last_seen = time;
  track.hits = 1;
  track.seen_whole = !seen.partial;
  return track;
}

}  // namespace

ObstacleTracker::ObstacleTracker(const World& world, const TrackerParams& params)
    : static_boxes_(world.walls()), params_(params) {
  static_boxes_.insert(static_boxes_.end(), world.blocks.begin(), world.blocks.end());
}

bool ObstacleTracker::isStatic(const Point2& p) const {
  for (const OrientedBox& box : static_boxes_) {
    if (distanceToBox(box, p) <= params_.static_tolerance) return true;
  }
  return false;
}

std::vector<size_t> ObstacleTracker::findDynamicPoints(const LaserScanData& scan) {
  dynamic_points_.clear();
  std::vector<size_t> rays;
  const Rotation2 sensor_yaw(scan.sensor.yaw);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + i * scan.angle_increment;
    const Point2 ray = sensor_yaw.rotate(Point2{std::cos(a), std::sin(a)});  // unit, in the map
    const Point2 p{scan.sensor.x + r * ray.x, scan.sensor.y + r * ray.y};
    if (isStatic(p)) continue;
    dynamic_points_.push_back(p);
    rays.push_back(i);
  }
  return rays;
}

// The scan's dynamic points, clustered into detections; the tracks predicted to the scan's time;
// each detection then corrects the track it is associated with or starts one; tracks unseen for
// max_age go.
void ObstacleTracker::update(const LaserScanData& scan) {
  const std::vector<size_t> rays = findDynamicPoints(scan);
  const std::vector<Detection> detections =
      detect(dynamic_points_, rays, scan.ranges.size(), scan.sensor, params_);
  predict(tracks_, tracks_.empty() ? 0.0 : std::max(0.0, scan.time - last_time_),
          params_.accel_noise);
  last_time_ = scan.time;
  std::vector<bool> explained(detections.size(), false);
  for (const auto& [t, k] : associate(tracks_, detections, params_.gate)) {
    explained[k] = true;
    observe(tracks_[t], detections[k], scan.time, params_);
  }
  for (size_t k = 0; k < detections.size(); ++k) {
    if (!explained[k]) tracks_.push_back(newTrack(next_id_++, detections[k], scan.time, params_));
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const TrackedObstacle& t) {
                                 return scan.time - t.last_seen > params_.max_age;
                               }),
                tracks_.end());
}

std::vector<MovingObstacleModel> ObstacleTracker::predictions(const bool grown) const {
  std::vector<MovingObstacleModel> models;
  for (const TrackedObstacle& track : tracks_) {
    // A square as large as the obstacle's longest side, grown by two standard deviations of
    // the position, and by how far the obstacle could stray from constant velocity within
    // `manoeuvre_time` (turning back at the end of a path, say): it covers the obstacle whatever
    // its heading.
    const double sigma = std::sqrt(std::max(track.covariance(0, 0), track.covariance(1, 1)));
    const double speed = norm(track.velocity.x, track.velocity.y);
    // Not grown: a square that holds the obstacle whatever its heading, grown by 2 sigma only.
    const double side =
        grown ? params_.obstacle_size + 4.0 * sigma + 2.0 * speed * params_.manoeuvre_time
              : std::sqrt(2.0) * params_.obstacle_size + 2.0 * sigma;
    Footprint footprint = Footprint::centered(side, side);
    if (grown) footprint.min_x -= speed * params_.reversal_time;  // x: along the velocity
    models.push_back(MovingObstacleModel{
        "track_" + std::to_string(track.id), footprint,
        // Every estimate refers to the time of the last scan (unseen tracks were predicted).
        std::make_shared<const ConstantVelocityTrajectory>(track.position, track.velocity,
                                                           last_time_)});
  }
  return models;
}

}  // namespace rrt_replanner
