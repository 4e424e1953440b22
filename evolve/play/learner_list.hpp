#pragma once
// The one list of learners: name (the value of train.algorithm and the prefix of its own
// keys), the name's CamelCase, and the versioned id that `testbed learners` shows (it is
// written into no run, policy or report). A new learner adds one line here; each part that
// lists learners expands it, so none can miss one or disagree on their order (the first is
// train.algorithm's default). For a line X(name, Name, id) the learner defines, in its own
// folder evolve/<name>/:
//   <name>_training.cpp        const run::TrainingLearner testbed::run::k<Name>Learner
//   <name>_stored_policy.cpp   const StoredPolicyFormat testbed::k<Name>PolicyFormat
// and the linker names any part that is missing. docs/architecture.md ("Adding a learner")
// walks through them; an id's version changes when the learner's results do.
#define TESTBED_LEARNERS(X)     \
  X(sbb, Sbb, "sbb-v1")         \
  X(neat, Neat, "neat-v1")      \
  X(sarsa, Sarsa, "sarsa-v1")   \
  X(cmaes, CmaEs, "cmaes-v1")
