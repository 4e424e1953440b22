#include "sims/acrobot/crossval_checks.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "sims/acrobot/baselines.hpp"
#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/ode_engine.hpp"
#include "sims/acrobot/rk4_engine.hpp"
#include "sims/acrobot/start_states.hpp"

namespace testbed::acrobot::xv {

namespace {
// Fixed streams so the suite measures the same states every run.
constexpr std::uint64_t kSuiteSeed = 2012;

double angle_gap(const State& a, const State& b) {
  return std::max(std::abs(wrap_angle(a.theta1 - b.theta1)),
                  std::abs(wrap_angle(a.theta2 - b.theta2)));
}

State random_state(Rng& rng, double max_rate) {
  return State{rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi), rng.uniform(-max_rate, max_rate),
               rng.uniform(-max_rate, max_rate)};
}

int steps_for(double seconds, double h) { return static_cast<int>(std::lround(seconds / h)); }
}  // namespace

Params timing(EngineKind engine, double decision_interval_s, int steps, int ode_substeps,
              bool velocity_limits, double lc) {
  Params p = Params::for_case(1, engine, lc);
  p.case_id = 0;
  p.decision_interval_s = decision_interval_s;
  p.steps_per_decision = steps;
  p.ode_substeps = ode_substeps;
  p.model.velocity_limits = velocity_limits;
  return p;
}

double gym_golden_error() {
  // Spec section 5: Gymnasium's acrobot.py run unchanged from (0.05, -0.03, 0.02, -0.01),
  // torque +1 for 5 decisions then -1 for 5, one RK4 step of 0.2 s per decision, angles
  // wrapped and rates clamped after each.
  const Params p = timing(EngineKind::rk4, 0.2, 1, 1, /*velocity_limits=*/true);
  Rk4Engine e(p);
  e.set_state(State{0.05, -0.03, 0.02, -0.01});
  const State after1{0.0339392116306, 0.0101677904243, -0.175831830803, 0.401774979656};
  const State after10{0.348017425018, -0.786835510629, 0.299279209745, -1.22783181213};
  double err = 0.0;
  for (int d = 1; d <= 10; ++d) {
    e.step(d <= 5 ? 1.0 : -1.0);
    const State* golden = d == 1 ? &after1 : d == 10 ? &after10 : nullptr;
    if (golden == nullptr) continue;
    const auto a = e.state().as_array(), g = golden->as_array();
    for (int i = 0; i < 4; ++i) err = std::max(err, std::abs(a[i] - g[i]));
  }
  return err;
}

double mass_matrix_vs_book_error(int samples) {
  Rng rng = Rng::stream(kSuiteSeed, {1});
  double worst = 0.0, scale = 0.0;
  for (const double lc : {0.5, 1.0}) {
    Model m;
    m.lc1 = m.lc2 = lc;
    for (int i = 0; i < samples; ++i) {
      const State s = random_state(rng, 9.0 * kPi);
      const double torque = static_cast<double>(rng.below(3)) - 1.0;
      const Eigen::Vector2d a = accelerations(m, s, torque);
      const Eigen::Vector2d b = accelerations_book(m, s, torque);
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
      scale = std::max(scale, b.cwiseAbs().maxCoeff());
    }
  }
  return worst / scale;
}

double rk4_order_ratio() {
  const Model m;
  const Eigen::Vector4d start(kPi / 2.0, 0.0, 0.0, 0.0);
  auto run = [&](double h) {
    Eigen::Vector4d s = start;
    for (int i = 0, n = steps_for(1.0, h); i < n; ++i) s = rk4_step(m, s, 0.0, h);
    return s;
  };
  const double h = 0.05;
  const Eigen::Vector4d ref = run(h / 64.0);
  return (run(h) - ref).cwiseAbs().maxCoeff() / (run(h / 2.0) - ref).cwiseAbs().maxCoeff();
}

