// Initialisation, host variation, selection and bookkeeping (specs/sbb.md 3-8).
#include <gtest/gtest.h>

#include <set>

#include "evolve/sbb/selection.hpp"
#include "evolve/sbb/variation.hpp"
#include "sbb_fixtures.hpp"

namespace testbed::sbb {
namespace {

using test::add_host;
using test::add_symbiont;
using test::bid_input;

int distinct_actions(const Population& p, const Host& h) {
  std::set<int> a;
  for (Id m : h.members) a.insert(p.symbionts.at(m).action);
  return static_cast<int>(a.size());
}

void expect_valid(const Population& p, const Params& params) {
  p.check_invariants();
  for (const Host& h : p.hosts) {
    EXPECT_GE(h.members.size(), 2u);
    EXPECT_LE(h.members.size(), static_cast<std::size_t>(params.max_team_size));
    EXPECT_GE(distinct_actions(p, h), 2) << "host " << h.id;
  }
}

Params small_params() {
  Params p;
  p.hosts = 20;
  p.gap = 10;
  p.max_team_size = 6;
  p.init_max_team_size = 5;
  return p;
}

TEST(SbbVariation, InitialisationMakesHMinusGapHostsThenBreedsToH) {
  const Params params = small_params();
  Population pop;
  pop.num_actions = 3;
  IdCounters ids;
  ProfileArchive archive(50);
  Breeder breeder(params, 4, ids, archive);
  Rng rng(1);
  breeder.initialise(pop, 1, rng);
  ASSERT_EQ(pop.hosts.size(), 20u);
  expect_valid(pop, params);
  // The first H - Hgap hosts were made from 2 (H - Hgap) new symbionts; every offspring
  // holds at least one clone made after them.
  const Id last_initial = 2 * (params.hosts - params.gap);
  for (const Host& h : pop.hosts) {
    if (h.id <= static_cast<Id>(params.hosts - params.gap)) continue;
    EXPECT_GT(h.members.back(), last_initial) << "offspring " << h.id << " has no new symbiont";
  }
}

TEST(SbbVariation, ManyGenerationsKeepEveryInvariant) {
  Params params = small_params();
  params.hosts = 30;
  params.gap = 15;
  params.max_team_size = 5;
  Population pop;
  pop.num_actions = 2;  // two actions: every host must always hold both
  IdCounters ids;
  ProfileArchive archive(20);
  Rng states(7);
  for (int i = 0; i < 20; ++i)
    archive.add(
        std::vector<double>{states.uniform(-5, 5), states.uniform(-5, 5), states.uniform(-5, 5)});
  Breeder breeder(params, 3, ids, archive);
  Rng rng(2);
  breeder.initialise(pop, 1, rng);
  for (int gen = 2; gen <= 40; ++gen) {
    std::map<Id, double> fitness;
    for (Host& h : pop.hosts) {
      fitness[h.id] = rng.uniform01();
      if (rng.bernoulli(0.5)) h.active.insert(h.members.front());
    }
    select(pop, fitness, params.gap);
    ASSERT_EQ(pop.hosts.size(), static_cast<std::size_t>(params.hosts - params.gap));
    prune_inactive(pop);
    pop.collect_garbage();
    expect_valid(pop, params);
    for (const auto& [id, s] : pop.symbionts) EXPECT_GT(s.ref_count, 0);
    breeder.breed(pop, gen, rng);
    ASSERT_EQ(pop.hosts.size(), static_cast<std::size_t>(params.hosts));
    expect_valid(pop, params);
  }
  EXPECT_GT(breeder.stats().clones, 0);
}

TEST(SbbVariation, UniqueBidProfilesRejectBehaviourallyNeutralClones) {
  Params params = small_params();
  Population pop;
  pop.num_actions = 3;
  IdCounters ids;
  ProfileArchive archive(30);
  Rng states(11);
  for (int i = 0; i < 30; ++i)
    archive.add(std::vector<double>{states.uniform(-3, 3), states.uniform(-3, 3)});
  Breeder breeder(params, 2, ids, archive);
  Rng rng(4);
  breeder.initialise(pop, 1, rng);
  for (int gen = 2; gen <= 5; ++gen) {
    std::map<Id, double> fitness;
    for (const Host& h : pop.hosts) fitness[h.id] = rng.uniform01();
    select(pop, fitness, params.gap);
    pop.collect_garbage();
    breeder.breed(pop, gen, rng);
  }
  EXPECT_GT(breeder.stats().profile_retries, 0);  // introns are common: neutral clones occur
  // Only a clone kept after kProfileRetries failed attempts may repeat a profile (such
  // give-ups happen for programs that read no input, whose bid stays constant).
  std::vector<std::vector<double>> profiles;
  long repeats = 0;
  for (const auto& [id, s] : pop.symbionts) {
    const std::vector<double> p = archive.profile(s.program);
    for (const auto& q : profiles) repeats += same_profile(p, q);
    profiles.push_back(p);
  }
  EXPECT_LE(repeats, breeder.stats().profile_give_ups);
  EXPECT_LT(breeder.stats().profile_give_ups, breeder.stats().clones / 10);
}

TEST(SbbVariation, OffspringDrawOnlyFromThePoolAsTheRoundBegan) {
  // Pitfall 6: additions come from the symbionts that existed before this round, so no
  // offspring holds a clone made for another offspring; survivors stay unchanged.
  Params params = small_params();
  params.pma = 1.0;  // add as much as room allows, to give any leak a chance
  Population pop;
  pop.num_actions = 3;
  IdCounters ids;
  ProfileArchive archive(1);
  Breeder breeder(params, 2, ids, archive);
  Rng rng(6);
  breeder.initialise(pop, 1, rng);
  std::map<Id, double> fitness;
  for (const Host& h : pop.hosts) fitness[h.id] = rng.uniform01();
  select(pop, fitness, params.gap);
  pop.collect_garbage();
  std::map<Id, std::vector<Id>> survivors;
  for (const Host& h : pop.hosts) survivors[h.id] = h.members;
  const Id before = ids.next_symbiont;
  breeder.breed(pop, 2, rng);
  std::map<Id, Id> made_for;  // new symbiont -> the offspring holding it
  for (const Host& h : pop.hosts) {
    if (survivors.contains(h.id)) {
      EXPECT_EQ(h.members, survivors[h.id]) << "a survivor changed";
      continue;
    }
    for (Id m : h.members) {
      if (m < before) continue;
      EXPECT_TRUE(made_for.emplace(m, h.id).second)
          << "symbiont " << m << " made for another offspring";
    }
  }
}

// One parent of five members (actions 0, 1, 2, 0, 1) and a spare symbiont in the pool.
struct OneParent {
  Population pop;
  IdCounters ids{2, 7};
  ProfileArchive archive{1};
  OneParent() {
    pop.num_actions = 3;
    for (Id s = 1; s <= 6; ++s)
      add_symbiont(pop, s, static_cast<int>((s - 1) % 3), bid_input(0, 1));
    add_host(pop, 1, {1, 2, 3, 4, 5});
  }
};

TEST(SbbVariation, TheFirstRemovalAndTheFirstAdditionAreCertain) {
  // pmd = pma = 0: exactly one removal (certain when size > 2) and one addition.
  OneParent f;
  Params params = small_params();
  params.hosts = 2;
  params.gap = 1;
  params.pmd = params.pma = 0.0;
  params.pmm = 1.0;  // every member then becomes a clone
  params.unique_bid_profiles = false;
  Breeder breeder(params, 1, f.ids, f.archive);
  Rng rng(3);
  breeder.breed(f.pop, 2, rng);
  const Host& child = f.pop.hosts.back();
  EXPECT_EQ(child.members.size(), 5u);
  for (Id m : child.members) EXPECT_GE(m, 7u) << "pmm = 1 clones every member";
  EXPECT_EQ(f.pop.symbionts.at(1).ref_count, 1) << "the parent's members are untouched";
}

TEST(SbbVariation, RemovalWithPmdOneShrinksToTwoMembersWithTwoActions) {
  OneParent f;
  Params params = small_params();
  params.hosts = 2;
  params.gap = 1;
  params.pmd = 1.0;  // removal continues while size > 2
  params.pma = 0.0;  // then one addition
  params.pmm = 1.0;
  params.pmn = 0.0;
  params.unique_bid_profiles = false;
  Breeder breeder(params, 1, f.ids, f.archive);
  Rng rng(8);
  breeder.breed(f.pop, 2, rng);
  const Host& child = f.pop.hosts.back();
  EXPECT_EQ(child.members.size(), 3u);
  EXPECT_GE(distinct_actions(f.pop, child), 2);
}

TEST(SbbSelection, RemovesTheWorstAndAmongEqualsTheOlderThenSmallerId) {
  Population pop;
  pop.num_actions = 2;
  add_symbiont(pop, 1, 0, bid_input(0, 1));
  add_symbiont(pop, 2, 1, bid_input(0, 1));
  const int births[] = {1, 2, 2, 1, 3};
  for (Id h = 1; h <= 5; ++h) add_host(pop, h, {1, 2}, births[h - 1]);
  const std::map<Id, double> fitness{{1, 0.0}, {2, 0.0}, {3, 0.0}, {4, 0.0}, {5, -1.0}};
  const std::vector<Id> removed = select(pop, fitness, 3);
  // Host 5 is worst; then (fitness 0, gen 1) hosts 1 and 4: the smaller id goes first.
  EXPECT_EQ(removed, (std::vector<Id>{1, 4, 5}));
  ASSERT_EQ(pop.hosts.size(), 2u);
  EXPECT_EQ(pop.hosts[0].id, 2u);
  EXPECT_EQ(pop.hosts[1].id, 3u);
  EXPECT_EQ(pop.symbionts.at(1).ref_count, 2);
}

TEST(SbbSelection, PruningDropsNeverWinningMembersButKeepsTwoActions) {
  Population pop;
  pop.num_actions = 2;
  for (Id s = 1; s <= 4; ++s) add_symbiont(pop, s, s <= 2 ? 0 : 1, bid_input(0, 1));
  add_host(pop, 1, {1, 2, 3, 4});
  pop.hosts[0].active = {1};
  EXPECT_EQ(prune_inactive(pop), 2);
  // 2 goes (action 0 stays with 1); 3 goes (action 1 stays with 4); then two are left.
  EXPECT_EQ(pop.hosts[0].members, (std::vector<Id>{1, 4}));
  pop.collect_garbage();
  EXPECT_EQ(pop.symbionts.size(), 2u);
  pop.check_invariants();
}

}  // namespace
}  // namespace testbed::sbb
