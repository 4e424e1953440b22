#pragma once
// What an environment and a vector environment both show of the task they play: its
// config keys with the values used, and the shape of its observations and actions.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "options.hpp"
#include "sims/task.hpp"

namespace testbed::python {

namespace py = pybind11;

class TaskView {
 public:
  TaskView(const std::string& task, const py::dict& options, const std::string& where)
      : task_(make_task(task, options, where, resolved_)) {}
  int observation_size() const { return task_->observation_size(); }
  // (low, high) arrays, for the Box spaces: infinite where the task knows no limit.
  py::tuple observation_bounds() const {
    const ObservationBounds b = task_->observation_bounds();
    return py::make_tuple(to_array(b.low), to_array(b.high));
  }
  int num_actions() const { return task_->num_actions(); }
  const py::dict& options() const { return resolved_; }

 protected:
  const Task& task() const { return *task_; }

 private:
  py::dict resolved_;  // filled by make_task, so declared before task_
  std::unique_ptr<Task> task_;
};

}  // namespace testbed::python
