#include "sims/acrobot/engine.hpp"

#include "sims/acrobot/ode_engine.hpp"
#include "sims/acrobot/rk4_engine.hpp"

namespace testbed::acrobot {

std::unique_ptr<Engine> make_engine(const Params& params) {
  if (params.engine == EngineKind::rk4) return std::make_unique<Rk4Engine>(params);
  return std::make_unique<OdeEngine>(params);
}

}  // namespace testbed::acrobot
