#pragma once
// The keepaway world: K keepers, T takers and the ball as Box2D circle bodies, moved by
// the soccer server's per-cycle kinematics (spec section 3.4): our code applies the
// server's acceleration, speed caps and movement noise and moves each body by its
// velocity in double precision, as the server does; Box2D's broad phase finds the pairs
// that may overlap, and the server's overlap rule (section 3.3) replaces Box2D's contact
// response; then the velocity decays. (Box2D once integrated the positions, in single
// precision: 4e-6 m near the corners, enough to leave 0.14 % of a crowded server log's
// collision onsets undecided; docs/keepaway.md.) Positions are in metres, velocities in
// m/cycle, angles in degrees.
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
  double neck_deg = 0.0;  // the head's direction relative to the body
  bool acted = false;  // a body command (dash, turn, kick) was issued this cycle
  bool neck_turned = false;  // a turn_neck was issued this cycle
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
  void resolve_collisions() { resolve_overlaps(); }

  // Body commands; at most one per player per cycle (a second one is ignored, as the
  // server ignores it). Power and moment are clamped to the server's ranges.
  void dash(int id, double power);
  void turn(int id, double moment_deg, Rng& rng);
  // Returns false (and does nothing) when the ball is not kickable.
  bool kick(int id, double power, double dir_deg, Rng& rng);
  // [RS] Player::turn_neck: at most one a cycle, besides the body command; no noise.
  void turn_neck(int id, double moment_deg);

  // Advances one 100 ms cycle (spec section 3.1 steps 2 and 3).
  void step(Rng& rng);

  // For the benchmark's baseline: raw Box2D stepping of the same bodies (velocities in,
  // two 50 ms substeps of b2World::Step, positions out), and a copy of another world's
  // bodies to run it on. A cycle itself does not step Box2D.
  void step_box2d_only();
  void copy_state(const World& other);

 private:
  void move(Mover& m, double accel_max, double speed_max, double rand, Rng& rng);
  void integrate();
  void gather_candidates();
  void resolve_overlaps();
  Mover& mover(int index);    // players 0..n-1, the ball at n
  void push_body(int index);  // our position (double) into Box2D's broad phase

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
