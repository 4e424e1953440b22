#include "sims/keepaway/transition_replay.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/rng.hpp"
#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {

namespace {

constexpr double kPosHalf = 0.5e-4;       // m, m/cycle: half of the log's 1e-4
constexpr double kAngleHalf = 0.5e-3;     // degrees: half of the log's 1e-3
constexpr double kFloatSlack = 4e-6;      // m: Box2D's single-precision positions near 10 m
constexpr unsigned kBallCollide = 0x400;  // rcssserver types.h, a player's state flags
constexpr unsigned kPlayerCollide = 0x800;

// One object's state as the comparison sees it: x, y, vx, vy, body (players only).
using State = std::array<double, 5>;
constexpr const char* kQuantity[5] = {"x", "y", "vx", "vy", "body"};

struct Outcome {
  std::vector<State> objects;  // players, then the ball
  std::vector<Vec2> moved;     // after the move, before the overlap rule
  std::vector<char> collided;
  std::vector<char> kicked;  // per player: our World accepted the kick
};

class Stepper {
 public:
  explicit Stepper(const Params& params) : params_(quiet(params)), world_(params_) {}

  // The inputs: per object 5 numbers (the ball's body unused).
  Outcome run(const std::vector<State>& in, const std::vector<rcss::BodyCommand>& commands) {
    const int n = world_.num_players();
    for (int i = 0; i < n; ++i) {
      const State& s = in[static_cast<std::size_t>(i)];
      world_.set_player(i, {s[0], s[1]}, {s[2], s[3]}, s[4]);
    }
    const State& b = in[static_cast<std::size_t>(n)];
    world_.place_ball({b[0], b[1]}, {b[2], b[3]});
    Outcome out;
    out.kicked.assign(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      const rcss::BodyCommand& c = commands[static_cast<std::size_t>(i)];
      switch (c.kind) {
        case rcss::BodyCommand::Kind::dash:
          world_.dash(i, c.a);
          break;
        case rcss::BodyCommand::Kind::turn:
          world_.turn(i, c.a, rng_);
          break;
        case rcss::BodyCommand::Kind::kick:
          out.kicked[static_cast<std::size_t>(i)] = world_.kick(i, c.a, c.b, rng_);
          break;
        case rcss::BodyCommand::Kind::none:
          break;
      }
    }
    world_.step(rng_);
    for (int i = 0; i < n; ++i) {
      const Player& p = world_.player(i);
      out.objects.push_back({p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body_deg});
    }
    const Mover& ball = world_.ball();
    out.objects.push_back({ball.pos.x, ball.pos.y, ball.vel.x, ball.vel.y, 0.0});
    for (int i = 0; i <= n; ++i) {
      out.collided.push_back(world_.collided(i) ? 1 : 0);
      out.moved.push_back(world_.moved_to(i));
    }
    return out;
  }

  const Params& params() const { return params_; }

 private:
  static Params quiet(Params p) {
    p.noise.movement = p.noise.kick = p.noise.turn = 0.0;
    return p;
  }
  Params params_;
  World world_;
  Rng rng_{0};
};

std::vector<State> logged_state(const rcss::Show& s) {
  std::vector<State> v;
  for (const rcss::LoggedPlayer& p : s.players) v.push_back({p.x, p.y, p.vx, p.vy, p.body_deg});
  v.push_back({s.ball.x, s.ball.y, s.ball.vx, s.ball.vy, 0.0});
  return v;
}

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return d;
}

double component_diff(const State& a, const State& b, int q) {
  return q == 4 ? angle_diff(a[4], b[4])
                : a[static_cast<std::size_t>(q)] - b[static_cast<std::size_t>(q)];
}

std::string object_name(int i, int keepers, int players) {
  if (i == players) return "ball";
  return i < keepers ? "keeper " + std::to_string(i + 1)
                     : "taker " + std::to_string(i - keepers + 1);
}

// Groups of touching collided objects; true when one has three or more members.
bool three_in_contact(const Outcome& o, const Params& p) {
  const int n = static_cast<int>(o.objects.size());
  std::vector<int> group(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) group[static_cast<std::size_t>(i)] = i;
  const auto find = [&](int i) {
    while (group[static_cast<std::size_t>(i)] != i) i = group[static_cast<std::size_t>(i)];
    return i;
  };
  const auto radius = [&](int i) { return i < n - 1 ? p.server.player_size : p.server.ball_size; };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (!o.collided[static_cast<std::size_t>(i)] || !o.collided[static_cast<std::size_t>(j)])
        continue;
      const State& a = o.objects[static_cast<std::size_t>(i)];
      const State& b = o.objects[static_cast<std::size_t>(j)];
      if (std::hypot(a[0] - b[0], a[1] - b[1]) <= radius(i) + radius(j) + 1e-3)
        group[static_cast<std::size_t>(find(i))] = find(j);
    }
  }
  std::vector<int> size(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    if (++size[static_cast<std::size_t>(find(i))] >= 3) return true;
  return false;
}

