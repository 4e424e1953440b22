#pragma once
// The keeper state variables of the framework ([FW] keeperStateVars, spec section 5), in
// its order, from one keeper's view: 4K + 2T - 3 values (13 for 3v2). Distances in metres;
// the K - 1 angles in radians (the framework's degrees converted once, per the SI rule).
#include <array>
#include <span>
#include <vector>

#include "sims/keepaway/params.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/task.hpp"

namespace testbed::keepaway {

inline constexpr int kMaxStateVars = 4 * kMaxKeepers + 2 * kMaxTakers - 3;

// Other keepers sorted by distance from the viewing keeper (ties by id): the pass
// targets, action a >= 1 passing to sorted[a - 1].
std::array<int, kMaxKeepers> teammates_by_distance(const View& v, const Params& p);

// The keeper the view believes nearest the ball (the viewer on ties): [FW]
// keeperStateVars' "PB", from whose place the state is seen.
int keeper_nearest_ball(const View& v, const Params& p);

// Writes num_state_vars() values into `out`, seen from keeper_nearest_ball (the
// framework's order: that keeper, then the others by their distance from it).
void keeper_state(const View& v, const Params& p, std::span<double> out);

// The largest angle keeper_state writes: 180 degrees in radians, rounded as it rounds them.
inline constexpr double kMaxStateAngle = 180.0 * kDegToRad;

// Distances from 0 up, unbounded (players may leave the region and beliefs are noisy);
// the angles in [0, kMaxStateAngle].
ObservationBounds state_bounds(const Params& p);

// Index of each group in the state vector, for policies that read it.
struct StateLayout {
  int dist_to_center = 0;        // 1
  int dist_to_teammates = 1;     // K - 1
  int dist_to_takers;            // T
  int teammate_to_center;        // K - 1
  int taker_to_center;           // T
  int teammate_min_taker_dist;   // K - 1
  int teammate_min_taker_angle;  // K - 1 (radians)
  explicit StateLayout(const Params& p);
};

// The framework learner's tile widths per state variable ([FW] WorldModel::
// keeperStateRangesAndResolutions, spec section 5), with its integer divisions (2 or 3 m)
// and the angle width of 10 degrees in radians. The framework requires K >= 3, T >= 2;
// for fewer, the divisions by K - 2 and T - 1 are taken as 0.
std::vector<double> tile_widths(const Params& p);

// The keeper-only end state of specs/sbb.md section 9.4 (2K - 1 values) from keeper
// `origin`: dist(K, C), dist(K, Ki) for the others sorted by distance, dist(Ki, C).
void end_state(const View& truth_view_of_origin, const Params& p, std::span<double> out);

}  // namespace testbed::keepaway
