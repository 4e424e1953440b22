#include "sims/keepaway/transition_replay.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/rng.hpp"
#include "sims/keepaway/referee.hpp"
#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {

namespace {

constexpr double kPositionSlack = 1e-9;  // m: the last digits of our doubles and the server's
constexpr int kChainSamples = 256;        // chains of collisions: draws of the rounding
constexpr int kNoiseSamples = 64;         // noisy collision cycles: draws of the noise
constexpr double kNoiseMargin = 2.0;      // their largest deviation, doubled, is the bound
constexpr int kMinMatchingSamples = 16;   // draws with the server's collisions, for the PIT
constexpr unsigned kBallCollide = 0x400;  // rcssserver types.h, a player's state flags
constexpr unsigned kPlayerCollide = 0x800;

// One object's state as the comparison sees it: x, y, vx, vy, body (players only).
using State = std::array<double, 5>;
constexpr const char* kQuantity[5] = {"x", "y", "vx", "vy", "body"};

// How far a logged input may be from the server's value: half the log's printing step.
// rcssserver prints 1e-4 m, m/cycle and 1e-3 degrees; a full-precision log prints the
// doubles themselves, and 1e-9 stands for their last digits (our World's positions are
// doubles too).
struct Rounding {
  double pos = 0.5e-4, vel = 0.5e-4, angle = 0.5e-3;
  static Rounding of(const rcss::GameLog& log) {
    return log.full_precision ? Rounding{kPositionSlack, 1e-9, 1e-9} : Rounding{};
  }
  double half(int quantity) const { return quantity < 2 ? pos : quantity < 4 ? vel : angle; }
};

struct Outcome {
  std::vector<State> objects;  // players, then the ball
  std::vector<Vec2> moved;     // after the move, before the overlap rule
  std::vector<char> collided;
  std::vector<char> kicked;  // per player: our World accepted the kick
  int overlap_passes = 0;    // passes of the overlap rule that found an overlap
  // A drop-ball cycle: per player, how far from the ball the move left it when the drop
  // cleared it onto the circle (0: not cleared).
  std::vector<double> cleared_from;
  std::vector<State> stepped;  // the states after the step, before a drop (else = objects)
};

// Our World put into a logged state, stepped once with given commands: without noise, or
// (`with_noise`) with the server's noise model drawn from the Rng passed to run().
class Stepper {
 public:
  explicit Stepper(const Params& params, bool with_noise = false)
      : params_(with_noise ? server_noise(params) : quiet(params)), world_(params_) {}

