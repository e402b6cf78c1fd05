// RAII for ODE's C handles (after MuJoCo's and odecpp.h's habit): a unique_ptr with a deleter per
// handle type. Declare them in the order they are created; C++ destroys members in reverse, which
// is the order ODE needs (contacts, spaces with their geoms, the world with its bodies and
// joints, and the library last).
#pragma once

#include <ode/ode.h>

#include <memory>

namespace rrt_replanner {

// dInitODE2 / dCloseODE. ODE counts initialisations, so several simulations may live at once.
class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

struct OdeWorldDeleter {
  void operator()(dxWorld* world) const { dWorldDestroy(world); }
};
struct OdeSpaceDeleter {
  void operator()(dxSpace* space) const { dSpaceDestroy(space); }
};
struct OdeJointGroupDeleter {
  void operator()(dxJointGroup* group) const { dJointGroupDestroy(group); }
};

using OdeWorld = std::unique_ptr<dxWorld, OdeWorldDeleter>;
using OdeSpace = std::unique_ptr<dxSpace, OdeSpaceDeleter>;  // destroys its geoms (cleanup on)
using OdeJointGroup = std::unique_ptr<dxJointGroup, OdeJointGroupDeleter>;

}  // namespace rrt_replanner
