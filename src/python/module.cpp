// _testbed: the C++ side of `import testbed`. It binds the task seam (sims/task.hpp) through
// the task registry, so every registered task is an environment without code of its own
// here, and policy files through the learner registry. The Gymnasium API, spaces and the
// per-task keyword arguments are Python (src/python/testbed/).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "app/commands.hpp"
#include "app/task_commands.hpp"
#include "core/error.hpp"
#include "core/exclusive_use.hpp"
#include "core/rng.hpp"
#include "core/version.hpp"
#include "evolve/distribution/evaluate.hpp"
#include "evolve/play/policy_file.hpp"
#include "acrobot_v1.hpp"
#include "options.hpp"
#include "task_view.hpp"
#include "sims/task.hpp"
#include "sims/task_registry.hpp"
#include "trajectory/task_ids.hpp"
#include "vector_environment.hpp"

namespace py = pybind11;

namespace testbed::python {

namespace {

// One task's episodes, stepped from Python: the seam's Episode with the checks a caller
// from Python needs (an action in range, no step before reset or after the end or close).
class Environment : public TaskView {
 public:
  // `record`: keep a live recording for render() (the task's TaskCommands::record_live).
  // `float32`: observations as float32 arrays (the Python class's observation dtype).
  Environment(const std::string& task, const py::dict& options, const std::string& where,
              bool record, bool float32)
      : TaskView(task, options, where),
        episode_(this->task().make_episode()),
        id_(task_id(task)),
        float32_(float32) {
    if (const TaskInfo* info = find_task(task)) draw_start_ = info->draw_start;
    if (!record) return;
    if (task == kAcrobotV1) {  // Gymnasium's rules, drawn by the acrobot's scene
      live_ = record_acrobot_v1(*episode_);
      return;
    }
    const cli::TaskCommands* commands = cli::find_task_commands(task);
    if (commands == nullptr || commands->record_live == nullptr)
      throw py::value_error(where + ": render_mode 'rgb_array' is not available for this task");
    live_ = commands->record_live(*episode_);
  }

  // The state the episode shows now, drawn by the task's scene: (height, width, 3) uint8.
  py::array_t<std::uint8_t> render(int width, int height) const {
    const auto hold = enter();
    check_open();
    if (!live_) throw py::value_error("render(): the environment was made without render_mode");
    if (!started_) throw py::value_error("render() before reset()");
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
      throw py::value_error("render(): size " + std::to_string(width) + "x" +
                            std::to_string(height) + " (allowed: 16 to 8192 pixels a side)");
    render::Image image;
    {
      py::gil_scoped_release release;
      image = live_->latest_frame(width, height);
    }
    py::array_t<std::uint8_t> out(
        {static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width), py::ssize_t{3}});
    std::uint8_t* o = out.mutable_data();
    for (std::size_t p = 0; p < static_cast<std::size_t>(width) * height; ++p)
      for (int c = 0; c < 3; ++c) o[3 * p + c] = image.rgba[4 * p + c];
    return out;
  }

  double frame_rate() const {
    const auto hold = enter();
    return live_ ? live_->frame_rate() : 0.0;
  }

  // Episode `index` of `seed`: the random stream keepaway eval and training give it.
  // Returns (observation, done): a keepaway episode can end before its first decision.
  // `drawn`: from a start the task draws as training does, on the stream (seed, index, 1).
  py::tuple reset(std::uint64_t seed, std::uint64_t index, const std::vector<double>& start,
                  bool drawn) {
    const auto hold = enter();
    check_open();
    if (drawn) {
      if (draw_start_ == nullptr)
        throw py::value_error(
            "reset(): this task draws no random starts (options 'start': "
            "'drawn' is for the acrobot's point population)");
      Rng rng = Rng::stream(seed, {index, 1});
      episode_->reset(draw_start_(rng), Rng::stream(seed, {index}));
    } else {
      episode_->reset(start, Rng::stream(seed, {index}));
    }
    started_ = true;
    // Every task's reward clock starts at 0 with the episode, so the first step's reward
    // counts from the start (keepaway: the cycles before the first decision too).
    clock_ = 0.0;
    return py::make_tuple(observation(), episode_->done());
  }

