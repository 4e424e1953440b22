#include "trajectory/acrobot.hpp"

#include "core/error.hpp"
#include "trajectory/file.hpp"

namespace testbed::acrobot {

namespace {
constexpr const char* kColumns[] = {"t", "theta1", "theta2", "dtheta1", "dtheta2", "torque"};
}  // namespace

using trajectory::boolean_field;
using trajectory::decisions_field;
using trajectory::finite_field;
using trajectory::read_frames;
using trajectory::string_field;

Json to_json(const AcrobotTrajectory& t) {
  Json frames = Json::array();
  for (const auto& f : t.frames) {
    frames.push_back({f.t, f.theta1, f.theta2, f.dtheta1, f.dtheta2, f.torque});
  }
  return trajectory::frame_table_file("acrobot",
                                      Json{{"case", t.case_id},
                                           {"engine", t.engine},
                                           {"policy", t.policy},
                                           {"l1", t.l1},
                                           {"l2", t.l2},
                                           {"lc", t.lc},
                                           {"decision_interval_s", t.decision_interval_s},
                                           {"reached", t.reached}},
                                      t.decisions, kColumns, std::move(frames));
}

AcrobotTrajectory acrobot_trajectory_from_json(const Json& doc, std::string_view source) {
  trajectory::check_file_header(doc, "acrobot", source);
  AcrobotTrajectory t;
  const Json& c = json_field(doc, "case", source);
  if (!c.is_number_integer() || c.get<int>() < 0 || c.get<int>() > 2) {
    json_error(source, "key 'case' must be 0 (custom), 1 or 2");
  }
  t.case_id = c.get<int>();
  t.engine = string_field(doc, "engine", source);
  t.policy = string_field(doc, "policy", source);
  t.l1 = finite_field(doc, "l1", source, 1e-3, 1e3);
  t.l2 = finite_field(doc, "l2", source, 1e-3, 1e3);
  t.lc = finite_field(doc, "lc", source, 0.0, 1e3);
  t.decision_interval_s = finite_field(doc, "decision_interval_s", source, 1e-6, 1e3);
  t.reached = boolean_field(doc, "reached", source);
  t.decisions = decisions_field(doc, source);
  const auto rows = read_frames(doc, source, kColumns, t.decisions);
  t.frames.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& v = rows[i];
    if (v[5] != -1.0 && v[5] != 0.0 && v[5] != 1.0)
      json_error(source, "frame " + std::to_string(i) + ": torque must be -1, 0 or 1");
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
