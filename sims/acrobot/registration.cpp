// The acrobot task's entry in the task registry (trajectory/task_list.hpp lists it).
#include "sims/acrobot/episode.hpp"
#include "sims/acrobot/params.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

const TaskInfo kAcrobotTask{
    "acrobot", kAcrobotTaskId,
    "swing the acrobot's tip above the goal height, in ODE or RK4, Case 1 or 2; reward: "
    "decisions to the goal (fewer is better)",
    [](ConfigReader& c) { acrobot::read_params(c); },
    [](ConfigReader& c) -> std::unique_ptr<Task> {
      return std::make_unique<acrobot::AcrobotTask>(acrobot::read_params(c));
    }};

}  // namespace testbed
