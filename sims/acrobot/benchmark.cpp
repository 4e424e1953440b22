#include "sims/acrobot/benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>

#include "core/stats.hpp"
#include "sims/acrobot/crossval_checks.hpp"
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/ode_model.hpp"

namespace testbed::acrobot {

namespace {

const State kStart{kPi / 2.0, 0.0, 0.0, 0.0};

// Square torque as action indices: +1 N m for 1 s, then -1 N m.
int square_action(int decision, double interval) {
  return xv::square_torque(decision * interval) > 0.0 ? 2 : 0;
}

struct Config {
  std::string name;
  int world_steps;
  std::function<void(int decisions, int reset_every)> run;  // runs one chunk
  std::vector<double> samples;  // ns per decision, one per chunk
};

Config episode_config(const std::string& name, const Params& p) {
  auto episode = std::make_shared<AcrobotEpisode>(p);
  const int world_steps = p.engine == EngineKind::ode ? p.steps_per_decision * p.ode_substeps : 0;
  return Config{name, world_steps, [episode, p](int decisions, int reset_every) {
                  episode->reset(kStart);
                  for (int d = 0; d < decisions; ++d) {
                    if (d % reset_every == 0 || episode->done()) episode->reset(kStart);
                    episode->step(square_action(d, p.decision_interval_s));
                  }
                }, {}};
}

// The same world steps with nothing around them but the torque and a reset.
Config raw_config(const std::string& name, const Params& p) {
  auto ode = std::make_shared<OdeAcrobot>(p.model);
  const int world_steps = p.steps_per_decision * p.ode_substeps;
  const double h = p.ode_step_s();
  return Config{name, world_steps, [ode, p, world_steps, h](int decisions, int reset_every) {
                  ode->place(kStart);
                  for (int d = 0; d < decisions; ++d) {
                    if (d % reset_every == 0) ode->place(kStart);
                    const double torque = torque_of_action(square_action(d, p.decision_interval_s));
                    for (int i = 0; i < world_steps; ++i) ode->step(torque, h);
                  }
                }, {}};
}


}  // namespace

BenchReport run_benchmark(const BenchOptions& options) {
  std::vector<Config> configs;
  for (int c : {1, 2}) {
    const std::string suffix = ".case" + std::to_string(c);
    configs.push_back(episode_config("rk4" + suffix, Params::for_case(c, EngineKind::rk4)));
    configs.push_back(episode_config("ode" + suffix, Params::for_case(c, EngineKind::ode)));
    configs.push_back(raw_config("ode_raw" + suffix, Params::for_case(c, EngineKind::ode)));
  }
  for (Config& c : configs) c.run(options.decisions_per_chunk / 10 + 1, options.reset_every);  // warm-up
  // Round-robin, so that load from other processes falls on every configuration alike.
  for (int r = 0; r < options.repeats; ++r) {
    for (Config& c : configs) {
      const auto t0 = std::chrono::steady_clock::now();
      c.run(options.decisions_per_chunk, options.reset_every);
      const auto t1 = std::chrono::steady_clock::now();
      c.samples.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                          options.decisions_per_chunk);
    }
  }
  BenchReport report;
  for (const Config& c : configs) {
    report.rows.push_back({c.name, c.world_steps, *std::min_element(c.samples.begin(), c.samples.end()),
                           median(c.samples)});
  }
  auto row = [&](const std::string& name) -> const BenchRow& {
    return *std::find_if(report.rows.begin(), report.rows.end(),
                         [&](const BenchRow& r) { return r.name == name; });
  };
  auto ratio = [&](const std::string& name, const std::string& num, const std::string& den,
                   const std::string& target, bool at_most, double limit) {
    const double best = row(num).best_ns / row(den).best_ns;
    const double med = row(num).median_ns / row(den).median_ns;
    report.ratios.push_back({name, best, med, target, at_most ? best <= limit : best >= limit});
  };
  ratio("ode.case1 / ode_raw.case1", "ode.case1", "ode_raw.case1", "<= 1.25", true, 1.25);
  ratio("ode.case2 / ode_raw.case2", "ode.case2", "ode_raw.case2", "<= 1.25", true, 1.25);
  ratio("ode.case1 / rk4.case1", "ode.case1", "rk4.case1", ">= 50", false, 50.0);
  ratio("ode.case2 / rk4.case2", "ode.case2", "rk4.case2", "(no target)", false, 0.0);
  return report;
}

}  // namespace testbed::acrobot
