#pragma once
// From Python's keyword arguments to the task registry: the config they describe, the task
// a name means, and numpy arrays of the seam's observations.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <span>
#include <string>

#include "core/config.hpp"
#include "sims/task_registry.hpp"

namespace testbed::python {

namespace py = pybind11;

// The config `options` ({"keepaway.length": 25.0, ...}) describe; `where` names them in
// errors ("testbed.Keepaway"). A value that is no bool, int, float, str or list of them is a
// TypeError, a value the key does not allow a ValueError (when the task reads it).
Config config_of(const py::dict& options, const std::string& where);
// Sets `options` into `config`, after (and so over) what it holds.
void apply_options(Config& config, const py::dict& options, const std::string& where);

// The registered task called `name`, or a ValueError naming the allowed ones.
const TaskInfo& task_info(const std::string& name);

// The name of Gymnasium's Acrobot-v1 rules (acrobot_v1.hpp), which make_task knows
// besides the registry's tasks.
inline constexpr const char* kAcrobotV1 = "acrobot-v1";

// The task `options` describe, with every key it read and its value in `resolved`.
std::unique_ptr<Task> make_task(const std::string& name, const py::dict& options,
                                const std::string& where, py::dict& resolved);

py::array_t<double> to_array(std::span<const double> values);

// Config keys and values ({"keepaway.length": 20.0, ...}) as a Python dict.
py::dict to_dict(const std::map<std::string, ConfigReader::Value>& values);

}  // namespace testbed::python