  // Applies the action; returns (observation, clock difference, done, the agent that
  // decides next). The whole info() is built only when asked: keepaway's outcome computes
  // the end-state variables.
  py::tuple step(long long action) {
    const auto hold = enter();
    check_open();
    if (!started_) throw py::value_error("step() before reset()");
    if (episode_->done()) throw py::value_error("step() after the episode ended; call reset()");
    if (action < 0 || action >= episode_->num_actions())
      throw py::value_error("action " + std::to_string(action) +
                            " is out of range (allowed: 0 to " +
                            std::to_string(episode_->num_actions() - 1) + ")");
    episode_->step(static_cast<int>(action));
    const double clock = episode_->reward_clock();
    const double delta = clock - clock_;
    clock_ = clock;
    return py::make_tuple(observation(), delta, episode_->done(), episode_->agent());
  }

  py::dict info() const {
    const auto hold = enter();
    check_open();
    const Outcome o = episode_->outcome();
    py::dict d;
    d["decisions"] = o.decisions;
    d["simulated_s"] = o.simulated_s;
    d["agent"] = episode_->agent();
    d["clock"] = episode_->reward_clock();
    d["end_cause"] = o.end_cause;
    d["episode_reward"] = o.reward;
    d["success"] = o.success;
    d["terminal_state"] = to_array(o.terminal_state);
    return d;
  }

  void close() {
    const auto hold = enter();
    live_.reset();
    episode_.reset();
  }
  bool closed() const { return episode_ == nullptr; }
  const std::string& id() const { return id_; }

 private:
  void check_open() const {
    if (!episode_) throw py::value_error("the environment is closed");
  }
  // float32 observations (Acrobot-v1's, as Gymnasium's) made here, which spares the Python
  // step a conversion and an array.
  py::array observation() const {
    const auto obs = episode_->observation();
    if (!float32_) return to_array(obs);
    py::array_t<float> out(static_cast<py::ssize_t>(obs.size()));
    std::transform(obs.begin(), obs.end(), out.mutable_data(),
                   [](double x) { return static_cast<float>(x); });
    return out;
  }
  // Every call that touches the episode: render releases the GIL while it draws.
  ExclusiveUse::Hold enter() const { return use_.enter("this testbed environment"); }

  mutable ExclusiveUse use_;
  std::unique_ptr<Episode> episode_;
  std::unique_ptr<cli::LiveRecording> live_;  // records episode_; released before it
  std::string id_;
  bool float32_ = false;
  std::vector<double> (*draw_start_)(Rng& rng) = nullptr;  // the registry's, if any
  bool started_ = false;
  double clock_ = 0.0;
};

// A policy file's policy, deciding from observations given by Python.
class LoadedPolicy {
 public:
  explicit LoadedPolicy(const std::string& path) : path_(path), file_(read_policy_file(path)) {
    policy_ = file_.make_policy();
  }
  int act(const py::array_t<double, py::array::c_style | py::array::forcecast>& obs) {
    check_shape(obs);
    return policy_->act(std::span<const double>(obs.data(), static_cast<std::size_t>(obs.size())));
  }
  // The action and what the learner says made it (the lines `testbed eval --trace`
  // prints for a decision), from a traced twin of the policy with its own state.
  py::tuple trace(const py::array_t<double, py::array::c_style | py::array::forcecast>& obs) {
    check_shape(obs);
    if (!traced_) traced_ = file_.policy->make_traced_policy();
    // The traced policy prints to stdout: its lines are caught in a temporary file.
    std::fflush(stdout);
    std::FILE* caught = std::tmpfile();
    if (caught == nullptr) throw std::runtime_error("trace(): no temporary file");
    const int saved = ::dup(1);
    ::dup2(::fileno(caught), 1);
    int action = 0;
    try {
      action =
          traced_->act(std::span<const double>(obs.data(), static_cast<std::size_t>(obs.size())));
    } catch (...) {
      std::fflush(stdout);
      ::dup2(saved, 1);
      ::close(saved);
      std::fclose(caught);
      throw;
    }
    std::fflush(stdout);
    ::dup2(saved, 1);
    ::close(saved);
    std::string text;
    std::rewind(caught);
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, caught)) > 0;) text.append(buf, n);
    std::fclose(caught);
    return py::make_tuple(action, text);
  }
  const PolicyFile& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  void check_shape(const py::array& obs) const {
    if (obs.ndim() != 1 || obs.shape(0) != file_.observation_size)
      throw py::value_error("observation of shape " + shape_of(obs) + "; the policy takes (" +
                            std::to_string(file_.observation_size) + ",)");
  }
  static std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += std::to_string(a.shape(i)) + ",";
    return s + ")";
  }
  std::string path_;
  PolicyFile file_;
  std::unique_ptr<Policy> policy_, traced_;
};

