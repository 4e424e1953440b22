#include "sims/doublepole/params.hpp"

#include "core/config.hpp"

namespace testbed::doublepole {

std::string_view engine_name(EngineKind e) { return e == EngineKind::rk4 ? "rk4" : "ode"; }

Params read_params(ConfigReader& c) {
  Params p;
  p.velocities = c.boolean("doublepole.velocities", p.velocities);
  p.engine = c.choice("doublepole.engine", "rk4", {"rk4", "ode"}) == "rk4" ? EngineKind::rk4
                                                                           : EngineKind::ode;
  p.force_levels = static_cast<int>(c.integer("doublepole.force_levels", p.force_levels, 2, 101));
  // Without velocities an evaluation lasts 1 000 decisions (Gruau et al. 1996).
  p.max_decisions = static_cast<int>(
      c.integer("doublepole.max_decisions", p.velocities ? 100000 : 1000, 1, 100000000));
  p.ode_substeps = static_cast<int>(c.integer("doublepole.ode_substeps", p.ode_substeps, 1, 1000));
  p.model.cart_friction = c.real("doublepole.cart_friction", p.model.cart_friction, 0.0, 10.0);
  return p;
}

}  // namespace testbed::doublepole
