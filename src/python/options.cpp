#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <variant>

#include "acrobot_v1.hpp"

namespace testbed::python {

namespace {

// A TOML value for Config::set, from a Python keyword argument's value.
std::string toml_value(const std::string& key, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return std::to_string(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) {
    const double x = value.cast<double>();
    if (!std::isfinite(x)) throw py::value_error(key + ": " + std::to_string(x) + " is not finite");
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    std::string text = buf;
    if (text.find_first_of(".en") == std::string::npos) text += ".0";  // TOML: a float
    return text;
  }
  if (py::isinstance<py::str>(value)) {
    std::string out = "\"";
    for (const char c : value.cast<std::string>()) {
      if (c == '"' || c == '\\') out += '\\';
      if (static_cast<unsigned char>(c) < 0x20)
        throw py::value_error(key + ": control characters are not allowed in a value");
      out += c;
    }
    return out + "\"";
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    for (const py::handle item : value) out += (out.size() > 1 ? ", " : "") + toml_value(key, item);
    return out + "]";
  }
  throw py::type_error(key + ": a value must be a bool, int, float, str or a list of them, not " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

}  // namespace

void apply_options(Config& config, const py::dict& options, const std::string& where) {
  for (const auto& [k, v] : options) {
    const std::string key = py::str(k);
    config.set(key + "=" + toml_value(key, v), where + ": " + key);
  }
}

Config config_of(const py::dict& options, const std::string& where) {
  Config config = Config::parse("", where);
  apply_options(config, options, where);
  return config;
}

const TaskInfo& task_info(const std::string& name) {
  const TaskInfo* info = find_task(name);
  if (info == nullptr)
    throw py::value_error("unknown task '" + name + "' (allowed: " + task_names() + ")");
  return *info;
}

py::array_t<double> to_array(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

std::unique_ptr<Task> make_task(const std::string& name, const py::dict& options,
                                const std::string& where, py::dict& resolved) {
  if (name == kAcrobotV1) {  // Gymnasium's rules, not a task of the registry: no keys
    if (!options.empty()) throw py::type_error(where + " takes no keyword arguments");
    return std::make_unique<AcrobotV1Task>();
  }
  const TaskInfo& info = task_info(name);
  const Config config = config_of(options, where);
  ConfigReader reader(config);
  std::unique_ptr<Task> task = info.make_task(reader);
  reader.finish();
  resolved = to_dict(reader.resolved());
  return task;
}

py::dict to_dict(const std::map<std::string, ConfigReader::Value>& values) {
  py::dict out;
  for (const auto& [key, value] : values)
    std::visit([&](const auto& v) { out[py::str(key)] = v; }, value);
  return out;
}

}  // namespace testbed::python
