#include "sims/keepaway/episode.hpp"

#include <stdexcept>
#include <string>

namespace testbed::keepaway {

namespace {

// The teammate (of players [first, last), not `self`) whose message `self` hears this
// cycle: [RS] hear capacity 1 a cycle, whichever reaches the server first, drawn uniformly
// among those that `spoke`; -1 when none did.
template <class Spoke>
int heard_teammate(int self, int first, int last, Rng& rng, Spoke spoke) {
  int count = 0;
  for (int s = first; s < last; ++s) count += s != self && spoke(s);
  if (count == 0) return -1;
  int pick = static_cast<int>(rng.below(static_cast<std::uint64_t>(count)));
  for (int s = first; s < last; ++s)
    if (s != self && spoke(s) && pick-- == 0) return s;
  return -1;
}

}  // namespace

KeepawayEpisode::KeepawayEpisode(const Params& params)
    : params_(params), world_(params), drop_ball_(params), referee_(params), behaviours_(params) {
  const auto n = static_cast<std::size_t>(params.num_players());
  const auto k = static_cast<std::size_t>(params.keepers);
  models_.resize(n);
  views_.resize(n);
  said_.resize(k);
  commands_.resize(n);
  skill_memory_.resize(n);
  last_action_.assign(k, 0);
  last_action_at_.assign(k, -2);
  kickers_.reserve(n);
  reset({}, Rng(0));
}

void KeepawayEpisode::place_start() {
  // Spec section 1 ([RS] KeepawayRef::resetField).
  const int K = params_.keepers, T = params_.takers;
  const double hl = params_.length / 2.0, hw = params_.width / 2.0;
  const int k0 = static_cast<int>(rng_.below(static_cast<std::uint64_t>(K)));
  for (int n = 0; n < K; ++n) {
    const int slot = (k0 + n) % K;
    if (slot < 3) slot_keeper_[static_cast<std::size_t>(slot)] = n;
    const double u = rng_.uniform(0.0, 3.0), v = rng_.uniform(0.0, 3.0);
    Vec2 pos;
    switch (slot) {
      case 0:
        pos = {-hl + u, -hw + v};
        break;
      case 1:
        pos = {hl - u, -hw + v};
        break;
      case 2:
        pos = {hl - u, hw - v};
        break;
      default:
        pos = {rng_.uniform(-1.0, 1.0), rng_.uniform(-1.0, 1.0)};
        break;
    }
    // The server carries body angles over from the previous episode; episodes here are
    // independent, so each draws its own (issue 3).
    world_.place_player(n, pos, rng_.uniform(-180.0, 180.0));
  }
  for (int t = 0; t < T; ++t) {
    const Vec2 pos{-hl + rng_.uniform(0.0, 3.0), hw - rng_.uniform(0.0, 3.0)};
    world_.place_player(K + t, pos, rng_.uniform(-180.0, 180.0));
  }
  world_.place_ball({-hl + 4.0, -hw + 4.0});
}

void KeepawayEpisode::reset(std::span<const double> start, Rng rng) {
  if (!start.empty()) throw std::invalid_argument("keepaway draws its own start state; pass none");
  rng_ = rng;
  place_start();
  referee_.reset();
  if (!server_session_ || !played_) drop_ball_.reset(world_);
  played_ = true;
  // Where in the server's 300 ms window the episode starts, relative to when the players'
  // view timers started. A team's players connect at the same think (13 of the
  // reference's 14 logged team-runs); the takers connect 2 s after the keepers (the
  // framework's keepaway.sh, the reference's run.sh), and in all 7 logged runs with both
  // teams that put the takers' cycle without a see just before keeper 1's
  // (docs/keepaway.md).
  const auto keeper_phase = static_cast<int>(rng_.below(3));
  const int taker_phase = (keeper_phase + 2) % 3;
  for (int i = 0; i < params_.num_players(); ++i) {
    models_[static_cast<std::size_t>(i)].reset(
        i, SeeSchedule::synch(i < params_.keepers ? keeper_phase : taker_phase,
                              params_.vision.see_interval_ticks()), Rng(rng_.next()));
  }
  for (Message& m : said_) m = Message{};
  spoken_.clear();
  for (SkillMemory& m : skill_memory_) m = SkillMemory{};
  std::fill(last_action_.begin(), last_action_.end(), 0);
  std::fill(last_action_at_.begin(), last_action_at_.end(), -2);
  // An episode that ends before its first decision shows the zero state, never the last
  // state of the episode this object played before (training takes end states into SBB's
  // bid-profile archive, and which episode came before depends on the thread schedule).
  state_.fill(0.0);
  cycle_ = 0;
  decisions_ = 0;
  drop_ball_cycles_.clear();
  end_ = EndCause::none;
  perceived_ = false;
  scan_ = 0;
  decider_ = -1;
  pending_action_ = -1;
  pass_from_ = pass_to_ = -1;
  kickers_.clear();
  if (recording_ != nullptr) {
    *recording_ = KeepawayTrajectory{};
    recording_->length = params_.length;
    recording_->width = params_.width;
    recording_->keepers = params_.keepers;
    recording_->takers = params_.takers;
    recording_->player_radius = params_.server.player_size;
    recording_->ball_radius = params_.server.ball_size;
    recording_->profile = std::string(profile_name(params_.profile));
    recording_->view_cone_deg = std::min(360.0, params_.vision.cone_deg());
    recording_->visible_distance = params_.vision.visible_distance;
    record_frame();
  }
  if (server_log_ != nullptr) {
    server_log_->frames.clear();
    server_bodies_.assign(static_cast<std::size_t>(params_.num_players()), ServerFrame::Body{});
    server_log_frame();
  }
  advance();
}

void KeepawayEpisode::step(int action) {
  if (decider_ < 0)
    throw std::logic_error("keepaway step() with no decision pending (episode over?)");
  if (action < 0 || action >= params_.keepers) {
    throw std::out_of_range("keepaway action must be in [0, " + std::to_string(params_.keepers) +
                            "), got " + std::to_string(action));
  }
  pending_action_ = action;
  decider_ = -1;
  advance();
}

void KeepawayEpisode::perceive() {
  const int n = params_.num_players();
  if (params_.noise.perception == Perception::full) {
    for (int i = 0; i < n; ++i) full_view(world_, i, cycle_, views_[static_cast<std::size_t>(i)]);
    return;
  }
  for (int i = 0; i < n; ++i) {
    WorldModel& m = models_[static_cast<std::size_t>(i)];
    m.sense(world_, cycle_, params_);
    if (params_.vision.restricted()) {
      hear_teammate(i);
    } else if (i < params_.keepers) {
      const int heard = heard_teammate(i, 0, params_.keepers, rng_, [&](int s) {
        return said_[static_cast<std::size_t>(s)].time >= 0;
      });
      if (heard >= 0) m.hear(said_[static_cast<std::size_t>(heard)], params_);
    }
    views_[static_cast<std::size_t>(i)] = m.view();
  }
}

void KeepawayEpisode::advance() {
  const int K = params_.keepers, n = params_.num_players();
  while (end_ == EndCause::none) {
    if (!perceived_) {
      perceive();
      perceived_ = true;
      scan_ = 0;
    }
    for (; scan_ < n; ++scan_) {
      const View& v = views_[static_cast<std::size_t>(scan_)];
      Command& cmd = commands_[static_cast<std::size_t>(scan_)];
      if (scan_ >= K) {
        cmd = behaviours_.taker(v, skill_memory_[static_cast<std::size_t>(scan_)]);
        continue;
      }
      const auto k = static_cast<std::size_t>(scan_);
      if (behaviours_.ball_lost(v)) {
        cmd = behaviours_.search(v, skill_memory_[k]);
      } else if (!behaviours_.skills().kickable(v)) {
        cmd = behaviours_.keeper_without_ball(v, skill_memory_[k]);
      } else {
        int action = 0;
        if (last_action_at_[k] == cycle_ - 1 && last_action_[k] > 0) {
          action = last_action_[k];  // a pass in progress goes on without a new decision
        } else if (!behaviours_.state_computable(v)) {
          action = 0;  // [FW] without a state the keeper holds
        } else if (pending_action_ < 0) {
          decider_ = scan_;
          keeper_state(v, params_, state_);
          return;
        } else {
          action = pending_action_;
          pending_action_ = -1;
          ++decisions_;
          if (action > 0) {
            pass_from_ = scan_;
            pass_to_ = teammates_by_distance(v, params_)[static_cast<std::size_t>(action - 1)];
          }
        }
        last_action_[k] = action;
        last_action_at_[k] = cycle_;
        cmd = behaviours_.keeper_with_ball(v, action);
      }
    }
    finish_cycle();
  }
}

void KeepawayEpisode::speak() {
  // Every player says what the framework's rules let it say, after its command.
  const int n = params_.num_players();
  spoken_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    spoken_[static_cast<std::size_t>(i)] = models_[static_cast<std::size_t>(i)].say_as_framework(
        commands_[static_cast<std::size_t>(i)], params_);
}

void KeepawayEpisode::hear_teammate(int i) {
  // One teammate's message of last cycle. Every teammate speaks every cycle, its own place
  // at least ([FW] OurPos, which no hearer uses), so a message that changes nothing takes
  // the cycle's capacity as often as one with the ball in it.
  const bool keeper = i < params_.keepers;
  const int heard = heard_teammate(
      i, keeper ? 0 : params_.keepers, keeper ? params_.keepers : params_.num_players(), rng_,
      [&](int s) {
        return s < static_cast<int>(spoken_.size()) &&
               spoken_[static_cast<std::size_t>(s)].time >= 0;
      });
  if (heard >= 0)
    models_[static_cast<std::size_t>(i)].hear_as_framework(
        spoken_[static_cast<std::size_t>(heard)], params_);
}

void KeepawayEpisode::finish_cycle() {
  kickers_.clear();
  const bool noisy = params_.noise.perception == Perception::noisy;
  if (noisy) {
    for (int i = 0; i < params_.num_players(); ++i) {
      WorldModel& m = models_[static_cast<std::size_t>(i)];
      m.act(commands_[static_cast<std::size_t>(i)], params_);
      if (i < params_.keepers && !params_.vision.restricted())
        said_[static_cast<std::size_t>(i)] = m.say(params_);
    }
    if (params_.vision.restricted()) speak();
  }
  for (int i = 0; i < params_.num_players(); ++i) {
    const Command c = as_sent(commands_[static_cast<std::size_t>(i)]);
    switch (c.kind) {
      case Command::Kind::dash:
        world_.dash(i, c.power);
        break;
      case Command::Kind::turn:
        world_.turn(i, c.moment, rng_);
        break;
      case Command::Kind::kick:
        if (world_.kick(i, c.power, c.dir_deg, rng_)) kickers_.push_back(i);
        break;
      case Command::Kind::none:
        break;
    }
    if (c.turns_neck) world_.turn_neck(i, c.neck_moment);
  }
  if (server_log_ != nullptr) {
    // The server counts every dash and turn it executes, and only kicks that reached the
    // ball; its state flags say STAND (0x1), KICK (0x2) for any kick, and KICK_FAULT (0x4)
    // for one that did not reach the ball ([RS] Player::kick, types.h).
    for (int i = 0; i < params_.num_players(); ++i) {
      ServerFrame::Body& b = server_bodies_[static_cast<std::size_t>(i)];
      const Command::Kind kind = commands_[static_cast<std::size_t>(i)].kind;
      b.dashes += kind == Command::Kind::dash;
      b.turns += kind == Command::Kind::turn;
      b.turn_necks += commands_[static_cast<std::size_t>(i)].turns_neck;
      b.flags = kind == Command::Kind::kick ? 0x7u : 0x1u;
    }
    for (int i : kickers_) {
      ServerFrame::Body& b = server_bodies_[static_cast<std::size_t>(i)];
      ++b.kicks;
      b.flags = 0x3u;
    }
  }
  world_.step(rng_);
  ++cycle_;
  // [RS] BallStuckRef runs before KeepawayRef.
  if (drop_ball_.analyse(world_)) drop_ball_cycles_.push_back(cycle_);
  end_ = referee_.analyse(world_);
  if (end_ == EndCause::none && params_.max_cycles > 0 && cycle_ >= params_.max_cycles)
    end_ = EndCause::limit;
  if (recording_ != nullptr) record_frame();
  if (server_log_ != nullptr) server_log_frame();
  pass_from_ = pass_to_ = -1;
  perceived_ = false;
}

void KeepawayEpisode::record_frame() {
  KeepawayFrame f;
  f.cycle = cycle_;
  f.ball_x = world_.ball().pos.x;
  f.ball_y = world_.ball().pos.y;
  double nearest = params_.server.kickable_distance();
  for (int i = 0; i < params_.num_players(); ++i) {
    const Player& p = world_.player(i);
    f.players.push_back({p.pos.x, p.pos.y, p.body_deg * kDegToRad, p.neck_deg * kDegToRad});
    const double d = p.pos.dist(world_.ball().pos);
    if (i < params_.keepers && d <= nearest) {
      nearest = d;
      f.holder = i;
    }
  }
  f.counter = referee_.counter();
  f.kickers = kickers_;
  f.pass_from = pass_from_;
  f.pass_to = pass_to_;
  recording_->frames.push_back(std::move(f));
  recording_->end_cause = std::string(end_cause_name(end_));
  recording_->duration_s = duration_s();
}

void KeepawayEpisode::server_log_frame() {
  ServerFrame f;
  const int n = params_.num_players();
  const Mover& ball = world_.ball();
  f.ball_pos = ball.pos;
  f.ball_vel = ball.vel;
  const double touch = params_.server.player_size + params_.server.ball_size + 1e-6;
  for (int i = 0; i < n; ++i) {
    const Player& p = world_.player(i);
    ServerFrame::Body b = server_bodies_[static_cast<std::size_t>(i)];
    b.pos = p.pos;
    b.vel = p.vel;
    b.body_deg = p.body_deg;
    b.neck_deg = p.neck_deg;
    if (!server_log_->frames.empty() && world_.collided(i)) {
      // The overlap rule does not say with whom; a player next to a ball that collided too
      // ran into the ball, else into a player.
      const bool with_ball = world_.collided(n) && p.pos.dist(ball.pos) <= touch;
      b.flags |= with_ball ? 0x400u : 0x800u;
    }
    f.players.push_back(b);
  }
  server_log_->frames.push_back(std::move(f));
  server_log_->out = end_ == EndCause::out;
}

Outcome KeepawayEpisode::outcome() const {
  Outcome o;
  o.reward = duration_s();
  o.decisions = decisions_;
  o.simulated_s = duration_s();
  o.end_cause = std::string(end_cause_name(end_));
  // Seen from the keeper placed in reset slot 0 (specs/sbb.md section 9.4), true state.
  View v;
  true_view(world_, slot_keeper_[0], cycle_, v);
  o.terminal_state.resize(static_cast<std::size_t>(params_.num_end_state_vars()));
  end_state(v, params_, o.terminal_state);
  return o;
}

}  // namespace testbed::keepaway
