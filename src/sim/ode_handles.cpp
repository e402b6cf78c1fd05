#include "rrt_replanner/sim/ode_handles.h"

#include <stdexcept>

namespace rrt_replanner {

OdeLibrary::OdeLibrary() {
  if (dInitODE2(0) == 0) throw std::runtime_error("ODE failed to initialise");
  dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeLibrary::~OdeLibrary() { dCloseODE(); }

}  // namespace rrt_replanner
