#include "sims/keepaway/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <mutex>

// Box2D 2.4.1 times each phase of every b2World::Step with b2Timer, i.e. gettimeofday:
// perf put those calls at about 16 % of a whole keepaway cycle (73 % of the Box2D part).
// The package cannot switch the profiler off; defining its three members here, in the
// executable, takes precedence over the shared library's (which calls them through the
// PLT), as specs/platform.md "timer overhead" describes. b2World::GetProfile() then
// reports zeros; nothing here reads it. The physics is unchanged (episodes are
// byte-identical with and without).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace testbed::keepaway {

namespace {
constexpr double kCycleS = 0.1;
// Two substeps keep a 3 m/cycle ball at 1.5 m per Box2D step, under b2_maxTranslation (2 m).
constexpr int kSubsteps = 2;

b2Vec2 to_b2(Vec2 v) { return b2Vec2(static_cast<float>(v.x), static_cast<float>(v.y)); }
Vec2 from_b2(const b2Vec2& v) { return Vec2{v.x, v.y}; }

// Collects the ids of bodies whose (fat) AABBs touch a query box.
class IdCollector final : public b2QueryCallback {
 public:
  explicit IdCollector(std::vector<int>& out) : out_(out) {}
  bool ReportFixture(b2Fixture* f) override {
    out_.push_back(static_cast<int>(f->GetBody()->GetUserData().pointer));
    return true;
  }

 private:
  std::vector<int>& out_;
};
}  // namespace

namespace {
// Box2D 2.4 fills its contact-function table lazily, on the first contact anywhere in the
// process, without a lock (platform.md section 1). Making one contact on the first World's
// thread, before any evaluator threads exist, keeps that out of reach of data races.
void warm_up_box2d() {
  static std::once_flag once;
  std::call_once(once, [] {
    b2World w(b2Vec2(0.0f, 0.0f));
    b2CircleShape c;
    c.m_radius = 1.0f;
    b2FixtureDef f;
    f.shape = &c;
    f.isSensor = true;
    b2BodyDef d;
    d.type = b2_dynamicBody;
    w.CreateBody(&d)->CreateFixture(&f);
    w.CreateBody(&d)->CreateFixture(&f);
    w.Step(0.05f, 1, 1);
    w.Step(0.05f, 1, 1);
  });
}
}  // namespace

World::World(const Params& params) : params_(params) {
  warm_up_box2d();
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  const int n = params.num_players();
  players_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i <= n; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.allowSleep = false;
    def.fixedRotation = true;  // body direction is ours, not Box2D's
    def.linearDamping = 0.0f;  // the server decays after moving; we do that ourselves
    def.userData.pointer = static_cast<uintptr_t>(i);
    b2Body* body = world_->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius =
        static_cast<float>(i < n ? params.server.player_size : params.server.ball_size);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = 1.0f;
    // Sensors: Box2D reports overlaps but applies no impulses; the server's rule does.
    fixture.isSensor = true;
    body->CreateFixture(&fixture);
    bodies_.push_back(body);
  }
  collided_.assign(static_cast<std::size_t>(n + 1), 0);
  moved_to_.assign(static_cast<std::size_t>(n + 1), Vec2{});
  moved_sum_.assign(static_cast<std::size_t>(n + 1), Vec2{});
  moved_count_.assign(static_cast<std::size_t>(n + 1), 0);
}

World::~World() = default;

Mover& World::mover(int index) {
  return index < num_players() ? static_cast<Mover&>(players_[static_cast<std::size_t>(index)])
                               : ball_;
}

void World::push_body(int index) {
  bodies_[static_cast<std::size_t>(index)]->SetTransform(to_b2(mover(index).pos), 0.0f);
}

void World::place_player(int id, Vec2 pos, double body_deg) {
  Player& p = players_[static_cast<std::size_t>(id)];
  p.pos = pos;
  p.vel = p.accel = Vec2{};
  p.body_deg = norm_deg(body_deg);
  p.acted = false;
  p.neck_turned = false;
  push_body(id);
}

void World::set_player(int id, Vec2 pos, Vec2 vel, double body_deg) {
  place_player(id, pos, body_deg);
  players_[static_cast<std::size_t>(id)].vel = vel;
}

void World::place_ball(Vec2 pos, Vec2 vel) {
  ball_.pos = pos;
  ball_.vel = vel;
  ball_.accel = Vec2{};
  push_body(num_players());
}

bool World::kickable(int id) const {
  return player(id).pos.dist(ball_.pos) <= params_.server.kickable_distance();
}

