#include "sims/task_registry.hpp"

#include "sims/acrobot/params.hpp"
#include "sims/doublepole/params.hpp"
#include "sims/keepaway/params.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

const std::vector<TaskInfo>& registered_tasks() {
  static const std::vector<TaskInfo> tasks{
      {"keepaway", kKeepawayTaskId,
       "keepers keep the ball from takers (3v2 on 20x20 m by default) in Box2D with "
       "rcssserver 19's noise; reward: episode seconds",
       [](ConfigReader& c) { keepaway::read_params(c); }},
      {"acrobot", kAcrobotTaskId,
       "swing the acrobot's tip above the goal height, in ODE or RK4, Case 1 or 2; reward: "
       "decisions to the goal (fewer is better)",
       [](ConfigReader& c) { acrobot::read_params(c); }},
      {"doublepole", kDoublePoleTaskId,
       "balance two poles on a cart (Wieland's equations, the NEAT paper's benchmark), with "
       "or without velocities, in RK4 or ODE; reward: decisions balanced (Gruau's damping "
       "fitness without velocities)",
       [](ConfigReader& c) { doublepole::read_params(c); }},
  };
  return tasks;
}

const TaskInfo* find_task(std::string_view name) {
  for (const TaskInfo& t : registered_tasks())
    if (t.name == name) return &t;
  return nullptr;
}

std::string task_names() {
  std::string out;
  for (const TaskInfo& t : registered_tasks())
    out += (out.empty() ? "" : ", ") + std::string(t.name);
  return out;
}

}  // namespace testbed
