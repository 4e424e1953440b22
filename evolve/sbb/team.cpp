#include "evolve/sbb/team.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace testbed::sbb {

Team compile_host(const Population& pop, const Host& host) {
  Team t;
  t.host_id = host.id;
  std::vector<const Symbiont*> members;
  for (Id m : host.members) members.push_back(&pop.symbionts.at(m));
  std::sort(members.begin(), members.end(), [](const Symbiont* a, const Symbiont* b) {
    return std::make_tuple(a->program.effective_size(), a->program.inputs_read(), -a->birth_gen,
                           a->id) < std::make_tuple(b->program.effective_size(),
                                                    b->program.inputs_read(), -b->birth_gen, b->id);
  });
  for (const Symbiont* s : members) t.bidders.push_back(Bidder{&s->program, s->action, s->id});
  return t;
}

std::vector<Team> compile(const Population& pop) {
  std::vector<Team> teams;
  teams.reserve(pop.hosts.size());
  for (const Host& h : pop.hosts) teams.push_back(compile_host(pop, h));
  return teams;
}

SbbPolicy::SbbPolicy(const Team& root, int level, std::span<const std::vector<Team>> libraries)
    : root_(&root), level_(level), libraries_(libraries) {
  if (level < 0 || static_cast<std::size_t>(level) > libraries.size())
    throw std::invalid_argument("SbbPolicy: level " + std::to_string(level) +
                                " without its libraries");
}

int SbbPolicy::winner(const Team& t, std::span<const double> obs) {
  bids_.resize(t.bidders.size());
  std::size_t best = 0;
  for (std::size_t i = 0; i < t.bidders.size(); ++i) {
    bids_[i] = t.bidders[i].program->run(obs);
    if (bids_[i] > bids_[best]) best = i;
  }
  return static_cast<int>(best);
}

int SbbPolicy::act(std::span<const double> obs) {
  const Team* team = root_;
  for (int level = level_;; --level) {
    const int w = winner(*team, obs);
    const Bidder& b = team->bidders[static_cast<std::size_t>(w)];
    if (tracer_) tracer_(level, *team, bids_, w);
    if (level == level_ && winners_) winners_->push_back(b.id);
    if (level == 0) return b.action;
    team = &libraries_[static_cast<std::size_t>(level - 1)][static_cast<std::size_t>(b.action)];
  }
}

}  // namespace testbed::sbb
