#include "evolve/sbb/profiles.hpp"

#include <cmath>

namespace testbed::sbb {

void ProfileArchive::add(std::span<const double> state) {
  points_.emplace_back(state.begin(), state.end());
  while (points_.size() > capacity_) points_.pop_front();
}

std::vector<double> ProfileArchive::profile(const lgp::Program& p) const {
  std::vector<double> bids;
  bids.reserve(points_.size());
  for (const auto& s : points_) bids.push_back(p.run(s));
  return bids;
}

bool same_profile(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::fabs(a[i] - b[i]) <= kProfileTolerance)) return false;
  return true;
}

}  // namespace testbed::sbb
