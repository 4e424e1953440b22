#include "evolve/sbb/variation.hpp"

#include <algorithm>
#include <set>

namespace testbed::sbb {

namespace {

int distinct_actions(const Population& pop, const std::vector<Id>& members) {
  std::set<int> actions;
  for (Id m : members) actions.insert(pop.symbionts.at(m).action);
  return static_cast<int>(actions.size());
}

template <class T>
const T& pick(const std::vector<T>& v, Rng& rng) {
  return v[rng.below(v.size())];
}

// A uniform action in [0, n) other than `current` (n >= 2).
int other_action(int current, int n, Rng& rng) {
  int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)));
  return a >= current ? a + 1 : a;
}

}  // namespace

Breeder::Breeder(const Params& params, int inputs, IdCounters& ids, const ProfileArchive& profiles)
    : params_(params), inputs_(inputs), ids_(ids), archive_(profiles) {}

bool Breeder::unique(const std::vector<double>& profile) const {
  for (const auto& [id, other] : profiles_)
    if (same_profile(profile, other)) return false;
  return true;
}

Symbiont Breeder::new_symbiont(lgp::Program program, int action, int generation, Rng& rng) {
  if (params_.unique_bid_profiles && !archive_.empty()) {
    std::vector<double> profile = archive_.profile(program);
    int tries = 0;
    while (!unique(profile)) {
      if (++tries > kProfileRetries) {
        ++stats_.profile_give_ups;
        break;
      }
      ++stats_.profile_retries;
      program = lgp::vary(program, params_.program, rng);
      profile = archive_.profile(program);
    }
    profiles_[ids_.next_symbiont] = std::move(profile);
  }
  Symbiont s;
  s.id = ids_.next_symbiont++;
  s.program = std::move(program);
  s.action = action;
  s.birth_gen = generation;
  return s;
}

void Breeder::initialise(Population& pop, int generation, Rng& rng) {
  profiles_.clear();
  const int n = params_.hosts - params_.gap;
  std::vector<std::vector<Id>> teams(static_cast<std::size_t>(n));
  std::map<Id, int> refs;
  std::vector<Id> made;
  for (auto& team : teams) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(pop.num_actions)));
    const int b = other_action(a, pop.num_actions, rng);
    for (int action : {a, b}) {
      Symbiont s = new_symbiont(
          lgp::random_program(params_.program.max_size, params_.registers, inputs_, rng), action,
          generation, rng);
      team.push_back(s.id);
      refs[s.id] = 1;
      made.push_back(s.id);
      pop.symbionts.emplace(s.id, std::move(s));
    }
  }
  // Grow towards a random size from the symbionts just made: a 10-round tournament
  // among random non-members prefers an action the host lacks, then fewer references.
  for (auto& team : teams) {
    const auto target = static_cast<std::size_t>(
        rng.below(static_cast<std::uint64_t>(params_.init_max_team_size) + 1));
    while (team.size() < target && team.size() < made.size()) {
      auto non_member = [&] {
        for (;;) {
          const Id c = pick(made, rng);
          if (std::find(team.begin(), team.end(), c) == team.end()) return c;
        }
      };
      std::set<int> actions;
      for (Id m : team) actions.insert(pop.symbionts.at(m).action);
      auto better = [&](Id x, Id y) {
        const bool nx = !actions.contains(pop.symbionts.at(x).action),
                   ny = !actions.contains(pop.symbionts.at(y).action);
        if (nx != ny) return nx;
        return refs[x] < refs[y];
      };
      Id best = non_member();
      for (int round = 0; round < 10; ++round) {
        const Id c = non_member();
        if (better(c, best)) best = c;
      }
      team.push_back(best);
      ++refs[best];
    }
  }
  for (auto& team : teams) {
    Host h;
    h.id = ids_.next_host++;
    h.birth_gen = generation;
    h.members = team;
    std::sort(h.members.begin(), h.members.end());
    pop.add_host(std::move(h));
  }
  breed(pop, generation, rng);
}

void Breeder::breed(Population& pop, int generation, Rng& rng) {
  profiles_.clear();
  if (params_.unique_bid_profiles && !archive_.empty())
    for (const auto& [id, s] : pop.symbionts) profiles_[id] = archive_.profile(s.program);
  std::vector<Id> parents, pool;
  for (const Host& h : pop.hosts) parents.push_back(h.id);
  for (const auto& [id, s] : pop.symbionts) pool.push_back(id);
  while (static_cast<int>(pop.hosts.size()) < params_.hosts)
    pop.add_host(offspring(pop, parents, pool, generation, rng));
}

// New clones go into the population's symbiont map at once, unheld until the host is
// added; nothing else of the population changes here.
Host Breeder::offspring(Population& pop, const std::vector<Id>& parents,
                        const std::vector<Id>& pool, int generation, Rng& rng) {
  const Host& parent = *pop.find_host(pick(parents, rng));
  std::vector<Id> members = parent.members;
  const auto omega = static_cast<std::size_t>(params_.max_team_size);

  // 6.1: the first removal is certain when there are more than two members.
  for (double b = 1.0; rng.uniform01() < b && members.size() > 2; b *= params_.pmd) {
    std::vector<std::size_t> removable;
    for (std::size_t i = 0; i < members.size(); ++i) {
      std::vector<Id> rest = members;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      if (distinct_actions(pop, rest) >= 2) removable.push_back(i);
    }
    if (removable.empty()) break;
    members.erase(members.begin() + static_cast<std::ptrdiff_t>(pick(removable, rng)));
  }
  // 6.2: additions from the pool as it was when this round began.
  for (double b = 1.0;
       rng.uniform01() < b && members.size() < omega && members.size() < pool.size();
       b *= params_.pma) {
    for (;;) {
      const Id c = pick(pool, rng);
      if (std::find(members.begin(), members.end(), c) == members.end()) {
        members.push_back(c);
        break;
      }
    }
  }
  // 6.3: replace members by mutated clones, at least one per offspring.
  bool cloned = false;
  while (!cloned) {
    const std::vector<Id> snapshot = members;
    for (Id m : snapshot) {
      if (!rng.bernoulli(params_.pmm)) continue;
      const Symbiont& original = pop.symbionts.at(m);
      int action = original.action;
      const lgp::Program program = lgp::vary(original.program, params_.program, rng);
      std::erase(members, m);
      if (rng.bernoulli(params_.pmn)) {
        std::set<int> others;
        for (Id k : members) others.insert(pop.symbionts.at(k).action);
        // A draw that would leave one distinct action is redrawn, a few times at most.
        bool changed = false;
        for (int attempt = 0; attempt < kActionRedraws && !changed; ++attempt) {
          const int drawn =
              params_.literal_action_mutation
                  ? static_cast<int>(rng.below(static_cast<std::uint64_t>(pop.num_actions)))
                  : other_action(action, pop.num_actions, rng);
          if (others.size() >= 2 || (others.size() == 1 && !others.contains(drawn))) {
            action = drawn;
            changed = true;
          }
        }
        if (!changed) ++stats_.action_guard_skips;
      }
      Symbiont c = new_symbiont(program, action, generation, rng);
      ++stats_.clones;
      members.push_back(c.id);
      pop.symbionts.emplace(c.id, std::move(c));
      cloned = true;
    }
  }
  Host h;
  h.id = ids_.next_host++;
  h.birth_gen = generation;
  h.members = std::move(members);
  std::sort(h.members.begin(), h.members.end());
  return h;
}

}  // namespace testbed::sbb