double rk4_hanging_acceleration() {
  const Model m;
  const State hanging_seed{theta1_from_seed(1.5 * kPi), 0.0, 0.0, 0.0};
  return accelerations(m, hanging_seed, 0.0).cwiseAbs().maxCoeff();
}

double ode_hanging_drift(double seconds) {
  const Params p = timing(EngineKind::ode, 0.05, 10, 1);
  OdeEngine e(p);
  e.set_state(State{theta1_from_seed(1.5 * kPi), 0.0, 0.0, 0.0});
  for (int i = 0, n = steps_for(seconds, p.integration_step_s()); i < n; ++i) e.step(0.0);
  const auto s = e.state().as_array();
  double worst = 0.0;
  for (double v : s) worst = std::max(worst, std::abs(v));
  return worst;
}

double ode_roundtrip_error(int samples) {
  Rng rng = Rng::stream(kSuiteSeed, {2});
  OdeEngine e(timing(EngineKind::ode, 0.05, 10, 1));
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const State s = random_state(rng, 9.0 * kPi);
    e.set_state(s);
    const State r = e.state();
    worst = std::max(
        {worst, angle_gap(r, s), std::abs(r.dtheta1 - s.dtheta1), std::abs(r.dtheta2 - s.dtheta2)});
  }
  return worst;
}

double ode_energy_at_placement_error(int samples) {
  Rng rng = Rng::stream(kSuiteSeed, {3});
  const Params p = timing(EngineKind::ode, 0.05, 10, 1);
  OdeEngine e(p);
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const State s = random_state(rng, 9.0 * kPi);
    e.set_state(s);
    worst = std::max(worst, std::abs(e.body_energy() - energy(p.model, s)));
  }
  return worst;
}

std::vector<State> energy_starts() {
  return {State{0.0, 0, 0, 0},          State{kPi / 4, 0, 0, 0},  State{kPi / 2, 0, 0, 0},
          State{-kPi / 4, 0, 0, 0},     State{-kPi / 2, 0, 0, 0}, State{3 * kPi / 4, 0, 0, 0},
          State{kPi / 2, kPi / 2, 0, 0}};
}

double square_torque(double t) {
  // Switches land on decision boundaries; the small offset keeps t = 1.0 - ulp in the
  // first half-period.
  return static_cast<long>(std::floor(t + 1e-9)) % 2 == 0 ? 1.0 : -1.0;
}

EnergyStats energy_stats(const Params& p, double seconds) {
  EnergyStats stats;
  const double h = p.integration_step_s();
  const int n = steps_for(seconds, h);
  auto engine = make_engine(p);
  for (const State& start : energy_starts()) {
    for (const bool torqued : {false, true}) {
      engine->set_state(start);
      const double e0 = engine->body_energy();
      double work = 0.0;
      double theta2 = engine->state().theta2;
      for (int i = 0; i < n; ++i) {
        const double torque = torqued ? square_torque(i * h) : 0.0;
        engine->step(torque);
        const double next = engine->state().theta2;
        work += torque * wrap_angle(next - theta2);
        theta2 = next;
        const double residual = std::abs(engine->body_energy() - e0 - work);
        double& slot = torqued ? stats.balance : stats.drift;
        slot = std::max(slot, residual);
      }
    }
  }
  return stats;
}

std::vector<State> rest_circle_starts(int n) {
  std::vector<State> starts;
  for (int i = 0; i < n; ++i) starts.push_back(State{wrap_angle(kTwoPi * i / n), 0, 0, 0});
  return starts;
}

std::vector<State> moving_starts(int n, double max_rate) {
  Rng rng = Rng::stream(kSuiteSeed, {4});
  std::vector<State> starts;
  for (int i = 0; i < n; ++i) starts.push_back(random_state(rng, max_rate));
  return starts;
}

