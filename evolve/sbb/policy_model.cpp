#include "evolve/sbb/policy_model.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "core/error.hpp"
#include "evolve/sbb/population_json.hpp"

namespace testbed::sbb {

PolicyModel::PolicyModel(std::vector<Population> levels, Id root)
    : levels_(std::move(levels)), root_(root) {
  if (levels_.empty()) throw std::invalid_argument("PolicyModel: no levels");
  const Host* r = levels_.back().find_host(root);
  if (!r) throw std::invalid_argument("PolicyModel: root host not in the top level");
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) libraries_.push_back(compile(levels_[l]));
  root_team_ = compile_host(levels_.back(), *r);
}

std::unique_ptr<SbbPolicy> PolicyModel::make_policy() const {
  return std::make_unique<SbbPolicy>(root_team_, level(), libraries_);
}

PolicyModel PolicyModel::extract(const Population& top, Id root,
                                 std::span<const Population> libraries) {
  const Host* r = top.find_host(root);
  if (!r) throw std::invalid_argument("PolicyModel::extract: no host " + std::to_string(root));
  std::vector<Population> levels(static_cast<std::size_t>(top.level) + 1);
  // Walk down: the hosts needed at each level, as indices into that library.
  std::vector<const Host*> needed{r};
  const Population* source = &top;
  for (int l = top.level; l >= 0; --l) {
    Population& out = levels[static_cast<std::size_t>(l)];
    out.level = l;
    out.num_actions = source->num_actions;
    std::set<int> below;
    for (const Host* h : needed)
      for (Id m : h->members) {
        const Symbiont& s = source->symbionts.at(m);
        out.symbionts.emplace(m, s).first->second.ref_count = 0;
        below.insert(s.action);
      }
    for (const Host* h : needed) {
      Host copy = *h;
      copy.active.clear();
      out.add_host(std::move(copy));
    }
    if (l == 0) break;
    const Population& lib = libraries[static_cast<std::size_t>(l - 1)];
    // Renumber this level's actions to positions among the kept library hosts.
    std::map<int, int> renumber;
    needed.clear();
    for (int a : below) {
      renumber[a] = static_cast<int>(needed.size());
      needed.push_back(&lib.hosts.at(static_cast<std::size_t>(a)));
    }
    for (auto& [id, s] : out.symbionts) s.action = renumber.at(s.action);
    out.num_actions = static_cast<int>(needed.size());
    source = &lib;
  }
  return PolicyModel(std::move(levels), root);
}

Json PolicyModel::to_json() const {
  Json levels = Json::array();
  for (const Population& p : levels_) levels.push_back(population_to_json(p, false));
  const int registers = levels_.front().symbionts.empty()
                            ? lgp::kMaxRegisters
                            : levels_.front().symbionts.begin()->second.program.registers();
  return Json{{"root", root_}, {"registers", registers}, {"levels", levels}};
}

PolicyModel PolicyModel::from_json(const Json& doc, int inputs, int num_actions,
                                   std::string_view source) {
  const auto registers = static_cast<int>(json_integer(json_field(doc, "registers", source), source,
                                                       "registers", 1, lgp::kMaxRegisters));
  const Json& jl = json_field(doc, "levels", source);
  if (!jl.is_array() || jl.empty() || jl.size() > 16)
    json_error(source, "'levels' must be an array of 1 to 16 levels");
  std::vector<Population> levels;
  for (std::size_t l = 0; l < jl.size(); ++l) {
    const int actions = l == 0 ? num_actions : static_cast<int>(levels.back().hosts.size());
    levels.push_back(population_from_json(jl[l], static_cast<int>(l), actions, registers, inputs,
                                          source, "levels[" + std::to_string(l) + "]: "));
    if (levels.back().hosts.empty())
      json_error(source, "levels[" + std::to_string(l) + "]: no hosts");
  }
  const auto root_id = static_cast<Id>(json_integer(json_field(doc, "root", source), source, "root",
                                                    1, std::numeric_limits<long>::max()));
  if (levels.back().hosts.size() != 1 || levels.back().hosts.front().id != root_id)
    json_error(source, "the top level must hold exactly the root host " + std::to_string(root_id));
  return PolicyModel(std::move(levels), root_id);
}

}  // namespace testbed::sbb
