#include "trajectory/doublepole.hpp"

#include <cmath>

#include "core/error.hpp"
#include "trajectory/file.hpp"

namespace testbed::doublepole {

namespace {
constexpr const char* kColumns[] = {"t", "x", "theta1", "theta2", "force"};
}  // namespace

using trajectory::boolean_field;
using trajectory::decisions_field;
using trajectory::finite_field;
using trajectory::read_frames;
using trajectory::string_field;

Json to_json(const DoublePoleTrajectory& t) {
  Json frames = Json::array();
  for (const auto& f : t.frames) frames.push_back({f.t, f.x, f.theta1, f.theta2, f.force});
  return trajectory::frame_table_file("doublepole",
                                      Json{{"engine", t.engine},
                                           {"policy", t.policy},
                                           {"velocities", t.velocities},
                                           {"pole1_half_m", t.pole1_half},
                                           {"pole2_half_m", t.pole2_half},
                                           {"track_limit_m", t.track_limit_m},
                                           {"failure_angle_rad", t.failure_angle},
                                           {"force_n", t.force_n},
                                           {"decision_interval_s", t.decision_interval_s},
                                           {"balanced", t.balanced}},
                                      t.decisions, kColumns, std::move(frames));
}

DoublePoleTrajectory doublepole_trajectory_from_json(const Json& doc, std::string_view source) {
  trajectory::check_file_header(doc, "doublepole", source);
  DoublePoleTrajectory t;
  t.engine = string_field(doc, "engine", source);
  t.policy = string_field(doc, "policy", source);
  t.velocities = boolean_field(doc, "velocities", source);
  // Wide bounds around the benchmark's 0.5 m, 0.05 m, 2.4 m, 0.628 rad, 10 N and 0.02 s.
  t.pole1_half = finite_field(doc, "pole1_half_m", source, 1e-3, 100);
  t.pole2_half = finite_field(doc, "pole2_half_m", source, 1e-3, 100);
  t.track_limit_m = finite_field(doc, "track_limit_m", source, 0.1, 100);
  t.failure_angle = finite_field(doc, "failure_angle_rad", source, 1e-3, 3.14159);
  t.force_n = finite_field(doc, "force_n", source, 1e-3, 1000);
  t.decision_interval_s = finite_field(doc, "decision_interval_s", source, 1e-6, 10);
  t.balanced = boolean_field(doc, "balanced", source);
  t.decisions = decisions_field(doc, source);
  const auto rows = read_frames(doc, source, kColumns, t.decisions);
  t.frames.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double>& v = rows[i];
    if (std::abs(v[4]) > t.force_n)
      json_error(source, "frame " + std::to_string(i) + ": |force| must be at most force_n");
    t.frames.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  return t;
}

void save_trajectory(const std::filesystem::path& path, const DoublePoleTrajectory& t) {
  write_json_file(path, to_json(t));
}

DoublePoleTrajectory load_doublepole_trajectory(const std::filesystem::path& path) {
  return doublepole_trajectory_from_json(read_json_file(path), path.string());
}

}  // namespace testbed::doublepole
