#include "vector_environment.hpp"

#include <pybind11/stl.h>

#include <algorithm>

#include "options.hpp"

namespace testbed::python {

VectorEnvironment::VectorEnvironment(const std::string& task, const py::dict& options,
                                     const std::string& where, int num_envs, int threads,
                                     std::vector<std::string> truncation_causes)
    : TaskView(task, options, where),
      num_envs_(num_envs),
      threads_(threads),
      truncation_causes_(std::move(truncation_causes)) {
  if (num_envs < 1 || num_envs > 100000)
    throw py::value_error("num_envs " + std::to_string(num_envs) + " (allowed: 1 to 100000)");
  if (threads < 1 || threads > 1024)
    throw py::value_error("threads " + std::to_string(threads) + " (allowed: 1 to 1024)");
  slots_.resize(static_cast<std::size_t>(num_envs));
  // Environments are handed out one at a time (resets and long decisions make them
  // uneven); each touches only its own slot, so which thread steps it changes nothing.
  pool_ = std::make_unique<WorkerPool>(std::min(threads, num_envs));
  for (Slot& s : slots_) s.episode = this->task().make_episode();
}

void VectorEnvironment::check_open() const {
  if (slots_.empty()) throw py::value_error("the vector environment is closed");
}

void VectorEnvironment::start_episode(std::size_t i) {
  Slot& s = slots_[i];
  s.skipped.clear();
  while (true) {
    s.index = s.next * static_cast<std::uint64_t>(num_envs_) + i;
    ++s.next;
    s.episode->reset({}, Rng::stream(seed_, {s.index}));
    if (!s.episode->done()) break;
    s.skipped.push_back(s.index);  // nothing to decide: as the single environment, skipped
  }
  s.clock = 0.0;
  s.needs_reset = false;
}

py::array_t<double> VectorEnvironment::reset(std::uint64_t seed, bool restart) {
  const auto hold = enter();
  check_open();
  seed_ = seed;
  if (restart)
    for (Slot& s : slots_) s.next = 0;
  const auto d = static_cast<py::ssize_t>(observation_size());
  py::array_t<double> obs({static_cast<py::ssize_t>(num_envs_), d});
  double* out = obs.mutable_data();
  {
    py::gil_scoped_release release;
    pool_->run(slots_.size(), [&](std::size_t i) {
      start_episode(i);
      const std::span<const double> o = slots_[i].episode->observation();
      std::copy(o.begin(), o.end(), out + i * static_cast<std::size_t>(d));
    });
  }
  started_ = true;
  return obs;
}

py::tuple VectorEnvironment::step(
    const py::array_t<long long, py::array::c_style | py::array::forcecast>& actions) {
  const auto hold = enter();
  check_open();
  if (!started_) throw py::value_error("step() before reset()");
  if (actions.ndim() != 1 || actions.shape(0) != num_envs_)
    throw py::value_error("actions must be one integer per environment, shape (" +
                          std::to_string(num_envs_) + ",)");
  const long long* a = actions.data();
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (!slots_[i].needs_reset && (a[i] < 0 || a[i] >= num_actions()))
      throw py::value_error("action " + std::to_string(a[i]) + " of environment " +
                            std::to_string(i) + " is out of range (allowed: 0 to " +
                            std::to_string(num_actions() - 1) + ")");
  const auto n = static_cast<py::ssize_t>(num_envs_);
  const auto d = static_cast<py::ssize_t>(observation_size());
  py::array_t<double> obs({n, d}), rewards(n);
  py::array_t<bool> terminated(n), truncated(n), autoreset(n);
  double* o = obs.mutable_data();
  double* r = rewards.mutable_data();
  bool* te = terminated.mutable_data();
  bool* tr = truncated.mutable_data();
  bool* ar = autoreset.mutable_data();
  {
    py::gil_scoped_release release;
    pool_->run(slots_.size(), [&](std::size_t i) {
      Slot& s = slots_[i];
      ar[i] = s.needs_reset;
      te[i] = tr[i] = false;
      if (s.needs_reset) {
        start_episode(i);
        r[i] = 0.0;
      } else {
        s.episode->step(static_cast<int>(a[i]));
        const double clock = s.episode->reward_clock();
        r[i] = clock - s.clock;
        s.clock = clock;
        if (s.episode->done()) {
          // Only an ended episode's outcome is built: keepaway's computes its end state.
          const Outcome out = s.episode->outcome();
          s.needs_reset = true;
          s.end_cause = out.end_cause;
          s.decisions = out.decisions;
          s.simulated_s = out.simulated_s;
          s.truncated = std::find(truncation_causes_.begin(), truncation_causes_.end(),
                                  out.end_cause) != truncation_causes_.end();
          tr[i] = s.truncated;
          te[i] = !s.truncated;
        }
      }
      const std::span<const double> ob = s.episode->observation();
      std::copy(ob.begin(), ob.end(), o + i * static_cast<std::size_t>(d));
    });
  }
  py::dict info = indices_and_agents();
  py::array_t<long long> decisions(n);
  py::array_t<double> simulated(n);
  py::array_t<bool> ended(n);
  py::list causes(n);
  const py::str none("");
  py::dict skipped;  // environment -> the episodes its autoreset skipped (rare)
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    const bool e = te[i] || tr[i];
    ended.mutable_data()[i] = e;
    decisions.mutable_data()[i] = e ? s.decisions : 0;
    simulated.mutable_data()[i] = e ? s.simulated_s : 0.0;
    causes[i] = e ? py::str(s.end_cause) : none;
    if (ar[i] && !s.skipped.empty()) skipped[py::int_(i)] = py::cast(s.skipped);
  }
  info["autoreset"] = autoreset;
  if (!skipped.empty()) info["skipped"] = skipped;
  // Gymnasium's vector info: a value per environment, and "_key" marking where it is set.
  info["end_cause"] = causes;
  info["decisions"] = decisions;
  info["simulated_s"] = simulated;
  info["_end_cause"] = ended;
  info["_decisions"] = ended;
  info["_simulated_s"] = ended;
  return py::make_tuple(obs, rewards, terminated, truncated, info);
}

py::dict VectorEnvironment::indices_and_agents() const {
  const auto n = static_cast<py::ssize_t>(num_envs_);
  py::array_t<std::uint64_t> index(n);
  py::array_t<int> agent(n);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    index.mutable_data()[i] = slots_[i].index;
    agent.mutable_data()[i] = slots_[i].episode->agent();
  }
  py::dict d;
  d["episode_index"] = index;
  d["agent"] = agent;
  return d;
}

py::dict VectorEnvironment::info() const {
  const auto hold = enter();
  check_open();
  py::dict d = indices_and_agents();
  py::list skipped;
  for (const Slot& s : slots_) skipped.append(py::cast(s.skipped));
  d["skipped"] = skipped;
  return d;
}

void VectorEnvironment::close() {
  const auto hold = enter();
  slots_.clear();
  pool_.reset();
}

}  // namespace testbed::python
