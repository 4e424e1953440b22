#include "evolve/play/episode_stats.hpp"

#include <cmath>

namespace testbed {

EpisodeStats summarise(const std::vector<Outcome>& outcomes) {
  EpisodeStats s;
  s.episodes = outcomes.size();
  if (outcomes.empty()) return s;
  double sum = 0;
  for (const Outcome& o : outcomes) {
    sum += o.reward;
    s.simulated_s += o.simulated_s;
    s.out += o.end_cause == "out";
    s.taken += o.end_cause == "taken";
    s.limit += o.end_cause == "limit";
    s.success += o.success;
  }
  const double n = static_cast<double>(s.episodes);
  s.mean = sum / n;
  double ss = 0;
  for (const Outcome& o : outcomes) ss += (o.reward - s.mean) * (o.reward - s.mean);
  s.sd = s.episodes > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.se = s.sd / std::sqrt(n);
  s.out /= n;
  s.taken /= n;
  s.limit /= n;
  s.success /= n;
  return s;
}

Json to_json(const EpisodeStats& s) {
  return Json{{"episodes", s.episodes},
              {"mean", s.mean},
              {"stderr", s.se},
              {"std", s.sd},
              {"out_fraction", s.out},
              {"taken_fraction", s.taken},
              {"limit_fraction", s.limit},
              {"sim_hours", s.simulated_s / 3600.0}};
}

}  // namespace testbed
