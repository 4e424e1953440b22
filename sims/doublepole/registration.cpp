// The doublepole task's entry in the task registry (trajectory/task_list.hpp lists it).
#include "sims/doublepole/episode.hpp"
#include "sims/doublepole/params.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

const TaskInfo kDoublePoleTask{
    "doublepole",
    kDoublePoleTaskId,
    "balance two poles on a cart (Wieland's equations, the NEAT paper's benchmark), with "
    "or without velocities, in RK4 or ODE; reward: decisions balanced (Gruau's damping "
    "fitness without velocities)",
    [](ConfigReader& c) { doublepole::read_params(c); },
    [](ConfigReader& c) -> std::unique_ptr<Task> {
      return std::make_unique<doublepole::DoublePoleTask>(doublepole::read_params(c));
    },
    [] {
      StartSet standard{"standard",
                        "at rest, the long pole tilted 0.07 rad (4 degrees): the benchmark's "
                        "start",
                        {{0.0, 0.0, doublepole::Params{}.start_angle, 0.0, 0.0, 0.0}}};
      StartSet general{"generalisation",
                       "the 625 starts of the generalisation test (Gruau, Whitley & Pyeatt "
                       "1996): x, dx, theta1, dtheta1 on a 5-point grid",
                       doublepole::generalisation_starts()};
      return std::vector<StartSet>{standard, general};
    }};

}  // namespace testbed
