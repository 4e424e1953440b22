#include "evolve/sbb/sbb_stored_policy.hpp"

#include <cstdio>

#include "core/format.hpp"

namespace testbed::sbb {

namespace {

class StoredSbb final : public StoredPolicy {
 public:
  explicit StoredSbb(std::shared_ptr<const PolicyModel> m) : model_(std::move(m)) {}
  std::string_view algorithm() const override { return "sbb"; }
  std::string_view kind() const override { return "an SBB host hierarchy"; }
  Json to_json() const override { return model_->to_json(); }
  std::unique_ptr<Policy> make_policy() const override { return model_->make_policy(); }

  std::unique_ptr<Policy> make_traced_policy() const override {
    auto policy = model_->make_policy();
    policy->trace([](int level, const Team& team, std::span<const double> bids, int winner) {
      std::printf("  level %d host %llu:", level, static_cast<unsigned long long>(team.host_id));
      for (std::size_t i = 0; i < bids.size(); ++i)
        std::printf(" %s%llu:%.6g", static_cast<int>(i) == winner ? "*" : "",
                    static_cast<unsigned long long>(team.bidders[i].id), bids[i]);
      const Bidder& w = team.bidders[static_cast<std::size_t>(winner)];
      std::printf("  -> symbiont %llu, %s %d\n", static_cast<unsigned long long>(w.id),
                  level == 0 ? "action" : "library host", w.action);
    });
    return policy;
  }

  std::string describe() const override {
    std::string s = formatted("  root host %llu at level %d\n",
                              static_cast<unsigned long long>(model_->root()), model_->level());
    for (const Population& p : model_->levels()) {
      long instructions = 0, effective = 0;
      for (const auto& [id, symbiont] : p.symbionts) {
        instructions += static_cast<long>(symbiont.program.code().size());
        effective += symbiont.program.effective_size();
      }
      s += formatted("  level %d: %zu host%s, %zu symbionts, %ld instructions (%ld effective)\n",
                     p.level, p.hosts.size(), p.hosts.size() == 1 ? "" : "s", p.symbionts.size(),
                     instructions, effective);
    }
    return s;
  }

  std::vector<std::pair<std::string, double>> sizes() const override {
    double symbionts = 0, instructions = 0;
    for (const Population& p : model_->levels())
      for (const auto& [id, symbiont] : p.symbionts) {
        ++symbionts;
        instructions += static_cast<double>(symbiont.program.code().size());
      }
    return {{"symbionts", symbionts},
            {"instructions", instructions},
            {"instructions-per-symbiont", symbionts > 0 ? instructions / symbionts : 0.0}};
  }

  // Hosts are boxes, symbionts ellipses labelled with their action and program size; an
  // edge from a level-1 symbiont leads to the library host it names.
  std::string dot() const override {
    std::string s = "digraph policy {\n  rankdir=LR;\n";
    const auto& levels = model_->levels();
    for (const Population& p : levels) {
      for (const Host& h : p.hosts) {
        s += formatted("  h%llu [shape=box, label=\"host %llu\\nlevel %d\"];\n",
                       static_cast<unsigned long long>(h.id), static_cast<unsigned long long>(h.id),
                       p.level);
        for (Id m : h.members)
          s += formatted("  h%llu -> s%llu;\n", static_cast<unsigned long long>(h.id),
                         static_cast<unsigned long long>(m));
      }
      for (const auto& [id, symbiont] : p.symbionts) {
        const auto sid = static_cast<unsigned long long>(id);
        if (p.level == 0) {
          s += formatted("  s%llu [label=\"symbiont %llu\\naction %d\\n%d/%zu effective\"];\n", sid,
                         sid, symbiont.action, symbiont.program.effective_size(),
                         symbiont.program.code().size());
        } else {
          const Host& library = levels[static_cast<std::size_t>(p.level - 1)]
                                    .hosts[static_cast<std::size_t>(symbiont.action)];
          s += formatted(
              "  s%llu [label=\"symbiont %llu\\n%d/%zu effective\"];\n  s%llu -> h%llu;\n", sid,
              sid, symbiont.program.effective_size(), symbiont.program.code().size(), sid,
              static_cast<unsigned long long>(library.id));
        }
      }
    }
    return s + "}\n";
  }

 private:
  std::shared_ptr<const PolicyModel> model_;
};

}  // namespace

std::shared_ptr<const StoredPolicy> stored_policy(std::shared_ptr<const PolicyModel> model) {
  return std::make_shared<StoredSbb>(std::move(model));
}

}  // namespace testbed::sbb

namespace testbed {
const StoredPolicyFormat kSbbPolicyFormat{
    "sbb", read_stored<sbb::StoredSbb, sbb::PolicyModel, sbb::PolicyModel::from_json>};
}  // namespace testbed