void World::dash(int id, double power) {
  Player& p = players_[static_cast<std::size_t>(id)];
  if (p.acted) return;
  p.acted = true;
  const double pw = std::clamp(power, params_.server.min_dash_power, params_.server.max_power);
  p.accel += Vec2::polar(dash_acceleration(params_.server, pw), p.body_deg);
}

void World::turn(int id, double moment_deg, Rng& rng) {
  Player& p = players_[static_cast<std::size_t>(id)];
  if (p.acted) return;
  p.acted = true;
  const ServerParams& s = params_.server;
  const double moment = std::clamp(moment_deg, s.min_moment, s.max_moment);
  const double r = s.player_rand * params_.noise.turn;
  const double noise = r > 0.0 ? rng.uniform(-r, r) : 0.0;
  p.body_deg =
      norm_deg(p.body_deg + (1.0 + noise) * moment / (1.0 + s.inertia_moment * p.vel.norm()));
}

void World::turn_neck(int id, double moment_deg) {
  Player& p = players_[static_cast<std::size_t>(id)];
  if (p.neck_turned) return;
  p.neck_turned = true;
  const ServerParams& s = params_.server;
  p.neck_deg = std::clamp(p.neck_deg + std::clamp(moment_deg, s.min_neck_moment, s.max_neck_moment),
                          s.min_neck_angle, s.max_neck_angle);
}

bool World::kick(int id, double power, double dir_deg, Rng& rng) {
  Player& p = players_[static_cast<std::size_t>(id)];
  if (p.acted) return false;
  p.acted = true;
  if (!kickable(id)) return false;
  const ServerParams& s = params_.server;
  const double pw = std::clamp(power, 0.0, s.max_power);
  const KickGeometry k = kick_geometry(s, ball_.pos - p.pos, p.body_deg);
  Vec2 accel = Vec2::polar(k.rate * pw, p.body_deg + norm_deg(dir_deg));
  const double kick_rand = s.kick_rand * params_.noise.kick;
  if (kick_rand > 0.0) {
    // v12+ kick noise: a vector of length U(0, kick_rand (power/max) (pos_rate + speed_rate)).
    const double pos_rate = 0.5 + 0.25 * (k.dir_diff / 180.0 + k.dist_diff / s.kickable_margin);
    const double speed_rate = 0.5 + 0.5 * (ball_.vel.norm() / (s.ball_speed_max * s.ball_decay));
    const double max_rand = kick_rand * (pw / s.max_power) * (pos_rate + speed_rate);
    const double len = rng.uniform(0.0, max_rand);
    accel += Vec2::polar(len, rng.uniform(-180.0, 180.0));
  }
  ball_.accel += accel;
  return true;
}

void World::move(Mover& m, double accel_max, double speed_max, double rand, Rng& rng) {
  // rcssserver MPObject::_inc: clip the acceleration, add it, clip the speed, add noise.
  if (m.accel.x != 0.0 || m.accel.y != 0.0) {
    if (m.accel.norm() > accel_max) m.accel = m.accel.with_norm(accel_max);
    m.vel += m.accel;
    if (m.vel.norm() > speed_max) m.vel = m.vel.with_norm(speed_max);
  }
  if (rand > 0.0) {
    const double r = rand * m.vel.norm();
    if (params_.server.movement_noise == MovementNoise::polar) {
      const double len = rng.uniform(0.0, r);
      m.vel += Vec2::polar(len, rng.uniform(-180.0, 180.0));
    } else {
      const double nx = rng.uniform(-r, r);
      const double ny = rng.uniform(-r, r);
      m.vel += Vec2{nx, ny};
    }
  }
  m.accel = Vec2{};
}

void World::integrate() {
  // [RS] MPObject::_inc: pos += vel, in double as the server's; Box2D's broad phase then
  // gets the new place of every body.
  for (int i = 0; i <= num_players(); ++i) {
    mover(i).pos += mover(i).vel;
    push_body(i);
  }
}

void World::step_box2d_only() {
  const int n = num_players();
  for (int i = 0; i <= n; ++i) {
    bodies_[static_cast<std::size_t>(i)]->SetLinearVelocity(to_b2(mover(i).vel * (1.0 / kCycleS)));
  }
  // Zero damping, no gravity, sensors only: each substep is x += h v in single precision.
  for (int k = 0; k < kSubsteps; ++k) world_->Step(static_cast<float>(kCycleS / kSubsteps), 1, 1);
  for (int i = 0; i <= n; ++i)
    mover(i).pos = from_b2(bodies_[static_cast<std::size_t>(i)]->GetPosition());
}

