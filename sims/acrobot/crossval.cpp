#include "sims/acrobot/crossval.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sims/acrobot/crossval_checks.hpp"

namespace testbed::acrobot {

namespace {

std::string describe(const char* engine, const xv::EnsembleStats& e) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%s: %d solved within 20 s, %d reached, mean %.2f s, %d from hanging", engine,
                e.solved, e.reached, e.mean_time_s, e.hanging_decisions);
  return buf;
}

// The spec's tolerances are about twice the worst value measured for it (section 8).
constexpr const char* kSpec8 = "specs/acrobot.md section 8 (about 2x the worst measured value)";

}  // namespace

std::vector<Check> equation_checks() {
  return {
      at_most("equations.gym_golden", xv::gym_golden_error(), 1e-9,
              "spec section 5: Gymnasium golden values, reproduced by a C++ RK4 to 8e-15"),
      at_most("equations.mass_matrix_vs_book", xv::mass_matrix_vs_book_error(1000), 1e-12,
              "algebraically identical forms; only rounding may differ (relative)"),
      within("rk4.order_ratio", xv::rk4_order_ratio(), 14.0, 18.0,
             "spec section 8.1: fourth order gives 16 for halving h (measured 15.4-15.9)"),
  };
}

std::vector<Check> equilibrium_checks() {
  return {
      at_most("rk4.hanging_equilibrium", xv::rk4_hanging_acceleration(), 1e-12,
              "spec section 8.2: the converted seed state (1.5 pi) must be at rest"),
      at_most("ode.hanging_equilibrium", xv::ode_hanging_drift(10.0), 1e-12,
              "spec section 8.2 (measured: exactly at rest)"),
  };
}

std::vector<Check> ode_state_checks() {
  return {
      at_most("ode.state_roundtrip", xv::ode_roundtrip_error(1000), 1e-12,
              "spec section 8.3 (measured < 1e-15)"),
      at_most("ode.energy_at_placement", xv::ode_energy_at_placement_error(1000), 1e-9,
              "spec section 8.3 (measured 1e-14 J)"),
  };
}

std::vector<Check> energy_checks() {
  const xv::EnergyStats rk4_fine =
      xv::energy_stats(xv::timing(EngineKind::rk4, 0.05, 10, 1), 200.0);
  const xv::EnergyStats rk4_coarse = xv::energy_stats(xv::timing(EngineKind::rk4, 0.2, 4, 1), 20.0);
  const xv::EnergyStats ode_case = xv::energy_stats(xv::timing(EngineKind::ode, 0.05, 10, 1), 20.0);
  const xv::EnergyStats ode_fine =
      xv::energy_stats(xv::timing(EngineKind::ode, 0.05, 10, 10), 20.0);
  return {
      at_most("rk4.energy_drift.h0.005.200s", rk4_fine.drift, 1e-5, kSpec8),
      at_most("rk4.energy_drift.h0.05.20s", rk4_coarse.drift, 0.02, kSpec8),
      at_most("rk4.energy_balance.h0.005.200s", rk4_fine.balance, 1e-5, kSpec8),
      at_most("rk4.energy_balance.h0.05.20s", rk4_coarse.balance, 0.03, kSpec8),
      at_most("ode.energy_drift.h0.005.20s", ode_case.drift, 0.6, kSpec8),
      at_most("ode.energy_drift.h0.0005.20s", ode_fine.drift, 0.05, kSpec8),
      at_most("ode.energy_balance.h0.005.20s", ode_case.balance, 1.0, kSpec8),
      at_most("ode.energy_balance.h0.0005.20s", ode_fine.balance, 0.06, kSpec8),
  };
}

std::vector<Check> pointwise_checks() {
  const auto rest = xv::rest_circle_starts(100);
  const auto moving = xv::moving_starts(100, 5.0);
  const std::vector<State> hanging_only{State{}};
  return {
      at_most("pointwise.rest.h0.005.1s", xv::pointwise_divergence(rest, 0.005, 1, 1.0), 0.025,
              kSpec8),
      at_most("pointwise.rest.h0.005.2s", xv::pointwise_divergence(rest, 0.005, 1, 2.0), 0.05,
              kSpec8),
      at_most("pointwise.rest.h0.0005.1s", xv::pointwise_divergence(rest, 0.005, 10, 1.0), 0.0025,
              kSpec8),
      at_most("pointwise.rest.h0.0005.2s", xv::pointwise_divergence(rest, 0.005, 10, 2.0), 0.005,
              kSpec8),
      at_most("pointwise.moving.h0.005.1s", xv::pointwise_divergence(moving, 0.005, 1, 1.0), 0.15,
              kSpec8),
      at_most("pointwise.moving.h0.0005.1s", xv::pointwise_divergence(moving, 0.005, 10, 1.0), 0.01,
              kSpec8),
      at_most("pointwise.hanging_square.h0.005.20s",
              xv::pointwise_divergence(hanging_only, 0.005, 1, 20.0), 0.03,
              "spec section 8.6: non-chaotic regime only"),
      at_most("pointwise.hanging_square.h0.0005.20s",
              xv::pointwise_divergence(hanging_only, 0.005, 10, 20.0), 0.003,
              "spec section 8.6: non-chaotic regime only"),
      within("ode.convergence_ratio", xv::ode_convergence_ratio(0.005), 1.5, 2.3,
             "spec section 8.7: ODE's stepper is first order (measured 1.6-1.9)"),
  };
}

