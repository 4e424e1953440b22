#include "sims/doublepole/engine.hpp"

#include "sims/doublepole/dynamics.hpp"
#include "sims/doublepole/ode_model.hpp"

namespace testbed::doublepole {

namespace {

class Rk4Engine final : public Engine {
 public:
  explicit Rk4Engine(const Model& m) : model_(m) {}
  void set(const State& s) override { state_ = s; }
  State state() const override { return state_; }
  void step(double force, double h) override { state_ = rk4_step(model_, state_, force, h); }

 private:
  Model model_;
  State state_;
};

class OdeEngine final : public Engine {
 public:
  OdeEngine(const Model& m, int substeps) : ode_(m, substeps) {}
  void set(const State& s) override { ode_.place(s); }
  State state() const override { return ode_.read(); }
  void step(double force, double h) override { ode_.step(force, h); }

 private:
  OdeDoublePole ode_;
};

}  // namespace

std::unique_ptr<Engine> make_engine(const Params& p) {
  if (p.engine == EngineKind::ode) return std::make_unique<OdeEngine>(p.model, p.ode_substeps);
  return std::make_unique<Rk4Engine>(p.model);
}

}  // namespace testbed::doublepole
