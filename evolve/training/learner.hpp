#pragma once
// The seam between the training loop (trainer.cpp: run directory, logs, checkpoints,
// budget, champion protocol) and an algorithm (SBB, NEAT): the trainer calls
// generation() once per generation with a context through which the learner has its
// contestants played and scored, asks for the protocol, and tells the arena whom it
// dropped — in whatever order the algorithm needs.
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/play/contestants.hpp"
#include "evolve/training/arena.hpp"

namespace testbed::run {

class GenerationContext {
 public:
  virtual ~GenerationContext() = default;
  virtual int level() const = 0;
  virtual int generation() const = 0;
  // Plays and scores the contestants (counted in the run's games, decisions, time).
  virtual const Evaluation& evaluate(const Contestants& who) = 0;
  // Games the learner played itself (online learners): counted likewise, and scored as
  // contestant `id` with their mean reward.
  virtual const Evaluation& played(Id id, const std::vector<Outcome>& outcomes) = 0;
  // Whether this generation ends its level, or the run (the budget counts after evaluate).
  virtual bool last_of_level() const = 0;
  virtual bool final() const = 0;
  // The learner is done (Sarsa converged): this generation ends the run.
  virtual void finish_run() = 0;
  // Runs the champion protocol if this generation is a reporting point.
  virtual void report(const Contestants& who) = 0;
  // The arena forgets these individuals (and, for the acrobot, replaces points).
  virtual void forget(const std::vector<Id>& removed) = 0;
  // Random stream for the learner's own draws at this generation.
  virtual Rng stream(std::uint64_t purpose) const = 0;
};

class Learner {
 public:
  virtual ~Learner() = default;
  // A fresh run (SBB seeds its bid-profile archive from a few random-policy episodes).
  virtual void start() = 0;
  // One generation; returns the algorithm's own fields for the generation log.
  virtual Json generation(GenerationContext& ctx) = 0;
  // The level just finished; the next one starts (SBB freezes its library).
  // One-level learners never get here (train.levels is 1 for them).
  virtual void next_level() { throw std::logic_error("this learner has one level"); }
  // Writes individual `id` of the current population as a standalone policy file.
  virtual void save_policy(Id id, const std::filesystem::path& file,
                           const Json& training) const = 0;
  virtual Json save() const = 0;
  virtual void load(const Json& state, std::string_view source) = 0;
};

}  // namespace testbed::run