std::vector<Check> period_checks() {
  std::vector<Check> checks;
  const char* source = "spec section 8.8: linearised analytic periods (measured within 1.6e-5)";
  struct Run {
    const char* name;
    Params params;
  };
  const Run runs[] = {
      {"rk4.h0.05", xv::timing(EngineKind::rk4, 0.2, 4, 1)},
      {"rk4.h0.005", xv::timing(EngineKind::rk4, 0.05, 10, 1)},
      {"ode.h0.005", xv::timing(EngineKind::ode, 0.05, 10, 1)},
  };
  for (const Run& r : runs) {
    for (int mode = 0; mode < 2; ++mode) {
      checks.push_back(at_most(std::string("period.") + r.name + ".mode" + std::to_string(mode + 1),
                               xv::small_oscillation_period_error(r.params, mode), 1e-4, source));
    }
  }
  return checks;
}

namespace {

// Spec section 8.9: the pump from the 100 generalisation starts, ODE against RK4.
std::vector<Check> compare_ensembles(const std::string& prefix, int case_id, int ode_substeps,
                                     bool velocity_limits = true) {
  Params rk4 = Params::for_case(case_id, EngineKind::rk4);
  Params ode = Params::for_case(case_id, EngineKind::ode);
  ode.ode_substeps = ode_substeps;
  rk4.model.velocity_limits = ode.model.velocity_limits = velocity_limits;
  const xv::EnsembleStats a = xv::pump_ensemble(rk4);
  const xv::EnsembleStats b = xv::pump_ensemble(ode);
  const std::string detail = describe("rk4", a) + "; " + describe("ode", b);
  const double hanging_bound = case_id == 1 ? 5.0 : 20.0;
  std::vector<Check> checks = {
      at_most(prefix + ".mean_time_gap_s", std::abs(a.mean_time_s - b.mean_time_s), 1.0, kSpec8),
      at_most(prefix + ".solved_gap", std::abs(a.solved - b.solved), 15.0, kSpec8),
      at_most(prefix + ".hanging_gap", std::abs(a.hanging_decisions - b.hanging_decisions),
              hanging_bound, "spec section 8.9 (measured 0)"),
  };
  for (Check& check : checks) check.detail = detail;
  return checks;
}

}  // namespace

std::vector<Check> ensemble_checks() {
  std::vector<Check> checks;
  // With the velocity limits on (the default) and off (spec section 1: run both).
  for (const bool limits : {true, false}) {
    for (int case_id : {1, 2}) {
      const std::string prefix =
          "ensemble.case" + std::to_string(case_id) + (limits ? "" : ".no_limits");
      const std::vector<Check> c =
          compare_ensembles(prefix, case_id, Params::for_case(case_id).ode_substeps, limits);
      checks.insert(checks.end(), c.begin(), c.end());
    }
  }
  // The same comparison with ODE at Case 1's native 0.05 s step must fail (spec section
  // 8.9: 28 against 92 solved), or the suite could not tell a bad engine from a good one.
  const std::vector<Check> coarse = compare_ensembles("discriminates", 1, 1);
  double failed = 0.0;
  for (const Check& c : coarse) failed += c.pass() ? 0.0 : 1.0;
  Check d{"discriminates",
          failed,
          Check::Op::at_least,
          1.0,
          0.0,
          "spec section 8.9: ODE at 0.05 s must fail the ensemble comparison (28 vs 92 solved)",
          "bounds failed of 3; " + coarse[0].detail};
  checks.push_back(d);
  return checks;
}

std::vector<Check> run_crossval() {
  std::vector<Check> all;
  for (auto group : {equation_checks, equilibrium_checks, ode_state_checks, energy_checks,
                     pointwise_checks, period_checks, ensemble_checks}) {
    std::vector<Check> part = group();
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

}  // namespace testbed::acrobot
