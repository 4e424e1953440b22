#include "sims/acrobot/params.hpp"

#include <cmath>
#include <sstream>

#include "core/config.hpp"

namespace testbed::acrobot {

std::string_view engine_name(EngineKind e) { return e == EngineKind::ode ? "ode" : "rk4"; }

int default_ode_substeps(double integration_step_s) {
  // The relative slack absorbs rounding in step / n (0.05 / 10 must count as 0.005).
  return static_cast<int>(std::ceil(integration_step_s / kMaxAccurateOdeStep * (1.0 - 1e-9)));
}

Params Params::for_case(int case_id, EngineKind engine, double lc) {
  Params p;
  p.case_id = case_id;
  p.engine = engine;
  p.model.lc1 = p.model.lc2 = lc;
  if (case_id == 2) {
    p.decision_interval_s = 0.05;
    p.steps_per_decision = 10;
  } else {
    p.decision_interval_s = 0.2;
    p.steps_per_decision = 4;
  }
  p.ode_substeps = default_ode_substeps(p.integration_step_s());
  return p;
}

std::optional<std::string> Params::coarse_ode_warning() const {
  if (engine != EngineKind::ode || ode_step_s() <= kMaxAccurateOdeStep * (1.0 + 1e-9)) {
    return std::nullopt;
  }
  std::ostringstream s;
  s << "warning: ODE step " << ode_step_s() << " s (acrobot.ode_substeps = " << ode_substeps
    << ") is coarser than " << kMaxAccurateOdeStep
    << " s; ODE's first-order stepper is not accurate there (specs/acrobot.md section 7)";
  return s.str();
}

Params read_params(ConfigReader& config) {
  const int case_id = static_cast<int>(config.integer("acrobot.case", 1, 1, 2));
  const std::string engine = config.choice("acrobot.engine", "ode", {"ode", "rk4"});
  const double lc = config.real("acrobot.lc", 0.5, 0.01, 1.0);
  Params p = Params::for_case(case_id, engine == "rk4" ? EngineKind::rk4 : EngineKind::ode, lc);
  p.model.velocity_limits = config.boolean("acrobot.velocity_limits", true);
  p.max_decisions = static_cast<int>(config.integer("acrobot.max_decisions", 1000, 1, 1000000));
  p.ode_substeps = static_cast<int>(config.integer("acrobot.ode_substeps", p.ode_substeps, 1, 10000));
  return p;
}

}  // namespace testbed::acrobot
