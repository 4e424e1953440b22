// What MPI ranks send each other: a share of a batch's results must come back exactly,
// and a share of another batch must be refused.
#include "evolve/distribution/game_result_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace testbed::run {
namespace {

class TwoContestants : public Contestants {
 public:
  std::size_t size() const override { return 2; }
  std::uint64_t id(std::size_t i) const override { return 40 + i; }
  std::unique_ptr<Policy> policy(std::size_t, std::vector<std::uint64_t>*) const override {
    return nullptr;
  }
};

std::vector<GameResult> results(std::size_t n) {
  std::vector<GameResult> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i].outcome.reward = 0.1 * static_cast<double>(i) + 1.0 / 3.0;
    r[i].outcome.decisions = static_cast<std::int64_t>(7 * i);
    r[i].outcome.simulated_s = std::nextafter(2.5, 3.0);
    r[i].outcome.success = i % 2 == 0;
    r[i].outcome.end_cause = i % 2 ? "taken" : "out";
    r[i].outcome.terminal_state = {static_cast<double>(i), -0.0, 1e-300};
    r[i].notes = {i, i + 5};
    r[i].last_observation = {0.5, static_cast<double>(i)};
  }
  return r;
}

TEST(GameResultCodec, AShareComesBackBitForBit) {
  const std::vector<GameResult> sent = results(7);
  const std::string bytes = encode_share(99, sent, 1, 3);  // jobs 1 and 4
  std::vector<GameResult> got(7);
  ASSERT_TRUE(decode_share(bytes, 99, got, 1, 3));
  for (std::size_t i : {1u, 4u}) {
    EXPECT_EQ(std::memcmp(&got[i].outcome.reward, &sent[i].outcome.reward, sizeof(double)), 0);
    EXPECT_EQ(got[i].outcome.decisions, sent[i].outcome.decisions);
    EXPECT_EQ(got[i].outcome.simulated_s, sent[i].outcome.simulated_s);
    EXPECT_EQ(got[i].outcome.success, sent[i].outcome.success);
    EXPECT_EQ(got[i].outcome.end_cause, sent[i].outcome.end_cause);
    EXPECT_EQ(got[i].outcome.terminal_state, sent[i].outcome.terminal_state);
    EXPECT_TRUE(std::signbit(got[i].outcome.terminal_state[1]));
    EXPECT_EQ(got[i].notes, sent[i].notes);
    EXPECT_EQ(got[i].last_observation, sent[i].last_observation);
  }
  EXPECT_TRUE(got[0].outcome.end_cause.empty());  // not in the share: untouched
}

TEST(GameResultCodec, AnotherBatchOrAShareOfAnotherSizeIsRefused) {
  const std::vector<GameResult> sent = results(6);
  const std::string bytes = encode_share(5, sent, 0, 2);
  std::vector<GameResult> got(6);
  EXPECT_FALSE(decode_share(bytes, 6, got, 0, 2));  // fingerprint differs
  std::vector<GameResult> longer(8);
  EXPECT_FALSE(decode_share(bytes, 5, longer, 0, 2));     // bytes run out
  EXPECT_FALSE(decode_share(bytes + "x", 5, got, 0, 2));  // bytes left over
  EXPECT_FALSE(decode_share(bytes.substr(0, 20), 5, got, 0, 2));
}

TEST(GameResultCodec, TheFingerprintSeesContestantStreamAndStart) {
  const TwoContestants who;
  std::vector<GameJob> jobs{{0, {}, 11}, {1, {0.5}, 12}};
  const std::uint64_t base = batch_fingerprint(who, jobs);
  auto changed = jobs;
  changed[1].contestant = 0;
  EXPECT_NE(batch_fingerprint(who, changed), base);
  changed = jobs;
  changed[0].stream_key = 13;
  EXPECT_NE(batch_fingerprint(who, changed), base);
  changed = jobs;
  changed[1].start = {0.25};
  EXPECT_NE(batch_fingerprint(who, changed), base);
  EXPECT_EQ(batch_fingerprint(who, jobs), base);
}

}  // namespace
}  // namespace testbed::run
