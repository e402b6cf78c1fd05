// How touching bodies push each other in the simulation, and which of those contacts are the
// robots' collisions.
//
// Chosen so that a skid-steer Husky drives straight and turns in place as the real one does: tyre
// to floor is Coulomb friction, mu = 1.0, scaled by the normal force (dContactApprox1). ODE's
// friction is a box, two directions limited separately; a box aligned with the wheel (rolling,
// lateral) makes skid steering bang-bang: below a lateral/rolling ratio of about 1.1 the wheels
// barely skid (the robot turns 1.55 times too fast through the 1.875 effective track), above it
// the robot cannot turn at all. Aligning the box with the direction each contact slides turns it
// into the cone for sliding contacts; then a turn in place settles where the friction torques
// balance, and the 1.875 multiplier gives the commanded rate within 1-6 % at 240 and 1000 Hz, as
// an analysis with point contacts predicts (4 %). Softness (CFM 1e-5, ERP 0.5) keeps QuickStep
// well conditioned with strong motors. Chassis against walls, blocks and other robots: mu = 0.5.
#pragma once

#include <ode/ode.h>

#include <map>
#include <string>
#include <vector>

#include "rrt_replanner/sim/geom_tag.h"
#include "rrt_replanner/sim/ode_handles.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

struct CollisionEvent {
  double time{0.0};
  std::string obstacle;
  Point2 position;
};

// One robot's collisions: an event each time it starts to touch something (anything but the
// ground) that it did not touch in the step before. Plain bookkeeping: no ODE here.
class CollisionLog {
 public:
  // The robot touches `obstacle` at `where` in this step (the first contact point counts).
  void touch(const std::string& obstacle, const Point2& where);
  // The step is over at sim time `time`: what is touched now and was not before is an event.
  void endStep(double time);
  std::vector<CollisionEvent> takeEvents();  // the events since the last call
  void reset();                              // nothing touched, no events

 private:
  std::map<std::string, Point2> touching_;  // in this step, and where
  std::map<std::string, Point2> touched_;   // in the step before
  std::vector<CollisionEvent> events_;
};

class ContactModel {
 public:
  static constexpr int kMaxContacts = 8;         // per pair of geoms
  static constexpr double kSoftCfm = 1e-5;       // contact softness (see the file comment)
  static constexpr double kSoftErp = 0.5;        // share of the penetration corrected per step
  static constexpr double kChassisMu = 0.5;      // chassis on walls, blocks, other vehicles
  static constexpr double kSurfaceLayer = 1e-4;  // m a contact may sink in: no jitter at rest

  // Contact joints go into `world`; `wheel_mu` is the tyres' friction on the floor. The geoms of
  // owners 0 .. robots - 1 (geom_tag.h) are the driven robots', each with its CollisionLog.
  ContactModel(dWorldID world, double wheel_mu, int robots);

  // This step's contacts of the `dynamic` space's geoms with each other, the `ground` and the
  // `fixed` world (tags from geom_tag.h): joints that hold until endStep().
  void collide(dSpaceID dynamic, dSpaceID ground, dSpaceID fixed);
  // After the world stepped to sim time `time`: drops the contact joints, logs new collisions.
  void endStep(double time);
  CollisionLog& collisions(int robot) { return collisions_.at(robot); }
  void resetCollisions();

 private:
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void contact(dGeomID a, dGeomID b);
  void setSurface(dContact& contact, dBodyID wheel_on_ground) const;
  // `robot_side` touches `other` at `where`: a collision when `robot_side` is a robot's and `other`
  // is not the ground.
  void logTouch(const GeomTag& robot_side, const GeomTag& other, const Point2& where);

  dWorldID world_;
  double wheel_mu_;
  OdeJointGroup joints_;
  std::vector<CollisionLog> collisions_;  // one per robot
};

}  // namespace rrt_replanner
