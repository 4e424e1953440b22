#pragma once
// The one list of tasks: name, the name's CamelCase, and the versioned id (Gymnasium's
// "name-vN", trajectory/task_ids.hpp). A new task adds one line here; each layer expands
// the list into its own registry, so the layers cannot disagree on which tasks there are
// or in which order (the first is train.task's default). For a line X(name, Name, id)
// each layer defines its part under a name the macro derives, and the linker names any
// part that is missing:
//   sims/<name>/registration.cpp          const TaskInfo testbed::k<Name>Task
//   evolve/arenas/<name>_training.cpp     const run::TrainingTask testbed::run::k<Name>Training
//   src/app/tasks/<name>.cpp              const cli::TaskCommands testbed::cli::k<Name>Commands
// docs/architecture.md ("Adding a task") walks through the parts. The version history
// of each id is in the task's card (sims/<name>/episode.hpp).
#define TESTBED_TASKS(X)                   \
  X(keepaway, Keepaway, "keepaway-v2")     \
  X(acrobot, Acrobot, "acrobot-height-v1") \
  X(doublepole, DoublePole, "doublepole-v1")