void World::gather_candidates() {
  candidates_.clear();
  // Box2D's tree holds every body's fat AABB (0.1 m beyond its circle), so a query with
  // each body's own box, rounded to float, finds every pair that may overlap; the test of
  // the overlap itself is ours, in double.
  const int n = num_players();
  for (int i = 0; i <= n; ++i) {
    const double r = i < n ? params_.server.player_size : params_.server.ball_size;
    const Vec2 p = mover(i).pos;
    b2AABB box;
    box.lowerBound = to_b2(p - Vec2{r, r});
    box.upperBound = to_b2(p + Vec2{r, r});
    hits_.clear();
    IdCollector collect(hits_);
    world_->QueryAABB(&collect, box);
    for (int j : hits_) {
      if (j > i) candidates_.emplace_back(i, j);
    }
  }
  // Sorted, so the order of resolution never depends on Box2D's internal lists.
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
}

void World::resolve_overlaps() {
  const int n = num_players();
  const ServerParams& s = params_.server;
  std::fill(collided_.begin(), collided_.end(), 0);
  overlap_passes_ = 0;
  auto radius = [&](int i) { return i < n ? s.player_size : s.ball_size; };
  // The server's rule ([RS] Stadium::collisions, calcCollisionPos): every overlapping
  // pair gets new positions symmetric about its midpoint, (r_a + r_b) / 2 from it; an
  // object in several pairs moves to the mean of its new positions; up to 10 passes.
  // The passes run in double precision, as the server's do: a chain of bodies still in
  // contact after the tenth pass (353 of 8 713 overlap resolutions in a noise-free server
  // run) ends where its last passes' overlaps of a few micrometres put it, and positions
  // rounded to Box2D's single precision between passes moved it by up to 9 mm (issue 36).
  // Box2D's broad phase gets each pass's positions; ours stay in double between cycles too.
  for (int pass = 0; pass < 10; ++pass) {
    gather_candidates();
    std::fill(moved_sum_.begin(), moved_sum_.end(), Vec2{});
    std::fill(moved_count_.begin(), moved_count_.end(), 0);
    bool any = false;
    for (auto [a, b] : candidates_) {
      const Mover& ma = mover(a);
      const Mover& mb = mover(b);
      const double min_dist = radius(a) + radius(b);
      const Vec2 d = mb.pos - ma.pos;
      const double dist = d.norm();
      if (dist >= min_dist) continue;
      any = true;
      const Vec2 mid = (ma.pos + mb.pos) * 0.5;
      const Vec2 u = dist > 0.0 ? d * (1.0 / dist) : Vec2{1.0, 0.0};
      const double half = 0.5 * min_dist + 1e-10;  // the server's EPS
      moved_sum_[static_cast<std::size_t>(a)] += mid - u * half;
      moved_sum_[static_cast<std::size_t>(b)] += mid + u * half;
      ++moved_count_[static_cast<std::size_t>(a)];
      ++moved_count_[static_cast<std::size_t>(b)];
      collided_[static_cast<std::size_t>(a)] = collided_[static_cast<std::size_t>(b)] = 1;
    }
    for (int i = 0; i <= n; ++i) {
      const int c = moved_count_[static_cast<std::size_t>(i)];
      if (c == 0) continue;
      mover(i).pos = moved_sum_[static_cast<std::size_t>(i)] * (1.0 / c);
      push_body(i);
    }
    if (!any) break;
    ++overlap_passes_;
  }
  // Each object in a collision this cycle bounces back at a tenth of its speed (once per
  // cycle, however many passes it took part in).
  for (int i = 0; i <= n; ++i) {
    if (collided_[static_cast<std::size_t>(i)] != 0) mover(i).vel *= -0.1;
  }
}

void World::step(Rng& rng) {
  const ServerParams& s = params_.server;
  const double move_scale = params_.noise.movement;
  for (Player& p : players_)
    move(p, s.player_accel_max, s.player_speed_max, s.player_rand * move_scale, rng);
  move(ball_, s.ball_accel_max, s.ball_speed_max, s.ball_rand * move_scale, rng);
  integrate();
  for (int i = 0; i <= num_players(); ++i) moved_to_[static_cast<std::size_t>(i)] = mover(i).pos;
  resolve_overlaps();
  for (Player& p : players_) {
    p.vel *= s.player_decay;
    p.acted = false;
    p.neck_turned = false;
  }
  ball_.vel *= s.ball_decay;
}

void World::copy_state(const World& other) {
  players_ = other.players_;
  ball_ = other.ball_;
  for (int i = 0; i <= num_players(); ++i) push_body(i);
}

}  // namespace testbed::keepaway
