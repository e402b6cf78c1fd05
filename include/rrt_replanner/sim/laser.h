// The robot's planar laser: one ODE ray geom per beam, in a space of its own that no contact ever
// tests, cast against the geoms of the world's spaces except those of the vehicle carrying it.
// All rays at one instant (time_increment 0): at 0.5 m/s a real 20 Hz scan spans 2.5 cm of travel.
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "rrt_replanner/sim/ode_handles.h"

namespace rrt_replanner {

struct LaserParams {
  int rays{720};
  double fov{1.5 * M_PI};  // 270 degrees, centred on the laser's x axis
  double range_min{0.05};  // m
  double range_max{30.0};  // m
  double rate{20.0};       // Hz (the node's and the episode's scan period)

  double angleMin() const { return -0.5 * fov; }
  double angleIncrement() const { return rays > 1 ? fov / (rays - 1) : 0.0; }
  // A range that says "nothing seen": beyond range_max, as sensor_msgs/LaserScan asks.
  float noReturn() const { return static_cast<float>(range_max + 1.0); }
  void validate() const;  // throws std::invalid_argument naming the parameter
};

class Laser {
 public:
  // Sees the geoms of `spaces` but those tagged with owner `mount` (the vehicle carrying it).
  // Throws std::invalid_argument for bad parameters.
  Laser(const LaserParams& params, std::vector<dSpaceID> spaces, int mount);

  // One scan from `pose`, the laser's frame in the world: ranges in rays' order, noReturn() when
  // nothing is hit within range_max or the hit is closer than range_min.
  const std::vector<float>& scan(const Eigen::Isometry3d& pose);
  const LaserParams& params() const { return params_; }

 private:
  struct Target {
    dGeomID geom;
    dReal box[6];  // min x, max x, min y, max y, min z, max z
  };

  void aim(const Eigen::Isometry3d& pose);
  void collectTargets();
  float cast(dGeomID ray, float best) const;

  LaserParams params_;
  std::vector<dSpaceID> spaces_;
  int mount_;
  OdeSpace ray_space_;
  std::vector<dGeomID> rays_;
  std::vector<Target> targets_;  // scratch: the geoms of this scan and their bounding boxes
  std::vector<float> ranges_;
};

}  // namespace rrt_replanner
