#pragma once
// An ODE world as every ODE task sets it up: ODE initialised once per process, gravity
// along -z, auto-disable off (a body at rest must not freeze), and a threading
// implementation of the world's own (the process-wide default one is shared by every
// world, and two worlds stepping in two threads trip its single-threaded sync: ODE
// INTERNAL ERROR in WaitWakeup). Destroying it destroys its bodies and joints.
// Internal to the tasks' ODE models (nothing else includes ODE headers).
#include <ode/ode.h>

static_assert(sizeof(dReal) == 8, "the tasks need ODE built in double precision");

namespace testbed {

class OdeWorld {
 public:
  explicit OdeWorld(double g);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;
  dWorldID id() const { return world_; }

 private:
  dWorldID world_;
  dThreadingImplementationID threading_;
};

}  // namespace testbed
