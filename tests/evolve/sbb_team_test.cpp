// Bidding, tie-breaking and hierarchical decisions (specs/sbb.md 9.1, 10), and the
// standalone policy extracted from a population.
#include <gtest/gtest.h>

#include "evolve/sbb/policy_model.hpp"
#include "evolve/sbb/team.hpp"
#include "sbb_fixtures.hpp"

namespace testbed::sbb {
namespace {

using test::add_host;
using test::add_symbiont;
using test::bid_input;

constexpr int kInputs = 3;  // input 2 is always 1 in these tests

// Level 0: s1 bids in0 (action 0), s2 bids in1 (action 1), s3 bids in0 with a longer
// program (action 2). Host 1 = {s1, s2}, host 2 = {s1, s3}, host 3 = {s2, s3}.
Population level0() {
  Population p;
  p.level = 0;
  p.num_actions = 3;
  add_symbiont(p, 1, 0, bid_input(0, kInputs));
  add_symbiont(p, 2, 1, bid_input(1, kInputs));
  add_symbiont(p, 3, 2, bid_input(0, kInputs, 1, 2));
  add_host(p, 1, {1, 2});
  add_host(p, 2, {1, 3});
  add_host(p, 3, {2, 3});
  return p;
}

// Level 1 over that library: t10 bids in0 and points at library host index 0 (host 1),
// t11 bids in1 and points at index 1 (host 2); root host 20 = {t10, t11}.
Population level1() {
  Population p;
  p.level = 1;
  p.num_actions = 3;
  add_symbiont(p, 10, 0, bid_input(0, kInputs));
  add_symbiont(p, 11, 1, bid_input(1, kInputs));
  add_host(p, 20, {10, 11});
  return p;
}

int decide(const Team& t, int level, std::span<const std::vector<Team>> libs,
           std::vector<double> state) {
  SbbPolicy policy(t, level, libs);
  return policy.act(state);
}

TEST(SbbTeam, TheHighestBidderChoosesTheAction) {
  const Population p = level0();
  const auto teams = compile(p);
  EXPECT_EQ(decide(teams[0], 0, {}, {5, 3, 1}), 0);
  EXPECT_EQ(decide(teams[0], 0, {}, {3, 5, 1}), 1);
}

TEST(SbbTeam, EqualBidsGoToTheSmallerEffectiveProgram) {
  const Population p = level0();
  const auto teams = compile(p);
  // s1 and s3 both bid 5; s1's program is shorter, whatever the member order by id.
  EXPECT_EQ(decide(teams[1], 0, {}, {5, 3, 1}), 0);
}

TEST(SbbTeam, AHierarchicalDecisionDescendsToTheChosenLibraryHost) {
  const Population lib = level0(), top = level1();
  const std::vector<std::vector<Team>> libs{compile(lib)};
  const auto teams = compile(top);
  // in0 wins at level 1 -> library host 1 -> s1 (in0 = 5 beats in1 = 3) -> action 0.
  EXPECT_EQ(decide(teams[0], 1, libs, {5, 3, 1}), 0);
  // in1 wins at level 1 -> library host 2 = {s1, s3}: both bid 3 -> s1 -> action 0,
  // where library host 1 would have chosen s2 (action 1).
  EXPECT_EQ(decide(teams[0], 1, libs, {3, 5, 1}), 0);
  EXPECT_EQ(decide(libs[0][0], 0, {}, {3, 5, 1}), 1);
}

TEST(SbbTeam, TrainingRecordsTheRootWinners) {
  const Population lib = level0(), top = level1();
  const std::vector<std::vector<Team>> libs{compile(lib)};
  const auto teams = compile(top);
  SbbPolicy policy(teams[0], 1, libs);
  std::vector<Id> winners;
  policy.record_winners(&winners);
  policy.act(std::vector<double>{5, 3, 1});
  policy.act(std::vector<double>{3, 5, 1});
  EXPECT_EQ(winners, (std::vector<Id>{10, 11}));
}

TEST(SbbPolicyModel, ExtractKeepsOnlyReachableLibraryHostsAndRenumbers) {
  Population lib = level0();
  Population top = level1();
  // Point t11 at library index 2 (host 3) instead, so index 1 (host 2) is unreachable.
  top.symbionts.at(11).action = 2;
  const std::vector<Population> libraries{lib};
  const PolicyModel m = PolicyModel::extract(top, 20, libraries);
  ASSERT_EQ(m.level(), 1);
  ASSERT_EQ(m.levels()[0].hosts.size(), 2u);
  EXPECT_EQ(m.levels()[0].hosts[0].id, 1u);
  EXPECT_EQ(m.levels()[0].hosts[1].id, 3u);
  EXPECT_EQ(m.levels()[1].symbionts.at(11).action, 1);
  // Same decisions as the population it came from.
  const std::vector<std::vector<Team>> libs{compile(lib)};
  const auto teams = compile(top);
  auto policy = m.make_policy();
  for (const std::vector<double>& s :
       {std::vector<double>{5, 3, 1}, {3, 5, 1}, {1, 9, 1}, {9, 1, 1}})
    EXPECT_EQ(policy->act(s), decide(teams[0], 1, libs, s));
}

TEST(SbbPolicyModel, JsonRoundTripGivesTheSameFileAndDecisions) {
  const std::vector<Population> libraries{level0()};
  const PolicyModel m = PolicyModel::extract(level1(), 20, libraries);
  const Json j = m.to_json();
  const PolicyModel back = PolicyModel::from_json(j, kInputs, 3, "test");
  EXPECT_EQ(back.to_json().dump(), j.dump());
  auto a = m.make_policy(), b = back.make_policy();
  for (const std::vector<double>& s : {std::vector<double>{5, 3, 1}, {3, 5, 1}})
    EXPECT_EQ(a->act(s), b->act(s));
}

TEST(SbbPolicyModel, LoadingRejectsBadEntriesByName) {
  const std::vector<Population> libraries{level0()};
  const Json good = PolicyModel::extract(level1(), 20, libraries).to_json();
  struct Case {
    std::function<void(Json&)> corrupt;
    std::string expect;
  };
  const std::vector<Case> cases{
      {[](Json& j) { j["levels"][0]["symbionts"][0]["program"][0] = 1 << 23; },
       "23-bit instruction"},
      {[](Json& j) { j["levels"][0]["symbionts"][0]["action"] = 3; }, "action"},
      {[](Json& j) { j["levels"][1]["symbionts"][0]["action"] = 2; }, "action"},
      {[](Json& j) {
         j["levels"][0]["hosts"][0]["members"] = {1, 99};
       },
       "99 is not a symbiont"},
      {[](Json& j) { j["levels"][0]["hosts"][0]["members"] = {1}; }, "at least 2"},
      {[](Json& j) {
         j["levels"][0]["hosts"][0]["members"] = {2, 1};
       },
       "ascending"},
      {[](Json& j) { j["registers"] = 9; }, "registers"},
      {[](Json& j) { j["root"] = 21; }, "root host"},
      {[](Json& j) { j["levels"][0]["symbionts"][0]["program"] = Json::array(); }, "non-empty"},
  };
  for (const Case& c : cases) {
    Json j = good;
    c.corrupt(j);
    try {
      PolicyModel::from_json(j, kInputs, 3, "bad.json");
      ADD_FAILURE() << "accepted: " << c.expect;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace testbed::sbb
