#pragma once
// Hosts compiled for bidding, and the (hierarchical) SBB policy (specs/sbb.md 9.1, 10):
// every member bids on the state, the highest bid wins; at level 0 the winner's action
// is the atomic action, above it the index of a library host that decides in turn, on
// the same state, every decision.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "evolve/play/policy.hpp"
#include "evolve/sbb/model.hpp"

namespace testbed::sbb {

struct Bidder {
  const lgp::Program* program;
  int action;
  Id id;
};

// A host's members in tie-break order, so the first highest bid wins: smaller effective
// program, then fewer inputs read, then younger, then smaller id. (Kelly's comparator
// also ranks by host references; we leave that out because it changes as other hosts
// come and go, and a saved champion must replay exactly as it played in training.)
struct Team {
  Id host_id = 0;
  std::vector<Bidder> bidders;
};

// Points into `pop`'s symbionts: valid while they are.
Team compile_host(const Population& pop, const Host& host);
std::vector<Team> compile(const Population& pop);

// Called for each level a decision passes through, top level first.
using BidTracer =
    std::function<void(int level, const Team& team, std::span<const double> bids, int winner)>;

class SbbPolicy final : public Policy {
 public:
  // `root` decides at `level`; libraries[l] holds the level-l hosts (l < level). All must
  // outlive the policy.
  SbbPolicy(const Team& root, int level, std::span<const std::vector<Team>> libraries);

  std::string name() const override { return "sbb host " + std::to_string(root_->host_id); }
  int act(std::span<const double> observation) override;

  // Appends the id of every root member that wins a bid (training marks them active).
  void record_winners(std::vector<Id>* out) { winners_ = out; }
  void trace(BidTracer tracer) { tracer_ = std::move(tracer); }

 private:
  int winner(const Team& t, std::span<const double> obs);

  const Team* root_;
  int level_;
  std::span<const std::vector<Team>> libraries_;
  std::vector<double> bids_;
  std::vector<Id>* winners_ = nullptr;
  BidTracer tracer_;
};

}  // namespace testbed::sbb
