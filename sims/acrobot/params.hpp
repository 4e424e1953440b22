#pragma once
// Parameters of the acrobot "height" task (specs/acrobot.md). The robot is Sutton &
// Barto's "book" acrobot; the two update cases of the seed protocol fix the decision
// interval and integration step.
#include <optional>
#include <string>
#include <string_view>

#include "core/math.hpp"

namespace testbed {
class ConfigReader;
}

namespace testbed::acrobot {

// Physical constants [SB §11.3, GYM]; lc1 = lc2 = lc is the only one a config may change
// (spec §2: lc = 1.0 is seed 001 Table I's variant).
struct Model {
  double m1 = 1.0, m2 = 1.0;    // kg
  double l1 = 1.0, l2 = 1.0;    // m
  double lc1 = 0.5, lc2 = 0.5;  // m, pivot to centre of mass
  double i1 = 1.0, i2 = 1.0;    // kg m^2, about each link's centre of mass
  double g = 9.8;               // m/s^2
  // Saturation of the joint rates after every integration step, in both engines.
  bool velocity_limits = true;
  double max_dtheta1 = 4.0 * kPi;
  double max_dtheta2 = 9.0 * kPi;
};

enum class EngineKind { ode, rk4 };
std::string_view engine_name(EngineKind e);

// The ODE step the spec validates (§6: h_ode <= 0.005 s); coarser steps are allowed with
// a warning so tests can show what goes wrong.
inline constexpr double kMaxAccurateOdeStep = 0.005;

struct Params {
  Model model;
  EngineKind engine = EngineKind::ode;
  int case_id = 1;                   // 1, 2, or 0 for a timing set by hand
  double decision_interval_s = 0.2;  // Case 1: 5 Hz
  int steps_per_decision = 4;        // Case 1: 4 x 0.05 s
  int ode_substeps = 10;             // ODE steps per integration step
  int max_decisions = 1000;

  double integration_step_s() const { return decision_interval_s / steps_per_decision; }
  double ode_step_s() const { return integration_step_s() / ode_substeps; }

  // Case 1: 0.2 s decisions, 4 x 0.05 s; Case 2: 0.05 s decisions, 10 x 0.005 s. The ODE
  // step defaults to the largest that is at most 0.005 s.
  static Params for_case(int case_id, EngineKind engine = EngineKind::ode, double lc = 0.5);

  // A message when the ODE step is coarser than 0.005 s and the engine is ODE.
  std::optional<std::string> coarse_ode_warning() const;
};

// Smallest n such that step / n <= 0.005 s.
int default_ode_substeps(double integration_step_s);

// Reads acrobot.case, acrobot.engine, acrobot.lc, acrobot.velocity_limits,
// acrobot.max_decisions and acrobot.ode_substeps.
Params read_params(ConfigReader& config);

}  // namespace testbed::acrobot
