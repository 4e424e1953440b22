#pragma once
// Transition replay: our physics against rcssserver's, one cycle at a time. For each cycle
// T of a reference log, our World is put into the server's logged state (every player's
// position, velocity and body angle; the ball), the body commands the server executed in
// that cycle are applied (parameters from the .rcl, execution from the .rcg counters), our
// world steps once without noise, and every object's predicted state is compared with the
// server's logged state of T + 1.
//
// The bound of each residual is the log's rounding carried through our own transition:
// rcssserver writes positions and velocities rounded to 1e-4 and angles to 1e-3 degrees
// (SerializerMonitorStdv3::PREC, DPREC), so each logged input is off by at most half of
// that; the replay runs again with each input moved by + and - its half-width, and the
// bound of an output is its own half-width plus the sum over inputs of the larger change
// (first-order propagation, exact for the linear parts), plus 4e-6 m for Box2D's single
// precision. Where the overlap rule took several passes (a chain of bodies), the rounding
// box is also sampled jointly and the largest deviation of a draw is added: whether a late
// pass finds a micrometre overlap is a discontinuity no single input shows. A log printed
// to full precision (GameLog::full_precision, a diagnostic server build) has no rounding:
// its inputs are off by our own single-precision positions only. A cycle whose result
// changes its collisions or kick outcome under those perturbations, or whose distance after
// the move (an overlap's onset) or kicker's distance to the ball (the kickable distance)
// lies within the propagated rounding of the threshold, is ambiguous: counted, not compared.
// Cycles with three or more bodies in contact are counted too but compared, since the
// server's overlap rule does not depend on its random order of moving objects:
// Stadium::collisions computes each pass from the positions at its start and averages every
// pair's result (as World does).
//
// On a log with noise the residual of a free object or a turn is the server's noise. Its
// bound is the noise model's range plus rounding, and its distribution is tested against
// the model: a movement noise vector has a length uniform on [0, rand |v|] (rcssserver
// MPObject::noise: player_rand 0.1, ball_rand 0.05), a turn a factor uniform on
// [1 - player_rand, 1 + player_rand]; the normalised residuals are tested for uniformity
// with a Kolmogorov-Smirnov test. Through a collision the noise is carried by sampling it
// (64 draws of every noise source through our transition): the bound is twice the largest
// deviation of a draw, and the logged position's rank among the draws' (those with the
// server's collisions) is tested for uniformity the same way ("collision position").
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sims/keepaway/params.hpp"
#include "sims/keepaway/rcss_log.hpp"

namespace testbed::keepaway {

struct ResidualCategory {
  long checks = 0;  // objects compared (one per object per transition)
  long violations = 0;
  double worst = 0;  // the largest residual / bound seen
};

struct TransitionViolation {
  long cycle = 0;
  std::string object;  // "ball", "keeper 2", "taker 1"
  std::string
      category;  // dash, negative dash, turn, kick, free player, free ball travel, collision
  std::string quantity;  // x, y, vx, vy, body
  double residual = 0, bound = 0;
};

// The normalised residuals of one noise source, and their KS test against U(0, 1).
struct NoiseSample {
  std::vector<double> u;
  double ks_d = 0, ks_p = 1;
};

struct ReplayResult {
  long transitions = 0;           // cycles replayed
  long ambiguous = 0;             // of them, within rounding of a threshold (not compared)
  long crowded = 0;               // of them, with three or more bodies in contact (compared)
  long onset_moved_by_noise = 0;  // noisy logs: the noise moved a collision or kick onset
  long skipped = 0;               // a counter rose with no such command in the .rcl (not replayed)
  long drop_balls = 0;            // of the replayed, cycles a drop ball ended
  std::map<std::string, ResidualCategory> categories;
  std::vector<TransitionViolation> violations;  // every one, in cycle order
  // The ambiguous cycles, in cycle order: the cycle and how our outcome differs.
  std::vector<std::pair<long, std::string>> ambiguous_cycles;
  std::map<std::string, NoiseSample> noise;  // noisy logs: ball move, player move, turn
};

// `params` gives the server parameters (profile, min_dash_power) and team sizes; its noise
// settings are ignored. `noisy`: compare with the noise model instead of exactly.
// `max_cycles` > 0 stops after that many transitions.
ReplayResult replay_transitions(const rcss::ReferenceRun& run, const Params& params, bool noisy,
                                long max_cycles = 0);

// Kolmogorov-Smirnov test of a sample against U(0, 1): the statistic D and its asymptotic
// p-value (Stephens' correction, Numerical Recipes' probks); `u` is sorted in place.
void ks_uniform(std::vector<double>& u, double& d, double& p);

}  // namespace testbed::keepaway