double pointwise_divergence(const std::vector<State>& starts, double integration_step_s,
                            int ode_substeps, double seconds) {
  const Params p = timing(EngineKind::ode, integration_step_s, 1, ode_substeps);
  Params q = p;
  q.engine = EngineKind::rk4;
  OdeEngine ode(p);
  Rk4Engine rk4(q);
  const int n = steps_for(seconds, integration_step_s);
  double worst = 0.0;
  for (const State& s : starts) {
    ode.set_state(s);
    rk4.set_state(s);
    for (int i = 0; i < n; ++i) {
      const double torque = square_torque(i * integration_step_s);
      ode.step(torque);
      rk4.step(torque);
      worst = std::max(worst, angle_gap(ode.state(), rk4.state()));
    }
  }
  return worst;
}

double ode_convergence_ratio(double h_ode) {
  // The reference is RK4 at h_ode, whose own error (~1e-8 rad, spec section 7) is far
  // below ODE's; the finer ODE run takes two substeps per RK4 step.
  const std::vector<State> starts = rest_circle_starts(100);
  return pointwise_divergence(starts, h_ode, 1, 1.0) / pointwise_divergence(starts, h_ode, 2, 1.0);
}

namespace {
struct Modes {
  Eigen::Vector2d periods;  // s, slow mode first
  Eigen::Matrix2d shapes;   // columns: (theta1, theta2) of each mode
};

// Linearisation at hanging: M(0) qdd = -K q, K the Hessian of the potential.
Modes linearised_modes(const Model& m) {
  const double k2 = m.m2 * m.lc2 * m.g;
  Eigen::Matrix2d K;
  K << (m.m1 * m.lc1 + m.m2 * m.l1) * m.g + k2, k2, k2, k2;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(K, mass_matrix(m, 0.0));
  const Eigen::Vector2d omega2 = solver.eigenvalues();  // ascending
  return {Eigen::Vector2d(kTwoPi / std::sqrt(omega2[0]), kTwoPi / std::sqrt(omega2[1])),
          solver.eigenvectors()};
}
}  // namespace

std::vector<double> linearised_periods(const Model& m) {
  const Modes modes = linearised_modes(m);
  return {modes.periods[0], modes.periods[1]};
}

double small_oscillation_period_error(const Params& p, int mode) {
  const Modes modes = linearised_modes(p.model);
  Eigen::Vector2d v = modes.shapes.col(mode);
  v *= 0.01 / v.cwiseAbs().maxCoeff();
  const double expected = modes.periods[mode];

  auto engine = make_engine(p);
  engine->set_state(State{v[0], v[1], 0.0, 0.0});
  const double h = p.integration_step_s();
  std::vector<double> crossings;
  double prev = engine->state().theta1;
  for (int i = 1, n = steps_for(40.0, h); i <= n; ++i) {
    engine->step(0.0);
    const double cur = engine->state().theta1;
    if (prev < 0.0 && cur >= 0.0) crossings.push_back(h * (i - 1) + h * (-prev / (cur - prev)));
    prev = cur;
  }
  if (crossings.size() < 2) return 1.0;
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1.0);
  return std::abs(measured - expected) / expected;
}

EnsembleStats pump_ensemble(const Params& p) {
  EnsembleStats stats;
  AcrobotEpisode episode(p);
  Rng unused(0);
  auto run = [&](const State& start) {
    episode.reset(start);
    while (!episode.done()) episode.step(baseline_action(Baseline::pump, episode.state(), unused));
    return episode.decisions();
  };
  double total = 0.0;
  const auto starts = generalisation_starts();
  for (const State& s : starts) {
    run(s);
    if (!episode.reached()) continue;
    ++stats.reached;
    total += episode.time_s();
    if (episode.time_s() <= kGeneralisationLimitS + 1e-9) ++stats.solved;
  }
  stats.mean_time_s = stats.reached > 0 ? total / stats.reached : 0.0;
  stats.hanging_decisions = run(hanging());
  return stats;
}

}  // namespace testbed::acrobot::xv
