#include "trajectory/acrobot.hpp"

#include "trajectory/fields.hpp"

namespace testbed::acrobot {

namespace {
using T = AcrobotTrajectory;
using F = AcrobotFrame;

const trajectory::Field<T> kFields[] = {
    {"case", &T::case_id, 0, 2},  // 0 is a custom geometry
    {"engine", &T::engine},
    {"policy", &T::policy},
    {"l1", &T::l1, 1e-3, 1e3},
    {"l2", &T::l2, 1e-3, 1e3},
    {"lc", &T::lc, 0.0, 1e3},
    {"decision_interval_s", &T::decision_interval_s, 1e-6, 1e3},
    {"reached", &T::reached},
};
const trajectory::Column<F> kColumns[] = {{"t", &F::t},           {"theta1", &F::theta1},
                                          {"theta2", &F::theta2}, {"dtheta1", &F::dtheta1},
                                          {"dtheta2", &F::dtheta2}, {"torque", &F::torque}};
const trajectory::FrameTable<T> kTable{
    "acrobot", kFields, kColumns, [](const T&, const F& f) -> const char* {
      return f.torque == -1.0 || f.torque == 0.0 || f.torque == 1.0 ? nullptr
                                                                     : "torque must be -1, 0 or 1";
    }};
}  // namespace

Json to_json(const AcrobotTrajectory& t) { return trajectory::frame_table_json(t, kTable); }

AcrobotTrajectory acrobot_trajectory_from_json(const Json& doc, std::string_view source) {
  return trajectory::read_frame_table(doc, source, kTable);
}

}  // namespace testbed::acrobot
