// The acrobot task's entry in the task registry (trajectory/task_list.hpp lists it).
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/params.hpp"
#include "sims/acrobot/start_states.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

namespace {

std::vector<double> start_vector(const acrobot::State& s) {
  const auto a = s.as_array();
  return {a.begin(), a.end()};
}

}  // namespace

const TaskInfo kAcrobotTask{
    "acrobot",
    kAcrobotTaskId,
    "swing the acrobot's tip above the goal height, in ODE or RK4, Case 1 or 2; reward: "
    "decisions to the goal (fewer is better)",
    [](ConfigReader& c) { acrobot::read_params(c); },
    [](ConfigReader& c) -> std::unique_ptr<Task> {
      return std::make_unique<acrobot::AcrobotTask>(acrobot::read_params(c));
    },
    [] {
      StartSet hanging{"hanging",
                       "hanging at rest: the training's fixed start, acrobot run's",
                       {start_vector(acrobot::hanging())}};
      StartSet general{"generalisation",
                       "seed 001's 100 generalisation starts: theta1 = k pi / 100 for k = "
                       "-50..-1, 1..50, at rest",
                       {}};
      for (const acrobot::State& s : acrobot::generalisation_starts())
        general.starts.push_back(start_vector(s));
      return std::vector<StartSet>{hanging, general};
    },
    [](Rng& rng) { return start_vector(acrobot::PointPopulation::draw(rng)); }};

}  // namespace testbed
