#include "trajectory/acrobot.hpp"

#include <cmath>

#include "core/error.hpp"
#include "trajectory/task_ids.hpp"

namespace testbed::acrobot {

namespace {
constexpr const char* kColumns[] = {"t", "theta1", "theta2", "dtheta1", "dtheta2", "torque"};

double finite_number(const Json& obj, const char* key, std::string_view source, double lo,
                     double hi) {
  return json_number(json_field(obj, key, source), source, std::string("key '") + key + "'", lo,
                     hi);
}
}  // namespace

Json to_json(const AcrobotTrajectory& t) {
  Json frames = Json::array();
  for (const auto& f : t.frames) {
    frames.push_back({f.t, f.theta1, f.theta2, f.dtheta1, f.dtheta2, f.torque});
  }
  return Json{{"format", kTrajectoryFormat},
              {"version", kTrajectoryVersion},
              {"task", "acrobot"},
              {"task_id", std::string(kAcrobotTaskId)},
              {"provenance", provenance()},
              {"case", t.case_id},
              {"engine", t.engine},
              {"policy", t.policy},
              {"l1", t.l1},
              {"l2", t.l2},
              {"lc", t.lc},
              {"decision_interval_s", t.decision_interval_s},
              {"reached", t.reached},
              {"decisions", t.decisions},
              {"columns", kColumns},
              {"frames", std::move(frames)}};
}

AcrobotTrajectory acrobot_trajectory_from_json(const Json& doc, std::string_view source) {
  check_format(doc, kTrajectoryFormat, kTrajectoryVersion, source);
  const Json& task = json_field(doc, "task", source);
  if (task != "acrobot")
    json_error(source, "key 'task' must be \"acrobot\" for an acrobot trajectory");
  read_task_id(doc, "acrobot", source);
  AcrobotTrajectory t;
  const Json& c = json_field(doc, "case", source);
  if (!c.is_number_integer() || c.get<int>() < 0 || c.get<int>() > 2) {
    json_error(source, "key 'case' must be 0 (custom), 1 or 2");
  }
  t.case_id = c.get<int>();
  for (auto [key, dest] : {std::pair{"engine", &t.engine}, std::pair{"policy", &t.policy}}) {
    const Json& v = json_field(doc, key, source);
    if (!v.is_string()) json_error(source, std::string("key '") + key + "' must be a string");
    *dest = v.get<std::string>();
  }
  t.l1 = finite_number(doc, "l1", source, 1e-3, 1e3);
  t.l2 = finite_number(doc, "l2", source, 1e-3, 1e3);
  t.lc = finite_number(doc, "lc", source, 0.0, 1e3);
  t.decision_interval_s = finite_number(doc, "decision_interval_s", source, 1e-6, 1e3);
  const Json& reached = json_field(doc, "reached", source);
  if (!reached.is_boolean()) json_error(source, "key 'reached' must be true or false");
  t.reached = reached.get<bool>();
  const Json& decisions = json_field(doc, "decisions", source);
  if (!decisions.is_number_integer() || decisions.get<long long>() < 0 ||
      decisions.get<long long>() > 100000000) {
    json_error(source, "key 'decisions' must be a non-negative integer");
  }
  t.decisions = decisions.get<int>();
  if (json_field(doc, "columns", source) != Json(kColumns)) {
    json_error(source,
               "key 'columns' must be [\"t\", \"theta1\", \"theta2\", \"dtheta1\", \"dtheta2\", "
               "\"torque\"]");
  }
  const Json& frames = json_field(doc, "frames", source);
  if (!frames.is_array()) json_error(source, "key 'frames' must be an array");
  if (frames.size() != static_cast<std::size_t>(t.decisions) + 1) {
    json_error(source, "key 'frames' must hold decisions + 1 = " + std::to_string(t.decisions + 1) +
                           " frames (has " + std::to_string(frames.size()) + ")");
  }
  t.frames.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Json& f = frames[i];
    const std::string where = "frame " + std::to_string(i);
    if (!f.is_array() || f.size() != 6)
      json_error(source, where + " must be an array of 6 numbers");
    double v[6];
    for (int k = 0; k < 6; ++k) {
      if (!f[k].is_number() || !std::isfinite(f[k].get<double>())) {
        json_error(source, where + ": '" + kColumns[k] + "' must be a finite number");
      }
      v[k] = f[k].get<double>();
    }
    if (i > 0 && !(v[0] > t.frames.back().t)) json_error(source, where + ": times must increase");
    if (v[5] != -1.0 && v[5] != 0.0 && v[5] != 1.0)
      json_error(source, where + ": torque must be -1, 0 or 1");
    t.frames.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return t;
}

void save_trajectory(const std::filesystem::path& path, const AcrobotTrajectory& t) {
  write_json_file(path, to_json(t));
}

AcrobotTrajectory load_acrobot_trajectory(const std::filesystem::path& path) {
  return acrobot_trajectory_from_json(read_json_file(path), path.string());
}

}  // namespace testbed::acrobot
