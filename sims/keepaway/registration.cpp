// The keepaway task's entry in the task registry (trajectory/task_list.hpp lists it).
#include "sims/keepaway/episode.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed {

const TaskInfo kKeepawayTask{
    "keepaway", kKeepawayTaskId,
    "keepers keep the ball from takers (3v2 on 20x20 m by default) in Box2D with "
    "rcssserver 19's noise; reward: episode seconds",
    [](ConfigReader& c) { keepaway::read_params(c); },
    [](ConfigReader& c) -> std::unique_ptr<Task> {
      return std::make_unique<keepaway::KeepawayTask>(keepaway::read_params(c));
    }};

}  // namespace testbed