// Episodes of the policy on its task (or `task`), set up from the policy's training keys
// and then `options`, as `testbed keepaway eval --policy FILE` plays them: episode i on the
// stream (seed, i), on `threads` threads, the same outcomes for any thread count.
py::list evaluate(const LoadedPolicy& policy, const std::string& task, const py::dict& options,
                  const std::string& where, std::size_t episodes, std::uint64_t seed, int threads) {
  if (episodes < 1 || episodes > 100000000)
    throw py::value_error("episodes " + std::to_string(episodes) + " (allowed: 1 to 100000000)");
  if (threads < 1 || threads > 1024)
    throw py::value_error("threads " + std::to_string(threads) + " (allowed: 1 to 1024)");
  const PolicyFile& file = policy.file();
  const TaskInfo& info = task_info(task);
  Config config = Config::parse("", where);
  for (const auto& [assignment, source] : training_task_keys(file, policy.path(), task))
    config.set(assignment, source);
  apply_options(config, options, where);
  ConfigReader reader(config);
  const std::unique_ptr<Task> t = info.make_task(reader);
  reader.finish();
  check_policy_fits(file, policy.path(), task, t->observation_size(), t->num_actions());
  std::vector<Outcome> outcomes;
  {
    py::gil_scoped_release release;
    outcomes = evaluate_episodes(
        *t, [&](std::size_t) { return file.make_policy(); }, episodes, seed, threads);
  }
  py::list out;
  for (const Outcome& o : outcomes) {
    py::dict d;
    d["reward"] = o.reward;
    d["decisions"] = o.decisions;
    d["simulated_s"] = o.simulated_s;
    d["success"] = o.success;
    d["end_cause"] = o.end_cause;
    d["terminal_state"] = to_array(o.terminal_state);
    out.append(d);
  }
  return out;
}

// `testbed train ARGS...` in this process, with Python's SIGINT and SIGTERM handlers put
// back afterwards (training takes them to stop at the next generation and checkpoint).
int train(const std::vector<std::string>& args) {
  const auto previous_int = std::signal(SIGINT, SIG_DFL);
  const auto previous_term = std::signal(SIGTERM, SIG_DFL);
  int code = 0;
  {
    py::gil_scoped_release release;
    try {
      code = cli::train_command(args, nullptr);
    } catch (...) {
      std::signal(SIGINT, previous_int);
      std::signal(SIGTERM, previous_term);
      throw;
    }
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  return code;
}

py::list tasks() {
  py::list out;
  for (const TaskInfo* t : registered_tasks()) {
    py::dict d;
    d["name"] = std::string(t->name);
    d["id"] = std::string(t->id);
    d["summary"] = std::string(t->summary);
    d["options"] = to_dict(task_defaults(*t));
    py::dict sets;
    if (t->start_sets) {
      for (const StartSet& set : t->start_sets()) {
        const auto n = static_cast<py::ssize_t>(set.starts.size());
        const auto width = static_cast<py::ssize_t>(set.starts.front().size());
        py::array_t<double> starts({n, width});
        for (py::ssize_t i = 0; i < n; ++i)
          std::copy(set.starts[i].begin(), set.starts[i].end(), starts.mutable_data(i, 0));
        sets[py::str(set.name)] = py::make_tuple(set.about, starts);
      }
    }
    d["start_sets"] = sets;
    out.append(d);
  }
  return out;
}

}  // namespace

}  // namespace testbed::python