void add_noise_sample(ReplayResult& r, const std::string& source, double u) {
  r.noise[source].u.push_back(u);
}

}  // namespace

void ks_uniform(std::vector<double>& u, double& d, double& p) {
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  d = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double x = std::clamp(u[i], 0.0, 1.0);
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - x, x - static_cast<double>(i) / n});
  }
  if (u.empty()) {
    p = 1.0;
    return;
  }
  // P(D > d) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2), lambda = (sqrt n + 0.12 + 0.11 /
  // sqrt n) d (the Kolmogorov distribution with Stephens' small-sample correction).
  const double lambda = (std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * d;
  if (lambda < 0.3) {
    p = 1.0;
    return;
  }
  double sum = 0.0, sign = 1.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += sign * term;
    sign = -sign;
    if (term < 1e-12) break;
  }
  p = std::clamp(2.0 * sum, 0.0, 1.0);
}

ReplayResult replay_transitions(const rcss::ReferenceRun& run, const Params& params, bool noisy,
                                long max_cycles) {
  ReplayResult result;
  Stepper stepper(params);
  const Params& p = stepper.params();
  const int players = p.num_players();
  const std::size_t objects = static_cast<std::size_t>(players + 1);
  bool full = false;
  for (const rcss::EpisodeRecord& e : run.episodes.episodes) {
    if (full) break;
    // The show of the cycle an episode ends in is the next reset (the server logs after
    // its referee), so the last transition is into end - 1.
    for (long t = e.start; t + 1 <= e.end - 1; ++t) {
      if (max_cycles > 0 && result.transitions >= max_cycles) {
        full = true;
        break;
      }
      const rcss::Show* now = run.game.at(t);
      const rcss::Show* next = run.game.at(t + 1);
      if (now == nullptr || next == nullptr) continue;
      const std::vector<rcss::BodyCommand>* received = run.commands.at(t);
      // What the server executed: the command counters that rose.
      std::vector<rcss::BodyCommand> executed(static_cast<std::size_t>(players));
      bool consistent = true;
      for (int i = 0; i < players; ++i) {
        const rcss::LoggedPlayer& a = now->players[static_cast<std::size_t>(i)];
        const rcss::LoggedPlayer& b = next->players[static_cast<std::size_t>(i)];
        const rcss::BodyCommand::Kind kind = b.kicks > a.kicks     ? rcss::BodyCommand::Kind::kick
                                             : b.dashes > a.dashes ? rcss::BodyCommand::Kind::dash
                                             : b.turns > a.turns   ? rcss::BodyCommand::Kind::turn
                                                                   : rcss::BodyCommand::Kind::none;
        if (kind == rcss::BodyCommand::Kind::none) continue;
        const rcss::BodyCommand c =
            received ? (*received)[static_cast<std::size_t>(i)] : rcss::BodyCommand{};
        if (c.kind != kind) consistent = false;
        executed[static_cast<std::size_t>(i)] = c;
      }
      if (!consistent) {
        ++result.skipped;
        continue;
      }
      ++result.transitions;
      const std::vector<State> in = logged_state(*now);
      const std::vector<State> logged = logged_state(*next);
      const Outcome base = stepper.run(in, executed);

      // Rounding carried through: the larger change of each output under +- each input.
      std::vector<State> bound(objects, State{});
      std::vector<double> moved_bound(objects, 0.0);  // of the position after the move
      // velocity_change[j][o]: how much object o's outputs move when object j's velocity
      // moves by kPosHalf along x plus along y (for the noise carried through collisions).
      std::vector<std::vector<State>> velocity_change(objects,
                                                      std::vector<State>(objects, State{}));
      bool threshold = false;
      for (std::size_t o = 0; o < objects; ++o) {
        for (int q = 0; q < (o + 1 < objects ? 5 : 4); ++q) {
          const double half = q == 4 ? kAngleHalf : kPosHalf;
          std::array<Outcome, 2> moved;
          for (int sgn = 0; sgn < 2; ++sgn) {
            std::vector<State> shifted = in;
            shifted[o][static_cast<std::size_t>(q)] += sgn == 0 ? half : -half;
            moved[static_cast<std::size_t>(sgn)] = stepper.run(shifted, executed);
            const Outcome& m = moved[static_cast<std::size_t>(sgn)];
            if (m.collided != base.collided || m.kicked != base.kicked) threshold = true;
          }
          for (std::size_t j = 0; j < objects; ++j) {
            double moved_change = 0.0;
            for (const Outcome& m : moved)
              moved_change = std::max(moved_change, m.moved[j].dist(base.moved[j]));
            moved_bound[j] += moved_change;
            for (int k = 0; k < 5; ++k) {
              double change = 0.0;
              for (const Outcome& m : moved)
                change =
                    std::max(change, std::abs(component_diff(m.objects[j], base.objects[j], k)));
              bound[j][static_cast<std::size_t>(k)] += change;
              if (q == 2 || q == 3) velocity_change[o][j][static_cast<std::size_t>(k)] += change;
            }
          }
        }
      }
      // Within rounding of a threshold: an overlap's onset (the distance after the move
      // against the touching distance) or the kickable distance of a kick.
      const auto radius = [&](std::size_t i) {
        return i + 1 < objects ? p.server.player_size : p.server.ball_size;
      };
      for (std::size_t i = 0; i < objects && !threshold; ++i) {
        for (std::size_t j = i + 1; j < objects && !threshold; ++j) {
          const double gap = base.moved[i].dist(base.moved[j]) - radius(i) - radius(j);
          threshold = std::abs(gap) <= moved_bound[i] + moved_bound[j] + 2 * kFloatSlack;
        }
      }
      const Vec2 ball_at{in[objects - 1][0], in[objects - 1][1]};
      for (int i = 0; i < players && !threshold; ++i) {
        if (executed[static_cast<std::size_t>(i)].kind != rcss::BodyCommand::Kind::kick) continue;
        const double d =
            Vec2{in[static_cast<std::size_t>(i)][0], in[static_cast<std::size_t>(i)][1]}.dist(
                ball_at);
        threshold = std::abs(d - p.server.kickable_distance()) <= 4 * kPosHalf;
      }
      const bool crowded = three_in_contact(base, p);
      if (crowded) ++result.crowded;
      // The server's collisions, from its state flags (rcssserver types.h: BALL_COLLIDE
      // 0x400, PLAYER_COLLIDE 0x800); the ball collided when a player collided with it.
      std::vector<char> server_collided(objects, 0);
      for (int i = 0; i < players; ++i) {
        const unsigned flags = next->players[static_cast<std::size_t>(i)].state;
        if (flags & (kBallCollide | kPlayerCollide))
          server_collided[static_cast<std::size_t>(i)] = 1;
        if (flags & kBallCollide) server_collided[objects - 1] = 1;
      }
      std::string differs;
      for (std::size_t o = 0; o < objects; ++o) {
        if (base.collided[o] != server_collided[o])
          differs +=
              (differs.empty() ? "" : ", ") + object_name(static_cast<int>(o), p.keepers, players) +
              (server_collided[o] ? " collided on the server only" : " collided in ours only");
      }
      for (int i = 0; i < players; ++i) {
        const bool server_kicked =
            executed[static_cast<std::size_t>(i)].kind == rcss::BodyCommand::Kind::kick;
        if (server_kicked && !base.kicked[static_cast<std::size_t>(i)])
          differs += (differs.empty() ? "" : ", ") + object_name(i, p.keepers, players) +
                     " kicked on the server, out of reach in ours";
      }
      if (!differs.empty()) {
        // Near a threshold, rounding may explain it; on a noisy log, the noise may.
        if (threshold) {
          ++result.ambiguous;
        } else if (noisy) {
          ++result.onset_moved_by_noise;
        } else {
          result.violations.push_back({t, differs, "collision or kick onset", "onset", 0.0, 0.0});
          ++result.categories["collision or kick onset"].violations;
        }
        continue;
      }
      bool ball_kicked = false;
      for (int i = 0; i < players; ++i)
        ball_kicked |= base.kicked[static_cast<std::size_t>(i)] != 0;
      for (std::size_t o = 0; o < objects; ++o) {
        const bool is_ball = o + 1 == objects;
        const rcss::BodyCommand::Kind kind =
            is_ball ? rcss::BodyCommand::Kind::none : executed[o].kind;
        std::string category;
        if (base.collided[o]) {
          category = "collision";
        } else if (is_ball) {
          category = ball_kicked ? "kick" : "free ball travel";
        } else if (kind == rcss::BodyCommand::Kind::dash) {
          category = executed[o].a < 0.0 ? "negative dash" : "dash";
        } else if (kind == rcss::BodyCommand::Kind::turn) {
          category = "turn";
        } else if (kind == rcss::BodyCommand::Kind::kick) {
          category = "kick";
        } else {
          category = "free player";
        }
        ResidualCategory& cat = result.categories[category];
        ++cat.checks;
        // The noise each quantity may carry on a noisy log (0 on a noise-free one).
        State noise_range{};
        const State& pred = base.objects[o];
        const double decay = is_ball ? p.server.ball_decay : p.server.player_decay;
        const double speed_before_decay = std::hypot(pred[2], pred[3]) / decay;
        double move_range = 0.0;
        if (noisy && category == "collision") {
          // Movement noise is a velocity change before the move; carried through our own
          // transition (its sensitivity to each velocity, measured above, times each
          // object's noise range), to first order.
          for (std::size_t j = 0; j < objects; ++j) {
            const bool ball_j = j + 1 == objects;
            const double rand_j = ball_j ? p.server.ball_rand : p.server.player_rand;
            const double decay_j = ball_j ? p.server.ball_decay : p.server.player_decay;
            const double bounce = base.collided[j] ? 0.1 : 1.0;
            const double range_j =
                rand_j * std::hypot(base.objects[j][2], base.objects[j][3]) / (bounce * decay_j);
            for (int k = 0; k < 5; ++k)
              noise_range[static_cast<std::size_t>(k)] +=
                  range_j * velocity_change[j][o][static_cast<std::size_t>(k)] / kPosHalf;
          }
          if (kind == rcss::BodyCommand::Kind::turn)
            noise_range[4] += p.server.player_rand * std::abs(angle_diff(pred[4], in[o][4]));
        } else if (noisy) {
          const double rand = is_ball ? p.server.ball_rand : p.server.player_rand;
          move_range = rand * speed_before_decay;
          if (category == "kick" && is_ball) {
            // v12+ kick noise, at most kick_rand (pos_rate + speed_rate) <= 2 kick_rand per
            // unit of power fraction; bounded here by its largest value.
            move_range += 2.0 * p.server.kick_rand * p.server.ball_accel_max;
          }
          noise_range = {move_range, move_range, move_range * decay, move_range * decay, 0.0};
          if (category == "turn") {
            const double turned = angle_diff(pred[4], in[o][4]);
            noise_range[4] = p.server.player_rand * std::abs(turned);
          }
        }
        bool bad = false;
        for (int q = 0; q < (is_ball ? 4 : 5); ++q) {
          const double half = q == 4 ? kAngleHalf : kPosHalf;
          const double b = half + bound[o][static_cast<std::size_t>(q)] +
                           (q < 2 ? kFloatSlack : 0.0) + noise_range[static_cast<std::size_t>(q)];
          const double r = std::abs(component_diff(logged[o], pred, q));
          cat.worst = std::max(cat.worst, r / b);
          if (r > b) {
            bad = true;
            result.violations.push_back({t, object_name(static_cast<int>(o), p.keepers, players),
                                         category, kQuantity[q], r, b});
          }
        }
        if (bad) ++cat.violations;
        // The normalised noise, where it is far above the rounding.
        if (!noisy || category == "collision" || category == "kick") continue;
        const double rounding = 2.0 * (kPosHalf + bound[o][2] + bound[o][3]) / decay;
        if (move_range > 50.0 * rounding) {
          const double nx = (logged[o][2] - pred[2]) / decay, ny = (logged[o][3] - pred[3]) / decay;
          add_noise_sample(result, is_ball ? "ball movement" : "player movement",
                           std::hypot(nx, ny) / move_range);
        }
        if (category == "turn" && noise_range[4] > 50.0 * (kAngleHalf + bound[o][4])) {
          add_noise_sample(result, "turn",
                           std::abs(angle_diff(logged[o][4], pred[4])) / noise_range[4]);
        }
      }
    }
  }
  for (auto& [name, sample] : result.noise) ks_uniform(sample.u, sample.ks_d, sample.ks_p);
  return result;
}

}  // namespace testbed::keepaway
