#pragma once
// N episodes of one task stepped together in C++, across threads, for Gymnasium's vector
// API with next-step autoreset: the step after an episode's end resets that environment
// (its action ignored, reward 0). Environment i plays the episodes i, i + N, i + 2N, ...
// of the seed (the random streams (seed, index) of `testbed keepaway eval --seed`), and
// an environment's step touches only its own episode, so results do not depend on the
// thread count or on which thread steps which environment.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/exclusive_use.hpp"
#include "task_view.hpp"
#include "sims/task.hpp"
#include "worker_pool.hpp"

namespace testbed::python {

namespace py = pybind11;

class VectorEnvironment : public TaskView {
 public:
  // `truncation_causes`: the end causes that are a time limit (Gymnasium's truncation).
  VectorEnvironment(const std::string& task, const py::dict& options, const std::string& where,
                    int num_envs, int threads, std::vector<std::string> truncation_causes);

  // Starts a new episode in every environment: with `restart`, each one's first of
  // `seed`, else each one's next; returns the (N, d) observations.
  py::array_t<double> reset(std::uint64_t seed, bool restart);
  // One action per environment; returns (observations, rewards as clock differences,
  // terminated, truncated, info). info holds per environment the episode index being
  // played, the deciding agent, "autoreset" (reset instead of stepped), and for one whose
  // episode ended at this step its end cause, decisions and simulated seconds.
  py::tuple step(const py::array_t<long long, py::array::c_style | py::array::forcecast>& actions);
  // The episode index each environment plays, its deciding agent and the episodes its
  // last reset skipped (over before their first decision): reset()'s info.
  py::dict info() const;

  void close();
  bool closed() const { return slots_.empty(); }
  int num_envs() const { return num_envs_; }

 private:
  struct Slot {
    std::unique_ptr<Episode> episode;
    std::uint64_t next = 0;   // the slot's next episode is next * N + i
    std::uint64_t index = 0;  // the episode being played
    double clock = 0.0;
    bool needs_reset = false;
    std::vector<std::uint64_t> skipped;  // episodes over before their first decision
    // Of the episode that ended at the last step:
    std::string end_cause;
    long long decisions = 0;
    double simulated_s = 0.0;
    bool truncated = false;
  };
  void start_episode(std::size_t i);
  py::dict indices_and_agents() const;
  void check_open() const;
  // Every call that touches the episodes: reset and step release the GIL while they run.
  ExclusiveUse::Hold enter() const { return use_.enter("this testbed vector environment"); }

  mutable ExclusiveUse use_;
  int num_envs_ = 0, threads_ = 1;
  std::uint64_t seed_ = 0;
  bool started_ = false;
  std::vector<std::string> truncation_causes_;
  std::vector<Slot> slots_;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace testbed::python
