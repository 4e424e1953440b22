#include "evolve/distribution/evaluate.hpp"

#include <algorithm>

#include "evolve/distribution/game_pool.hpp"
#include "evolve/play/contestants.hpp"

namespace testbed {

namespace {

// Episode i's policy is contestant i's.
class EpisodePolicies final : public run::Contestants {
 public:
  EpisodePolicies(const PolicyFactory& make, std::size_t episodes)
      : make_(make), episodes_(episodes) {}
  std::size_t size() const override { return episodes_; }
  std::uint64_t id(std::size_t i) const override { return i; }
  std::unique_ptr<Policy> policy(std::size_t i, std::vector<std::uint64_t>*) const override {
    return make_(i);
  }

 private:
  const PolicyFactory& make_;
  std::size_t episodes_;
};

}  // namespace

std::vector<Outcome> evaluate_episodes(const Task& task, const PolicyFactory& make_policy,
                                       std::size_t episodes, std::uint64_t seed, int threads) {
  // The training's game pool, in this process; no more workers (each with its own
  // episode object) than episodes.
  const auto most = static_cast<std::size_t>(std::max(1, threads));
  run::GamePool pool(task, static_cast<int>(std::clamp<std::size_t>(episodes, 1, most)), nullptr);
  std::vector<run::GameJob> jobs(episodes);
  for (std::size_t i = 0; i < episodes; ++i) jobs[i] = {i, {}, stream_key(seed, {i})};
  std::vector<Outcome> outcomes;
  outcomes.reserve(episodes);
  for (run::GameResult& r : pool.play(EpisodePolicies(make_policy, episodes), jobs))
    outcomes.push_back(std::move(r.outcome));
  return outcomes;
}

}  // namespace testbed
