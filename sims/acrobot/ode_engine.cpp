#include "sims/acrobot/ode_engine.hpp"

#include "sims/acrobot/dynamics.hpp"
#include "sims/acrobot/ode_model.hpp"

namespace testbed::acrobot {

OdeEngine::OdeEngine(const Params& params)
    : model_(params.model),
      substeps_(params.ode_substeps),
      h_ode_(params.ode_step_s()),
      ode_(std::make_unique<OdeAcrobot>(params.model)) {}

OdeEngine::~OdeEngine() = default;

void OdeEngine::set_state(const State& s) { ode_->place(s); }

// ODE derives the rates from the bodies' velocities, so rates just placed at a limit read
// back up to a rounding past it: reported clamped, so the observation bounds hold.
State OdeEngine::state() const { return clamp_rates(model_, ode_->read()); }

void OdeEngine::step(double torque) {
  for (int i = 0; i < substeps_; ++i) ode_->step(torque, h_ode_);
  if (!model_.velocity_limits) return;
  double w1 = 0.0, w2 = 0.0;
  ode_->read_rates(w1, w2);
  if (std::abs(w1) > model_.max_dtheta1 || std::abs(w2) > model_.max_dtheta2) {
    // Saturate exactly as the RK4 engine does: same state, rates clamped.
    ode_->place(clamp_rates(model_, ode_->read()));
  }
}

double OdeEngine::body_energy() const { return ode_->body_energy(); }

double OdeEngine::elbow_drift() const { return ode_->elbow_drift(); }

}  // namespace testbed::acrobot
