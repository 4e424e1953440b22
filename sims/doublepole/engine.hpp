#pragma once
// Where the double pole's physics runs: the RK4 reference of Wieland's equations or ODE's
// rigid bodies. Both take the same pushes and report the same state variables.
#include <memory>

#include "sims/doublepole/params.hpp"
#include "sims/doublepole/state.hpp"

namespace testbed::doublepole {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual void set(const State& s) = 0;
  virtual State state() const = 0;
  // Advances one integration step of h seconds with the push held constant.
  virtual void step(double force, double h) = 0;
};

std::unique_ptr<Engine> make_engine(const Params& p);

}  // namespace testbed::doublepole
