#include "app/task_commands.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "core/names.hpp"
#include "evolve/play/rollout.hpp"

namespace testbed::cli {

#define TESTBED_COMMANDS(name, Name, id) &k##Name##Commands,
TESTBED_LIST_REGISTRY(Registry<TaskCommands>, task_commands_registry, TESTBED_TASKS,
                      TESTBED_COMMANDS)
#undef TESTBED_COMMANDS

void add_task_flags(ArgParser& parser, TaskOptions& task) {
  for (const TaskCommands* t : task_commands())
    if (t->add_flags) t->add_flags(parser, task);
}

const TaskCommands* task_of_baseline(std::string_view policy) {
  for (const TaskCommands* t : task_commands())
    if (index_of(t->baselines, policy)) return t;
  return nullptr;
}

std::string task_choices() { return joined(task_commands_registry().names(), "|"); }

std::string baseline_choices() {
  std::vector<std::string_view> names;
  for (const TaskCommands* t : task_commands())
    for (std::string_view b : t->baselines)
      if (!index_of(names, b)) names.push_back(b);
  return joined(names, "|");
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
