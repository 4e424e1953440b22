#pragma once
// Explicit random streams. There is no global generator: every draw comes from an Rng
// whose key is derived from the run seed and the ids of what it is for (e.g. generation,
// individual, game), so a result never depends on thread count or scheduling order.
//
// The generator is xoshiro256** (Blackman & Vigna, 2018), seeded through SplitMix64.
// Distributions are our own (not <random>'s, whose algorithms differ between standard
// libraries), so a seed gives the same numbers with any compiler.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>

namespace testbed {

// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t mix64(std::uint64_t x);

// Key of the stream for (seed, ids...). Different id lists give unrelated keys,
// including lists that are prefixes of each other.
std::uint64_t stream_key(std::uint64_t seed, std::initializer_list<std::uint64_t> ids);

class Rng {
 public:
  using result_type = std::uint64_t;
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t key);
  static Rng from_state(const State& s);
  // A stream for (seed, ids...): shorthand for Rng(stream_key(seed, ids)).
  static Rng stream(std::uint64_t seed, std::initializer_list<std::uint64_t> ids) {
    return Rng(stream_key(seed, ids));
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return next(); }

  std::uint64_t next();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's method).
  std::uint64_t below(std::uint64_t n);
  // True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }
  // Standard normal (Marsaglia polar method; no cached second value, so the state
  // alone defines the stream).
  double normal();

  const State& state() const { return s_; }

 private:
  Rng() = default;
  State s_{};
};

}  // namespace testbed