PYBIND11_MODULE(_testbed, m) {
  using namespace testbed::python;
  m.doc() = "The testbed's C++ simulators: the task registry's tasks and policy files";
  m.attr("__version__") = std::string(testbed::version());
  // Bad input from Python is a ValueError naming what is wrong, as the CLI's exit 2.
  py::register_exception<testbed::UserError>(m, "TestbedError", PyExc_ValueError);

  m.def("evaluate", &evaluate, py::arg("policy"), py::arg("task"), py::arg("options"),
        py::arg("where"), py::arg("episodes"), py::arg("seed"), py::arg("threads"));
  m.def("train", &train, py::arg("args"), "testbed train ARGS in this process; the exit code");
  m.def("tasks", &tasks, "Every registered task: name, id, summary and config keys with defaults");

  py::class_<TaskView>(m, "TaskView")
      .def_property_readonly("observation_size", &TaskView::observation_size)
      .def_property_readonly("observation_bounds", &TaskView::observation_bounds)
      .def_property_readonly("num_actions", &TaskView::num_actions)
      .def_property_readonly("options", &TaskView::options);

  py::class_<Environment, TaskView>(m, "Environment")
      .def(py::init<const std::string&, const py::dict&, const std::string&, bool, bool>(),
           py::arg("task"), py::arg("options"), py::arg("where"), py::arg("record") = false,
           py::arg("float32") = false)
      .def("render", &Environment::render, py::arg("width"), py::arg("height"))
      .def_property_readonly("frame_rate", &Environment::frame_rate)
      .def("reset", &Environment::reset, py::arg("seed"), py::arg("index"), py::arg("start"),
           py::arg("drawn") = false)
      .def("step", &Environment::step, py::arg("action"))
      .def("info", &Environment::info)
      .def("close", &Environment::close)
      .def_property_readonly("closed", &Environment::closed)
      .def_property_readonly("task_id", &Environment::id);

  py::class_<VectorEnvironment, TaskView>(m, "VectorEnvironment")
      .def(py::init<const std::string&, const py::dict&, const std::string&, int, int,
                    std::vector<std::string>>(),
           py::arg("task"), py::arg("options"), py::arg("where"), py::arg("num_envs"),
           py::arg("threads"), py::arg("truncation_causes"))
      .def("reset", &VectorEnvironment::reset, py::arg("seed"), py::arg("restart"))
      .def("step", &VectorEnvironment::step, py::arg("actions"))
      .def("info", &VectorEnvironment::info)
      .def("close", &VectorEnvironment::close)
      .def_property_readonly("closed", &VectorEnvironment::closed)
      .def_property_readonly("num_envs", &VectorEnvironment::num_envs);

  py::class_<LoadedPolicy>(m, "Policy")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("act", &LoadedPolicy::act, py::arg("observation"))
      .def("trace", &LoadedPolicy::trace, py::arg("observation"))
      .def_property_readonly("path", &LoadedPolicy::path)
      .def_property_readonly("task", [](const LoadedPolicy& p) { return p.file().task; })
      .def_property_readonly("task_id", [](const LoadedPolicy& p) { return p.file().task_id; })
      .def_property_readonly("algorithm", [](const LoadedPolicy& p) { return p.file().algorithm; })
      .def_property_readonly("observation_size",
                             [](const LoadedPolicy& p) { return p.file().observation_size; })
      .def_property_readonly("num_actions",
                             [](const LoadedPolicy& p) { return p.file().num_actions; });
}
