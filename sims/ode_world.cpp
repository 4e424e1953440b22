#include "sims/ode_world.hpp"

#include <cstdlib>
#include <mutex>

namespace testbed {

namespace {

// dInitODE2 must run before the first world step (platform.md section 2): once per
// process, thread-safely, closing ODE at exit.
void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    std::atexit([] { dCloseODE(); });
  });
}

}  // namespace

OdeWorld::OdeWorld(double g) {
  ensure_ode_initialised();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0, 0, -g);
  dWorldSetAutoDisableFlag(world_, 0);
}

OdeWorld::~OdeWorld() {
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

}  // namespace testbed
