#include "sims/doublepole/crossval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sims/doublepole/dynamics.hpp"
#include "sims/doublepole/engine.hpp"

namespace testbed::doublepole {

namespace {

// Frictionless, so energy and horizontal momentum are conserved without a push.
Model frictionless() {
  Model m;
  m.hinge_friction = 0.0;
  m.cart_friction = 0.0;
  return m;
}

// Starts within the failure bounds, moving: the long pole leaning either way, the short
// one against it.
std::vector<State> starts() {
  return {State{0.0, 0.0, 0.07, 0.0, 0.0, 0.0}, State{0.5, -0.3, -0.2, 0.4, 0.1, -0.5},
          State{-1.0, 0.8, 0.3, -0.6, -0.25, 1.0}, State{1.5, 0.2, 0.0, 0.0, 0.3, 0.0}};
}

// The pushes of the pointwise checks: +10 N and -10 N alternating every 0.1 s.
double push(int step) { return (step / 10) % 2 == 0 ? 10.0 : -10.0; }

State rk4_run(const Model& m, State s, double h, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / h));
  for (int i = 0; i < n; ++i) s = rk4_step(m, s, 0.0, h);
  return s;
}

double angle_error(const State& a, const State& b) {
  return std::max({std::abs(a.theta1 - b.theta1), std::abs(a.theta2 - b.theta2)});
}

// err(h) / err(h / 2) at t = 0.2 s of an unpushed run (within the bounds), against h / 64.
double rk4_order_ratio() {
  const Model m = frictionless();
  const State s0 = starts()[1];
  const double h = 0.01;
  const State fine = rk4_run(m, s0, h / 64, 0.2);
  return angle_error(rk4_run(m, s0, h, 0.2), fine) / angle_error(rk4_run(m, s0, h / 2, 0.2), fine);
}

struct Drift {
  double energy = 0.0, momentum = 0.0;
};

// Largest change of energy (J) and momentum (kg m/s) over `seconds` unpushed and
// frictionless, from every start, in one engine.
Drift conservation(EngineKind kind, double seconds) {
  Params p;
  p.model = frictionless();
  p.engine = kind;
  std::unique_ptr<Engine> e = make_engine(p);
  Drift d;
  for (const State& s0 : starts()) {
    e->set(s0);
    const double e0 = energy(p.model, e->state()), p0 = momentum(p.model, e->state());
    const int n = static_cast<int>(std::lround(seconds / p.step_s));
    for (int i = 0; i < n; ++i) {
      e->step(0.0, p.step_s);
      d.energy = std::max(d.energy, std::abs(energy(p.model, e->state()) - e0));
      d.momentum = std::max(d.momentum, std::abs(momentum(p.model, e->state()) - p0));
    }
  }
  return d;
}

