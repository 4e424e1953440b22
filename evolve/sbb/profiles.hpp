#pragma once
// Bid-profile uniqueness (specs/sbb.md 2.8): a FIFO of recently seen states; a new
// symbiont whose bids on them all lie within 1e-5 of an existing symbiont's is mutated
// again, so a clone whose change hit only introns does not enter the population.
#include <deque>
#include <span>
#include <vector>

#include "evolve/lgp/program.hpp"

namespace testbed::sbb {

inline constexpr double kProfileTolerance = 1e-5;

class ProfileArchive {
 public:
  explicit ProfileArchive(int capacity) : capacity_(static_cast<std::size_t>(capacity)) {}
  void add(std::span<const double> state);
  bool empty() const { return points_.empty(); }
  const std::deque<std::vector<double>>& points() const { return points_; }
  std::vector<double> profile(const lgp::Program& p) const;

 private:
  std::size_t capacity_;
  std::deque<std::vector<double>> points_;
};

bool same_profile(std::span<const double> a, std::span<const double> b);

}  // namespace testbed::sbb
