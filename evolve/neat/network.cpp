#include "evolve/neat/network.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace testbed::neat {

Network::Network(const Genome& g, double bias) : bias_value_(bias) {
  std::map<int, int> index;
  for (const NodeGene& n : g.nodes) {
    const int k = static_cast<int>(index.size());
    index[n.id] = k;
    sensor_.push_back(n.sensor());
    if (n.kind == NodeKind::input) sensor_index_.push_back(k);
    if (n.kind == NodeKind::bias) bias_ = k;
    if (n.kind == NodeKind::output) output_index_.push_back(k);
  }
  inputs_ = static_cast<int>(sensor_index_.size());
  for (const LinkGene& l : g.links)
    if (l.enabled) links_.push_back(Link{index.at(l.in), index.at(l.out), l.weight});
  std::stable_sort(links_.begin(), links_.end(),
                   [](const Link& a, const Link& b) { return a.to < b.to; });
  const std::size_t n = index.size();
  value_.assign(n, 0.0);
  sum_.assign(n, 0.0);
  count_.assign(n, 0);
  active_input_.assign(n, 0);
  outputs_.assign(output_index_.size(), 0.0);
}

void Network::flush() {
  std::fill(value_.begin(), value_.end(), 0.0);
  std::fill(count_.begin(), count_.end(), 0);
  warmed_up_ = false;
}

bool Network::activate(std::span<const double> inputs) {
  for (int i = 0; i < inputs_; ++i) {
    value_[static_cast<std::size_t>(sensor_index_[static_cast<std::size_t>(i)])] =
        inputs[static_cast<std::size_t>(i)];
    count_[static_cast<std::size_t>(sensor_index_[static_cast<std::size_t>(i)])] = 1;
  }
  if (bias_ >= 0) {
    value_[static_cast<std::size_t>(bias_)] = bias_value_;
    count_[static_cast<std::size_t>(bias_)] = 1;
  }
  auto outputs_off = [&] {
    return std::any_of(output_index_.begin(), output_index_.end(),
                       [&](int o) { return count_[static_cast<std::size_t>(o)] == 0; });
  };
  int passes = 0;
  do {
    if (++passes > 20) return false;
    std::fill(sum_.begin(), sum_.end(), 0.0);
    std::fill(active_input_.begin(), active_input_.end(), 0);
    // All sums first, from the current outputs; a source that never activated gives 0
    // and does not make its target active.
    for (const Link& l : links_) {
      const auto from = static_cast<std::size_t>(l.from), to = static_cast<std::size_t>(l.to);
      if (sensor_[from] || count_[from] > 0) active_input_[to] = 1;
      sum_[to] += l.weight * (count_[from] > 0 ? value_[from] : 0.0);
    }
    for (std::size_t k = 0; k < value_.size(); ++k) {
      if (sensor_[k] || !active_input_[k]) continue;
      value_[k] = 1.0 / (1.0 + std::exp(-kSigmoidSlope * sum_[k]));
      ++count_[k];
    }
  } while (!warmed_up_ && outputs_off());
  warmed_up_ = true;
  for (std::size_t o = 0; o < output_index_.size(); ++o)
    outputs_[o] = value_[static_cast<std::size_t>(output_index_[o])];
  return true;
}

int Network::argmax() const {
  return static_cast<int>(std::max_element(outputs_.begin(), outputs_.end()) - outputs_.begin());
}

}  // namespace testbed::neat
