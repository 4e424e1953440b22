#pragma once
// The keepaway world: K keepers, T takers and the ball as Box2D circle bodies, moved by
// the soccer server's per-cycle kinematics (spec section 3.4): our code applies the
// server's acceleration, speed caps and movement noise; Box2D integrates positions in two
// 50 ms substeps (under its 2 m-per-step clamp) and serves as the broad phase; the
// server's overlap rule (section 3.3) then replaces Box2D's contact response, and the
// velocity decays. Positions are in metres, velocities in m/cycle, angles in degrees.
#include <array>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "sims/keepaway/params.hpp"
#include "sims/keepaway/vec2.hpp"

class b2World;
class b2Body;

namespace testbed::keepaway {

struct Mover {
  Vec2 pos;    // m
  Vec2 vel;    // m/cycle, after the last decay
  Vec2 accel;  // m/cycle^2, accumulated this cycle
};

struct Player : Mover {
  double body_deg = 0.0;
  bool acted = false;  // a body command (dash, turn, kick) was issued this cycle
};

// Ids: keepers 0..K-1, takers K..K+T-1.
class World {
 public:
  explicit World(const Params& params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Params& params() const { return params_; }
  int num_players() const { return static_cast<int>(players_.size()); }
  bool is_keeper(int id) const { return id < params_.keepers; }
  const Player& player(int id) const { return players_[static_cast<std::size_t>(id)]; }
  const Mover& ball() const { return ball_; }

  // Places at rest (velocity and acceleration zeroed, as Player::place does).
  void place_player(int id, Vec2 pos, double body_deg);
  void place_ball(Vec2 pos, Vec2 vel = {});
  // Puts a player into a given state (a logged one, for the transition replay).
  void set_player(int id, Vec2 pos, Vec2 vel, double body_deg);
  // Whether player `index` (or the ball, at index num_players()) took part in a collision
  // in the last step.
  bool collided(int index) const { return collided_[static_cast<std::size_t>(index)] != 0; }
  // How many passes of the last step's overlap rule found an overlap (0: none; 10: a
  // chain still in contact when the server's pass limit stopped it).
  int overlap_passes() const { return overlap_passes_; }
  // Where object `index` was after the last step's move, before the overlap rule.
  Vec2 moved_to(int index) const { return moved_to_[static_cast<std::size_t>(index)]; }

  bool kickable(int id) const;
  // The overlap rule on the bodies as they are (after players were placed), as rcssserver's
  // Stadium::collisions runs it after a referee moves players.
  void resolve_collisions() { resolve_overlaps(false); }

  // Body commands; at most one per player per cycle (a second one is ignored, as the
  // server ignores it). Power and moment are clamped to the server's ranges.
  void dash(int id, double power);
  void turn(int id, double moment_deg, Rng& rng);
  // Returns false (and does nothing) when the ball is not kickable.
  bool kick(int id, double power, double dir_deg, Rng& rng);

  // Advances one 100 ms cycle (spec section 3.1 steps 2 and 3).
  void step(Rng& rng);

  // For the benchmark's baseline: Box2D's part of a cycle alone (velocities in, two
  // substeps, positions out), and a copy of another world's bodies to run it on.
  void step_box2d_only() { integrate(); }
  void copy_state(const World& other);

 private:
  void move(Mover& m, double accel_max, double speed_max, double rand, Rng& rng);
  void integrate();
  void gather_candidates(bool from_contacts);
  // `after_step`: Box2D's contact list is current (right after a step); else the bodies
  // were moved and the candidates come from a fresh query.
  void resolve_overlaps(bool after_step);
  Mover& mover(int index);    // players 0..n-1, the ball at n
  void sync_body(int index);  // pushes our position into Box2D and takes back its value
  void push_body(int index);  // pushes our position into Box2D, keeping ours (double)

  Params params_;
  std::vector<Player> players_;
  Mover ball_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;                  // players, then the ball
  std::vector<std::pair<int, int>> candidates_;  // reused scratch for the broad phase
  std::vector<int> hits_;
  std::vector<char> collided_;
  std::vector<Vec2> moved_to_;
  std::vector<Vec2> moved_sum_;  // new positions of this pass, summed per object
  std::vector<int> moved_count_;
  int overlap_passes_ = 0;
};

}  // namespace testbed::keepaway
