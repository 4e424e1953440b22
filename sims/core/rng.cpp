#include "core/rng.hpp"

#include <cmath>

namespace testbed {

namespace {
constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 31;
  return x;
}

std::uint64_t stream_key(std::uint64_t seed, std::initializer_list<std::uint64_t> ids) {
  // The seed and the ids go through different functions, so (seed a, id b) and (seed b,
  // id a) cannot meet; each id's salt depends on its position, so order matters.
  constexpr std::uint64_t kSeedSalt = 0xD1B54A32D192ED03ull;
  constexpr std::uint64_t kIdSalt = 0xA0761D6478BD642Full;
  std::uint64_t h = mix64(seed ^ kSeedSalt);
  std::uint64_t position = 0;
  for (std::uint64_t id : ids) {
    ++position;
    h = mix64(h + kGolden) ^ mix64(id + kIdSalt * position);
  }
  // The length goes in last so that (a) and (a, 0) differ.
  return mix64(h + position);
}

Rng::Rng(std::uint64_t key) {
  std::uint64_t x = key;
  for (auto& word : s_) {
    x += kGolden;
    word = mix64(x);
  }
  // xoshiro must not start from the all-zero state; SplitMix64 output never gives four
  // zero words, but a state loaded from a file could.
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = kGolden;
}

Rng Rng::from_state(const State& s) {
  Rng r;
  r.s_ = s;
  if ((s[0] | s[1] | s[2] | s[3]) == 0) r.s_[0] = kGolden;
  return r;
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::uint64_t Rng::below(std::uint64_t n) {
  // Lemire, "Fast random integer generation in an interval" (2019).
  unsigned __int128 m = static_cast<unsigned __int128>(next()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<unsigned __int128>(next()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double Rng::normal() {
  for (;;) {
    const double u = 2.0 * uniform01() - 1.0;
    const double v = 2.0 * uniform01() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

}  // namespace testbed