double ode_roundtrip_error() {
  Params p;
  p.engine = EngineKind::ode;
  std::unique_ptr<Engine> e = make_engine(p);
  double worst = 0.0;
  for (const State& s : starts()) {
    e->set(s);
    const auto a = s.as_array(), b = e->state().as_array();
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

// Decisions until an unpushed run from the benchmark's start falls past 36 degrees.
int decisions_to_fall(EngineKind kind) {
  Params p;
  p.engine = kind;
  std::unique_ptr<Engine> e = make_engine(p);
  State s;
  s.theta1 = p.start_angle;
  e->set(s);
  for (int d = 1; d <= 100000; ++d) {
    for (int i = 0; i < p.steps_per_decision; ++i) e->step(0.0, p.step_s);
    if (p.outside(e->state())) return d;
  }
  return 100000;
}

std::string numbers(const char* format, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

}  // namespace

double energy(const Model& m, const State& s) {
  double e = 0.5 * m.cart_mass * s.dx * s.dx;
  auto rod = [&](double mass, double half, double theta, double dtheta) {
    const double vx = s.dx + half * dtheta * std::cos(theta);
    const double vz = -half * dtheta * std::sin(theta);
    e += 0.5 * mass * (vx * vx + vz * vz) + 0.5 * (mass * half * half / 3.0) * dtheta * dtheta +
         mass * m.g * half * std::cos(theta);
  };
  rod(m.pole1_mass, m.pole1_half, s.theta1, s.dtheta1);
  rod(m.pole2_mass, m.pole2_half, s.theta2, s.dtheta2);
  return e;
}

double momentum(const Model& m, const State& s) {
  return m.cart_mass * s.dx +
         m.pole1_mass * (s.dx + m.pole1_half * s.dtheta1 * std::cos(s.theta1)) +
         m.pole2_mass * (s.dx + m.pole2_half * s.dtheta2 * std::cos(s.theta2));
}

double pointwise_divergence(const std::vector<State>& from, int ode_substeps, double seconds) {
  Params p;
  p.ode_substeps = ode_substeps;
  p.engine = EngineKind::rk4;
  std::unique_ptr<Engine> rk4 = make_engine(p);
  p.engine = EngineKind::ode;
  std::unique_ptr<Engine> ode = make_engine(p);
  double worst = 0.0;
  for (const State& s0 : from) {
    rk4->set(s0);
    ode->set(s0);
    const int n = static_cast<int>(std::lround(seconds / p.step_s));
    for (int i = 0; i < n; ++i) {
      rk4->step(push(i), p.step_s);
      ode->step(push(i), p.step_s);
      // Within the task's bounds only: past 36 degrees an episode has ended, and a pole
      // swinging freely is chaotic (any difference grows without bound).
      if (p.outside(rk4->state()) || p.outside(ode->state())) break;
      worst = std::max(worst, angle_error(rk4->state(), ode->state()));
    }
  }
  return worst;
}

std::vector<Check> run_crossval() {
  std::vector<Check> checks;
  const Model m;
  const State upright;
  const auto rest = derivative(m, upright, 0.0).as_array();
  double acceleration = 0.0;
  for (double v : rest) acceleration = std::max(acceleration, std::abs(v));
  checks.push_back(at_most("rk4.upright_equilibrium", acceleration, 1e-15,
                           "both poles upright at rest, no push: an equilibrium (exactly)"));
  checks.push_back(within("rk4.order_ratio", rk4_order_ratio(), 14.0, 18.0,
                          "fourth order gives 16 for halving h"));
  const Drift rk4 = conservation(EngineKind::rk4, 10.0);
  checks.push_back(at_most("rk4.energy_drift", rk4.energy, 1e-6,
                           "frictionless and unpushed, Wieland's equations conserve energy; RK4 "
                           "at 0.01 s over 10 s of free swinging (J; measured 5.6e-7)"));
  checks.push_back(at_most("rk4.momentum_drift", rk4.momentum, 1e-6,
                           "no horizontal force: the momentum of cart and rods is conserved, "
                           "which the cart equation's sum of effective forces gives; RK4 keeps "
                           "it to its truncation error, the momentum being nonlinear in the "
                           "state (kg m/s; measured 4.4e-7)"));
  checks.push_back(at_most("ode.state_roundtrip", ode_roundtrip_error(), 1e-12,
                           "placing a state and reading it back (rounding only)"));
  const Drift ode = conservation(EngineKind::ode, 10.0);
  checks.push_back(at_most("ode.energy_drift", ode.energy, 6e-3,
                           "ODE's first-order step at 0.001 s, frictionless, over 10 s of free "
                           "swinging (J, of 0.5 J potential; about 2x the measured 2.7e-3)"));
  checks.push_back(at_most("ode.momentum_drift", ode.momentum, 2.5e-3,
                           "the same runs' momentum (kg m/s; about 2x the measured 1.1e-3)"));
  const double diverge = pointwise_divergence(starts(), 10, 1.0);
  checks.push_back(at_most("pointwise.angles_1s", diverge, 0.015,
                           "ODE (10 x 0.001 s) against RK4 (0.01 s), every 0.01 s for up to 1 s "
                           "under +-10 N pushes, while both poles are within 36 degrees (rad; "
                           "about 2x the measured 0.0069)"));
  const double ratio = diverge / pointwise_divergence(starts(), 20, 1.0);
  checks.push_back(within("ode.convergence_ratio", ratio, 1.6, 2.4,
                          "ODE's step is first order: halving it halves the divergence "
                          "(measured 1.98)"));
  const int fall_rk4 = decisions_to_fall(EngineKind::rk4);
  const int fall_ode = decisions_to_fall(EngineKind::ode);
  checks.push_back(
      at_most("fall.decisions_difference", std::abs(fall_rk4 - fall_ode), 1,
              "unpushed from the benchmark's start, both engines fall past 36 degrees at the "
              "same decision (within one)",
              numbers("RK4 %.0f decisions, ODE %.0f", fall_rk4, fall_ode)));
  return checks;
}

}  // namespace testbed::doublepole
