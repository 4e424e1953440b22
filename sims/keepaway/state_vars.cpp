#include "sims/keepaway/state_vars.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::keepaway {

namespace {
const Vec2 kCenter{0.0, 0.0};

// Unsigned angle at `at` between a and b, radians in [0, pi].
double angle_at(Vec2 at, Vec2 a, Vec2 b) {
  return std::abs(norm_deg((a - at).dir_deg() - (b - at).dir_deg())) * kDegToRad;
}

// [FW] sortClosestTo: an exchange sort, which is not stable: players at the same distance
// (the symmetric start places them so) can come out in either order, and the framework's
// order is the one its state and its pass targets take.
template <std::size_t N>
void sort_by_distance(std::array<int, N>& ids, int count, const View& v, Vec2 from) {
  std::array<double, N> dist{};
  for (int i = 0; i < count; ++i)
    dist[static_cast<std::size_t>(i)] =
        v.players[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])].pos.dist(from);
  for (int i = 0; i + 1 < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      if (dist[b] < dist[a]) {
        std::swap(ids[a], ids[b]);
        std::swap(dist[a], dist[b]);
      }
    }
  }
}

// All keepers sorted by distance from keeper `from` as [FW] sorts them (itself first, at
// distance 0), then without it: the others in that order.
std::array<int, kMaxKeepers> others_by_distance(const View& v, const Params& p, int from) {
  std::array<int, kMaxKeepers> ids{};
  for (int k = 0; k < p.keepers; ++k) ids[static_cast<std::size_t>(k)] = k;
  sort_by_distance(ids, p.keepers, v, v.players[static_cast<std::size_t>(from)].pos);
  std::rotate(ids.begin(), ids.begin() + 1, ids.begin() + p.keepers);
  return ids;
}
}  // namespace

int keeper_nearest_ball(const View& v, const Params& p) {
  int best = v.self;
  double best_dist = v.pos.dist(v.ball.pos);
  for (int k = 0; k < p.keepers; ++k) {
    const double d = v.players[static_cast<std::size_t>(k)].pos.dist(v.ball.pos);
    if (k != v.self && d < best_dist) {
      best_dist = d;
      best = k;
    }
  }
  return best;
}

StateLayout::StateLayout(const Params& p)
    : dist_to_takers(p.keepers),
      teammate_to_center(p.keepers + p.takers),
      taker_to_center(2 * p.keepers - 1 + p.takers),
      teammate_min_taker_dist(2 * p.keepers - 1 + 2 * p.takers),
      teammate_min_taker_angle(3 * p.keepers - 2 + 2 * p.takers) {}

std::array<int, kMaxKeepers> teammates_by_distance(const View& v, const Params& p) {
  return others_by_distance(v, p, v.self);
}

void keeper_state(const View& v, const Params& p, std::span<double> out) {
  // [FW] keeperStateVars: seen from the keeper nearest the ball (usually the one deciding).
  const int holder = keeper_nearest_ball(v, p);
  auto pos = [&](int id) {
    return id == v.self ? v.pos : v.players[static_cast<std::size_t>(id)].pos;
  };
  const Vec2 from = pos(holder);
  const std::array<int, kMaxKeepers> mates = others_by_distance(v, p, holder);
  std::array<int, kMaxTakers> takers{};
  for (int t = 0; t < p.takers; ++t) takers[static_cast<std::size_t>(t)] = p.keepers + t;
  sort_by_distance(takers, p.takers, v, from);
  const int K = p.keepers, T = p.takers;
  std::size_t i = 0;
  out[i++] = from.dist(kCenter);
  for (int k = 0; k < K - 1; ++k) out[i++] = from.dist(pos(mates[k]));
  for (int t = 0; t < T; ++t) out[i++] = from.dist(pos(takers[t]));
  for (int k = 0; k < K - 1; ++k) out[i++] = pos(mates[k]).dist(kCenter);
  for (int t = 0; t < T; ++t) out[i++] = pos(takers[t]).dist(kCenter);
  for (int k = 0; k < K - 1; ++k) {
    double best = 1e300;
    for (int t = 0; t < T; ++t) best = std::min(best, pos(mates[k]).dist(pos(takers[t])));
    out[i++] = best;
  }
  for (int k = 0; k < K - 1; ++k) {
    double best = 1e300;
    for (int t = 0; t < T; ++t)
      best = std::min(best, angle_at(from, pos(mates[k]), pos(takers[t])));
    out[i++] = best;
  }
}

void end_state(const View& v, const Params& p, std::span<double> out) {
  const auto mates = teammates_by_distance(v, p);
  auto pos = [&](int id) { return v.players[static_cast<std::size_t>(id)].pos; };
  std::size_t i = 0;
  out[i++] = v.pos.dist(kCenter);
  for (int k = 0; k < p.keepers - 1; ++k) out[i++] = v.pos.dist(pos(mates[k]));
  for (int k = 0; k < p.keepers - 1; ++k) out[i++] = pos(mates[k]).dist(kCenter);
}

ObservationBounds state_bounds(const Params& p) {
  ObservationBounds b = ObservationBounds::open(p.num_state_vars());
  std::fill(b.low.begin(), b.low.end(), 0.0);
  const auto angles = b.high.begin() + StateLayout(p).teammate_min_taker_angle;
  std::fill(angles, angles + (p.keepers - 1), kMaxStateAngle);
  return b;
}

std::vector<double> tile_widths(const Params& p) {
  const int k = p.keepers, t = p.takers;
  // C++ integer division, truncating toward zero as the framework's does.
  auto div = [](int a, int b) { return b == 0 ? 0 : a / b; };
  std::vector<double> w;
  w.push_back(2.0);                                                  // dist(K1, C)
  for (int i = 1; i < k; ++i) w.push_back(2.0 + div(i - 1, k - 2));  // dist(K1, Ki)
  for (int i = 0; i < t; ++i) w.push_back(3.0 + div(i - 1, t - 1));  // dist(K1, Tj)
  for (int i = 1; i < k; ++i) w.push_back(2.0 + div(i - 1, k - 2));  // dist(Ki, C)
  for (int i = 0; i < t; ++i) w.push_back(3.0);                      // dist(Tj, C)
  for (int i = 1; i < k; ++i) w.push_back(4.0);                      // min dist(Ki, Tj)
  for (int i = 1; i < k; ++i) w.push_back(10.0 * kPi / 180.0);       // min angle, radians
  return w;
}

}  // namespace testbed::keepaway
