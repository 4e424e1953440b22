#include "app/task_evals.hpp"

#include <cstdio>

#include "evolve/rollout.hpp"

namespace testbed::cli {

TaskEval find_task_eval(std::string_view name) {
  // One line per task with an eval.
  static constexpr struct {
    std::string_view task;
    TaskEval eval;
  } kEvals[] = {
      {"keepaway", eval_keepaway}, {"acrobot", eval_acrobot}, {"doublepole", eval_doublepole}};
  for (const auto& e : kEvals)
    if (e.task == name) return e.eval;
  return nullptr;
}

namespace {

// Prints each decision's state, then lets the (traced) policy decide and print its part.
class Tracing final : public Policy {
 public:
  explicit Tracing(Policy& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  int act(std::span<const double> obs) override {
    std::printf("decision %ld: state", n_++);
    for (double x : obs) std::printf(" %.4f", x);
    std::printf("\n");
    return inner_.act(obs);
  }

 private:
  Policy& inner_;
  long n_ = 0;
};

}  // namespace

void print_trace(const PolicyFile& file, Episode& episode, std::span<const double> start, Rng rng) {
  const std::unique_ptr<Policy> policy = file.policy->make_traced_policy();
  Tracing tracing(*policy);
  const Outcome o = rollout(episode, tracing, start, rng);
  std::printf("episode ended: %s after %lld decisions, reward %.3f\n", o.end_cause.c_str(),
              static_cast<long long>(o.decisions), o.reward);
}

}  // namespace testbed::cli