  Outcome run(const std::vector<State>& in, const std::vector<rcss::BodyCommand>& commands,
             bool drop_ball) {
    return run(in, commands, drop_ball, rng_);
  }
  // The inputs: per object 5 numbers (the ball's body unused). `drop_ball`: the referee
  // dropped the ball after the move ([RS] BallStuckRef, DropBallReferee::drop_ball).
  Outcome run(const std::vector<State>& in, const std::vector<rcss::BodyCommand>& commands,
              bool drop_ball, Rng& rng) {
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
          world_.turn(i, c.a, rng);
          break;
        case rcss::BodyCommand::Kind::kick:
          out.kicked[static_cast<std::size_t>(i)] = world_.kick(i, c.a, c.b, rng);
          break;
        case rcss::BodyCommand::Kind::none:
          break;
      }
    }
    world_.step(rng);
    for (int i = 0; i <= n; ++i) {
      out.collided.push_back(world_.collided(i) ? 1 : 0);
      out.moved.push_back(world_.moved_to(i));
    }
    out.overlap_passes = world_.overlap_passes();
    out.cleared_from.assign(static_cast<std::size_t>(n), 0.0);
    if (drop_ball) {
      out.stepped = states();
      DropBallReferee::drop_ball(world_, params_.server);
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Vec2 before{out.stepped[k][0], out.stepped[k][1]};
        if (world_.player(i).pos.dist(before) > 0.0)
          out.cleared_from[k] = before.dist(world_.ball().pos);
        // The server's flags keep the move's collisions; the clearing may add some.
        out.collided[k] = out.collided[k] || world_.collided(i);
      }
    }
    out.objects = states();
    if (out.stepped.empty()) out.stepped = out.objects;
    return out;
  }

  const Params& params() const { return params_; }

 private:
  std::vector<State> states() const {
    std::vector<State> out;
    for (int i = 0; i < world_.num_players(); ++i) {
      const Player& p = world_.player(i);
      out.push_back({p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.body_deg});
    }
    const Mover& ball = world_.ball();
    out.push_back({ball.pos.x, ball.pos.y, ball.vel.x, ball.vel.y, 0.0});
    return out;
  }

  static Params quiet(Params p) {
    p.noise.movement = p.noise.kick = p.noise.turn = 0.0;
    return p;
  }
  static Params server_noise(Params p) {
    p.noise.movement = p.noise.kick = p.noise.turn = 1.0;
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

namespace {

// What the rounding of a cycle's logged inputs does to our transition.
struct Sensitivity {
  std::vector<State> bound;         // per output: the summed larger change under +- each input
  std::vector<double> moved_bound;  // of each position after the move, before the overlap rule
  bool outcome_flips = false;       // some perturbation changed a collision or a kick
};

// The server's noise carried through a collision cycle by sampling it (noisy logs): draws
// of every object's movement noise and every turn's and kick's through our own
// transition, where a first-order carry under-estimates deep overlaps resolved in several
// passes. A draw whose collisions differ from the server's is another branch of the cycle:
// left out when enough draws remain.
struct NoiseEnvelope {
  std::vector<State> deviation;               // per object: the largest |draw - base|
  std::vector<std::vector<double>> distance;  // per object: each kept draw's position shift
  bool conditioned = false;                   // only draws with the server's collisions
};

// One cycle of the replay: the logged state at T, the commands the server executed, our
// prediction, and everything the comparison with the logged state at T + 1 needs.
class CycleReplay {
 public:
  CycleReplay(Stepper& stepper, Stepper* noisy_stepper, Rounding rounding, const rcss::Show& now,
              const rcss::Show& next, std::vector<rcss::BodyCommand> executed, bool drop_ball)
      : stepper_(stepper),
        noisy_stepper_(noisy_stepper),
        rounding_(rounding),
        p_(stepper.params()),
        players_(p_.num_players()),
        objects_(static_cast<std::size_t>(players_ + 1)),
        next_(next),
        time_(now.time),
        in_(logged_state(now)),
        logged_(logged_state(next)),
        executed_(std::move(executed)),
        drop_ball_(drop_ball),
        noisy_(noisy_stepper != nullptr),
        base_(stepper.run(in_, executed_, drop_ball_)),
        s_(carry_rounding()) {}

  void run(long t, ReplayResult& result) {
    if (three_in_contact(base_, p_)) ++result.crowded;
    const std::string differs = outcome_differences();
    if (!differs.empty()) {
      // Near a threshold, rounding may explain it; on a noisy log, the noise may.
      if (s_.outcome_flips || near_threshold()) {
        ++result.ambiguous;
        result.ambiguous_cycles.emplace_back(t, differs);
      } else if (noisy_) {
        ++result.onset_moved_by_noise;
      } else {
        result.violations.push_back({t, differs, "collision or kick onset", "onset", 0.0, 0.0});
        ++result.categories["collision or kick onset"].violations;
      }
      return;
    }
    const bool collision =
        std::find(base_.collided.begin(), base_.collided.end(), 1) != base_.collided.end();
    if (noisy_ && collision) envelope_ = sample_noise(t);
    for (std::size_t o = 0; o < objects_; ++o) compare(o, t, result);
  }

 private:
  bool is_ball(std::size_t o) const { return o + 1 == objects_; }
  double radius(std::size_t o) const {
    return is_ball(o) ? p_.server.ball_size : p_.server.player_size;
  }
  double decay(std::size_t o) const {
    return is_ball(o) ? p_.server.ball_decay : p_.server.player_decay;
  }
  double rand(std::size_t o) const {
    return is_ball(o) ? p_.server.ball_rand : p_.server.player_rand;
  }
  rcss::BodyCommand::Kind kind(std::size_t o) const {
    return is_ball(o) ? rcss::BodyCommand::Kind::none : executed_[o].kind;
  }
  std::string name(std::size_t o) const {
    return object_name(static_cast<int>(o), p_.keepers, players_);
  }

  Sensitivity carry_rounding() {
    Sensitivity s{std::vector<State>(objects_, State{}), std::vector<double>(objects_, 0.0), false};
    for (std::size_t o = 0; o < objects_; ++o) {
      for (int q = 0; q < (is_ball(o) ? 4 : 5); ++q) {
        const double half = rounding_.half(q);
        std::array<Outcome, 2> moved;
        for (int sgn = 0; sgn < 2; ++sgn) {
          std::vector<State> shifted = in_;
          shifted[o][static_cast<std::size_t>(q)] += sgn == 0 ? half : -half;
          moved[static_cast<std::size_t>(sgn)] = stepper_.run(shifted, executed_, drop_ball_);
          const Outcome& m = moved[static_cast<std::size_t>(sgn)];
          s.outcome_flips |= m.collided != base_.collided || m.kicked != base_.kicked;
        }
        for (std::size_t j = 0; j < objects_; ++j) {
          double moved_change = 0.0;
          for (const Outcome& m : moved)
            moved_change = std::max(moved_change, m.moved[j].dist(base_.moved[j]));
          s.moved_bound[j] += moved_change;
          for (int k = 0; k < 5; ++k) {
            double change = 0.0;
            for (const Outcome& m : moved)
              change =
                  std::max(change, std::abs(component_diff(m.objects[j], base_.objects[j], k)));
            s.bound[j][static_cast<std::size_t>(k)] += change;
          }
        }
      }
    }
    if (base_.overlap_passes >= 2) carry_rounding_through_chain(s);
    return s;
  }

  // Each object's largest |outcome - base| per quantity, widened by one more outcome.
  void widen(std::vector<State>& worst, const Outcome& m) const {
    for (std::size_t o = 0; o < objects_; ++o)
      for (int q = 0; q < 5; ++q)
        worst[o][static_cast<std::size_t>(q)] =
            std::max(worst[o][static_cast<std::size_t>(q)],
                     std::abs(component_diff(m.objects[o], base_.objects[o], q)));
  }

  // A chain (resolving one overlap made another, so the rule took several passes) can end
  // on either side of a discontinuity: whether a later pass finds an overlap of a few
  // micrometres, which the rounding of all inputs together decides and no single input's
  // perturbation shows (noise-free log, cycle 1061: 9 % of the rounding box ends the chain
  // a pass earlier, 1.3 cm away). So the rounding box is sampled jointly as well, and the
  // largest deviation of a draw is added to the first-order bound.
  void carry_rounding_through_chain(Sensitivity& s) const {
    Rng rng = Rng::stream(static_cast<std::uint64_t>(time_), {0x636861696e});
    std::vector<State> worst(objects_, State{});
    for (int k = 0; k < kChainSamples; ++k) {
      std::vector<State> shifted = in_;
      for (std::size_t o = 0; o < objects_; ++o)
        for (int q = 0; q < (is_ball(o) ? 4 : 5); ++q)
          shifted[o][static_cast<std::size_t>(q)] += rng.uniform(-1.0, 1.0) * rounding_.half(q);
      widen(worst, stepper_.run(shifted, executed_, drop_ball_));
    }
    for (std::size_t o = 0; o < objects_; ++o)
      for (std::size_t q = 0; q < 5; ++q) s.bound[o][q] += worst[o][q];
  }

  // An overlap's onset (the distance after the move against the touching distance) or a
  // kicker's distance to the ball within the propagated rounding of its threshold.
  bool near_threshold() const {
    for (std::size_t i = 0; i < objects_; ++i) {
      for (std::size_t j = i + 1; j < objects_; ++j) {
        const double gap = base_.moved[i].dist(base_.moved[j]) - radius(i) - radius(j);
        const double slack = s_.moved_bound[i] + s_.moved_bound[j] + 2 * kPositionSlack;
        if (std::abs(gap) <= slack) return true;
      }
    }
    const Vec2 ball{in_[objects_ - 1][0], in_[objects_ - 1][1]};
    for (std::size_t i = 0; i + 1 < objects_; ++i) {
      if (kind(i) != rcss::BodyCommand::Kind::kick) continue;
      const double d = Vec2{in_[i][0], in_[i][1]}.dist(ball);
      if (std::abs(d - p_.server.kickable_distance()) <= 4 * rounding_.pos) return true;
    }
    return false;
  }

  // Where our collisions and kicks differ from the server's (its state flags, rcssserver
  // types.h BALL_COLLIDE 0x400, PLAYER_COLLIDE 0x800; its kick counters), in words.
  std::string outcome_differences() const {
    std::vector<char> server_collided(objects_, 0);
    for (std::size_t i = 0; i + 1 < objects_; ++i) {
      const unsigned flags = next_.players[i].state;
      if (flags & (kBallCollide | kPlayerCollide)) server_collided[i] = 1;
      if (flags & kBallCollide) server_collided[objects_ - 1] = 1;
    }
    std::string differs;
    const auto add = [&](const std::string& what) {
      differs += (differs.empty() ? "" : ", ") + what;
    };
    for (std::size_t o = 0; o < objects_; ++o) {
      if (base_.collided[o] != server_collided[o])
        add(name(o) +
            (server_collided[o] ? " collided on the server only" : " collided in ours only"));
    }
    for (std::size_t i = 0; i + 1 < objects_; ++i) {
      if (kind(i) == rcss::BodyCommand::Kind::kick && !base_.kicked[i])
        add(name(i) + " kicked on the server, out of reach in ours");
    }
    return differs;
  }

  bool cleared(std::size_t o) const { return !is_ball(o) && base_.cleared_from[o] > 0.0; }

  std::string category(std::size_t o) const {
    if (cleared(o)) return "drop-ball clearing";
    if (base_.collided[o]) return "collision";
    if (is_ball(o)) return any_kick() ? "kick" : "free ball travel";
    switch (kind(o)) {
      case rcss::BodyCommand::Kind::dash:
        return executed_[o].a < 0.0 ? "negative dash" : "dash";
      case rcss::BodyCommand::Kind::turn:
        return "turn";
      case rcss::BodyCommand::Kind::kick:
        return "kick";
      case rcss::BodyCommand::Kind::none:
        break;
    }
    return "free player";
  }

  // The server's noise range of each quantity of object o on a noisy log.
  State noise_range(std::size_t o, const std::string& cat) const {
    State range{};
    const State& pred = base_.objects[o];
    const double turned = std::abs(angle_diff(pred[4], in_[o][4]));
    if (cat == "collision") {
      for (int k = 0; k < 5; ++k)
        range[static_cast<std::size_t>(k)] =
            kNoiseMargin * envelope_.deviation[o][static_cast<std::size_t>(k)];
      return range;
    }
    if (cat == "drop-ball clearing") return clearing_range(o);
    const double move = cat == "kick" && is_ball(o) ? ball_move_range() : move_range(o);
    range = {move, move, move * decay(o), move * decay(o), 0.0};
    if (cat == "turn") range[4] = p_.server.player_rand * turned;
    return range;
  }

  // A player the drop cleared lies on the circle around the ball, on the line from the
  // ball through where its move left it (d from the ball): the noise of its own move and
  // of the ball's turns that line, and R / d magnifies the turn on the circle of radius R.
  // Its velocity is zero; its body direction is as the move left it.
  State clearing_range(std::size_t o) const {
    const double ball = ball_move_range();
    const double radius = p_.server.kick_off_clear_distance + p_.server.player_size;
    const double d = base_.cleared_from[o];
    const double pos = ball + radius * (move_range(o) + ball) / d;
    const double turned = std::abs(angle_diff(base_.objects[o][4], in_[o][4]));
    const bool turning = kind(o) == rcss::BodyCommand::Kind::turn;
    const double turn = turning ? p_.server.player_rand * turned : 0.0;
    return {pos, pos, 0.0, 0.0, turn};
  }

  bool any_kick() const {
    return std::find(base_.kicked.begin(), base_.kicked.end(), 1) != base_.kicked.end();
  }

  // The ball's movement noise, with the v12+ kick noise where some kick reached it: at most
  // kick_rand (pos_rate + speed_rate) <= 2 kick_rand per unit of power fraction; bounded
  // by its largest value.
  double ball_move_range() const {
    const double kick = any_kick() ? 2.0 * p_.server.kick_rand * p_.server.ball_accel_max : 0.0;
    return move_range(objects_ - 1) + kick;
  }

  // rand |v| of the velocity before the noise (our prediction undone of its decay).
  double move_range(std::size_t o) const {
    const State& pred = base_.stepped[o];
    return rand(o) * std::hypot(pred[2], pred[3]) / decay(o);
  }

  void compare(std::size_t o, long t, ReplayResult& result) const {
    const std::string cat = category(o);
    ResidualCategory& c = result.categories[cat];
    ++c.checks;
    const State noise = noisy_ ? noise_range(o, cat) : State{};
    const State& pred = base_.objects[o];
    bool bad = false;
    for (int q = 0; q < (is_ball(o) ? 4 : 5); ++q) {
      const auto k = static_cast<std::size_t>(q);
      const double b =
          rounding_.half(q) + s_.bound[o][k] + (q < 2 ? kPositionSlack : 0.0) + noise[k];
      const double r = std::abs(component_diff(logged_[o], pred, q));
      c.worst = std::max(c.worst, r / b);
      if (r > b) {
        bad = true;
        result.violations.push_back({t, name(o), cat, kQuantity[q], r, b});
      }
    }
    if (bad) ++c.violations;
    // A drop ball stops every velocity: no noise is left to sample.
    if (drop_ball_) return;
    if (noisy_ && cat == "collision") add_collision_rank(o, t, result);
    if (!noisy_ || cat == "collision" || cat == "kick") return;
    // The normalised noise, where it is far above the rounding.
    const double rounding = 2.0 * (rounding_.vel + s_.bound[o][2] + s_.bound[o][3]) / decay(o);
    if (move_range(o) > 50.0 * rounding) {
      const double nx = (logged_[o][2] - pred[2]) / decay(o),
                   ny = (logged_[o][3] - pred[3]) / decay(o);
      add_noise_sample(result, is_ball(o) ? "ball movement" : "player movement",
                       std::hypot(nx, ny) / move_range(o));
    }
    if (cat == "turn" && noise[4] > 50.0 * (rounding_.angle + s_.bound[o][4]))
      add_noise_sample(result, "turn", std::abs(angle_diff(logged_[o][4], pred[4])) / noise[4]);
  }

  NoiseEnvelope sample_noise(long t) const {
    std::vector<Outcome> draws;
    for (int k = 0; k < kNoiseSamples; ++k) {
      Rng rng =
          Rng::stream(static_cast<std::uint64_t>(t), {0x6e6f697365, static_cast<std::uint64_t>(k)});
      draws.push_back(noisy_stepper_->run(in_, executed_, drop_ball_, rng));
    }
    NoiseEnvelope env{std::vector<State>(objects_, State{}),
                      std::vector<std::vector<double>>(objects_), false};
    const auto matches = [&](const Outcome& d) { return d.collided == base_.collided; };
    env.conditioned = std::count_if(draws.begin(), draws.end(), matches) >= kMinMatchingSamples;
    for (const Outcome& d : draws) {
      if (env.conditioned && !matches(d)) continue;
      widen(env.deviation, d);
      for (std::size_t o = 0; o < objects_; ++o) {
        env.distance[o].push_back(std::hypot(d.objects[o][0] - base_.objects[o][0],
                                             d.objects[o][1] - base_.objects[o][1]));
      }
    }
    return env;
  }

  // The randomised rank of the logged position shift among the draws': U(0, 1) when the
  // draws and the server's noise are one distribution. Only where the draws share the
  // server's collisions and the noise is far above the rounding.
  void add_collision_rank(std::size_t o, long t, ReplayResult& result) const {
    const std::vector<double>& d = envelope_.distance[o];
    if (!envelope_.conditioned || d.empty()) return;
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    const double rounding = rounding_.pos + s_.bound[o][0] + s_.bound[o][1] + kPositionSlack;
    if (sorted[sorted.size() / 2] < 50.0 * rounding) return;
    const double shift =
        std::hypot(logged_[o][0] - base_.objects[o][0], logged_[o][1] - base_.objects[o][1]);
    const auto below = std::lower_bound(sorted.begin(), sorted.end(), shift) - sorted.begin();
    Rng rng = Rng::stream(static_cast<std::uint64_t>(t), {0x72616e6b, o});
    add_noise_sample(
        result, "collision position",
        (static_cast<double>(below) + rng.uniform01()) / static_cast<double>(sorted.size() + 1));
  }

  Stepper& stepper_;
  Stepper* const noisy_stepper_;  // null on a noise-free log
  const Rounding rounding_;
  const Params& p_;
  const int players_;
  const std::size_t objects_;
  const rcss::Show& next_;
  const long time_;
  const std::vector<State> in_, logged_;
  const std::vector<rcss::BodyCommand> executed_;
  const bool drop_ball_;
  const bool noisy_;
  const Outcome base_;
  const Sensitivity s_;
  NoiseEnvelope envelope_;  // noisy collision cycles only
};

// The body commands the server executed in cycle t (its counters rose), with their
// parameters from the command log; false when a counter rose with no such command logged.
bool executed_commands(const rcss::Show& now, const rcss::Show& next,
                       const std::vector<rcss::BodyCommand>* received,
                       std::vector<rcss::BodyCommand>& executed) {
  for (std::size_t i = 0; i < executed.size(); ++i) {
    const rcss::LoggedPlayer& a = now.players[i];
    const rcss::LoggedPlayer& b = next.players[i];
    const rcss::BodyCommand::Kind kind = b.kicks > a.kicks     ? rcss::BodyCommand::Kind::kick
                                         : b.dashes > a.dashes ? rcss::BodyCommand::Kind::dash
                                         : b.turns > a.turns   ? rcss::BodyCommand::Kind::turn
                                                               : rcss::BodyCommand::Kind::none;
    if (kind == rcss::BodyCommand::Kind::none) continue;
    const rcss::BodyCommand c = received ? (*received)[i] : rcss::BodyCommand{};
    if (c.kind != kind) return false;
    executed[i] = c;
  }
  return true;
}

}  // namespace

ReplayResult replay_transitions(const rcss::ReferenceRun& run, const Params& params, bool noisy,
                                long max_cycles) {
  ReplayResult result;
  Stepper stepper(params);
  Stepper noisy_stepper(params, true);
  const Rounding rounding = Rounding::of(run.game);
  const std::size_t players = static_cast<std::size_t>(stepper.params().num_players());
  for (const rcss::EpisodeRecord& e : run.episodes.episodes) {
    // The show of the cycle an episode ends in is the next reset (the server logs after
    // its referee), so the last transition is into end - 1.
    for (long t = e.start; t + 1 <= e.end - 1; ++t) {
      if (max_cycles > 0 && result.transitions >= max_cycles) break;
      const rcss::Show* now = run.game.at(t);
      const rcss::Show* next = run.game.at(t + 1);
      if (now == nullptr || next == nullptr) continue;
      std::vector<rcss::BodyCommand> executed(players);
      if (!executed_commands(*now, *next, run.commands.at(t), executed)) {
        ++result.skipped;
        continue;
      }
      ++result.transitions;
      const bool drop_ball = run.commands.drop_balls.count(t + 1) > 0;
      result.drop_balls += drop_ball;
      CycleReplay(stepper, noisy ? &noisy_stepper : nullptr, rounding, *now, *next,
                  std::move(executed), drop_ball)
          .run(t, result);
    }
  }
  for (auto& [name, sample] : result.noise) ks_uniform(sample.u, sample.ks_d, sample.ks_p);
  return result;
}

}  // namespace testbed::keepaway
