// What an ODE geom belongs to, kept in the geom's user data: the contact model filters pairs and
// counts the robots' collisions by it, the laser leaves the robot that carries it out of its scan.
#pragma once

#include <ode/ode.h>

#include <deque>
#include <string>
#include <utility>

namespace rrt_replanner {

constexpr int kStaticWorld = -1;  // owner of the ground, the walls and the blocks
constexpr int kRobot = 0;  // owner of the first driven robot's geoms; the other robots, then the
                           // moving obstacles follow

struct GeomTag {
  int owner{kStaticWorld};  // vehicle index
  std::string name;         // as in the world file: what a collision event names
  bool ground{false};
  bool wheel{false};
};

// The tag of `geom`, or nullptr for a geom without one.
inline const GeomTag* tagOf(dGeomID geom) {
  return static_cast<const GeomTag*>(dGeomGetData(geom));
}

inline void setTag(dGeomID geom, const GeomTag* tag) {
  dGeomSetData(geom, const_cast<GeomTag*>(tag));  // ODE's user data is not const; never written
}

// Tags at stable addresses, for as long as the geoms that point at them live.
class GeomTags {
 public:
  const GeomTag* add(GeomTag tag) {
    tags_.push_back(std::move(tag));
    return &tags_.back();
  }

 private:
  std::deque<GeomTag> tags_;  // a deque never moves what it holds when it grows
};

}  // namespace rrt_replanner
