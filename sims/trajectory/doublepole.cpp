#include "trajectory/doublepole.hpp"

#include <cmath>

#include "trajectory/fields.hpp"

namespace testbed::doublepole {

namespace {
using T = DoublePoleTrajectory;
using F = DoublePoleFrame;

// Wide bounds around the benchmark's 0.5 m, 0.05 m, 2.4 m, 0.628 rad, 10 N and 0.02 s.
const trajectory::Field<T> kFields[] = {
    {"engine", &T::engine},
    {"policy", &T::policy},
    {"velocities", &T::velocities},
    {"pole1_half_m", &T::pole1_half, 1e-3, 100},
    {"pole2_half_m", &T::pole2_half, 1e-3, 100},
    {"track_limit_m", &T::track_limit_m, 0.1, 100},
    {"failure_angle_rad", &T::failure_angle, 1e-3, 3.14159},
    {"force_n", &T::force_n, 1e-3, 1000},
    {"decision_interval_s", &T::decision_interval_s, 1e-6, 10},
    {"balanced", &T::balanced},
};
const trajectory::Column<F> kColumns[] = {{"t", &F::t},
                                          {"x", &F::x},
                                          {"theta1", &F::theta1},
                                          {"theta2", &F::theta2},
                                          {"force", &F::force}};
const trajectory::FrameTable<T> kTable{
    "doublepole", kFields, kColumns, [](const T& t, const F& f) -> const char* {
      return std::abs(f.force) <= t.force_n ? nullptr : "|force| must be at most force_n";
    }};
}  // namespace

Json to_json(const DoublePoleTrajectory& t) { return trajectory::frame_table_json(t, kTable); }

DoublePoleTrajectory doublepole_trajectory_from_json(const Json& doc, std::string_view source) {
  return trajectory::read_frame_table(doc, source, kTable);
}

}  // namespace testbed::doublepole
