#include "evolve/sbb/population_json.hpp"

#include <algorithm>
#include <limits>

namespace testbed::sbb {

namespace {
constexpr long kMaxId = std::numeric_limits<long>::max();
constexpr long kMaxGeneration = 1L << 30;
}  // namespace

Json population_to_json(const Population& p, bool training_state) {
  Json hosts = Json::array(), symbionts = Json::array();
  for (const Host& h : p.hosts) {
    Json jh{{"id", h.id}, {"birth_gen", h.birth_gen}, {"members", h.members}};
    if (training_state) jh["active"] = std::vector<Id>(h.active.begin(), h.active.end());
    hosts.push_back(std::move(jh));
  }
  for (const auto& [id, s] : p.symbionts)
    symbionts.push_back({{"id", id},
                         {"action", s.action},
                         {"birth_gen", s.birth_gen},
                         {"program", s.program.code()}});
  return Json{{"level", p.level}, {"hosts", hosts}, {"symbionts", symbionts}};
}

Population population_from_json(const Json& doc, int level, int num_actions, int registers,
                                int inputs, std::string_view source, const std::string& where) {
  Population p;
  p.level = level;
  p.num_actions = num_actions;
  if (json_integer_field(doc, "level", source, where, 0, 16) != level)
    json_error(source, where + "'level' must be " + std::to_string(level));
  const Json& js = json_field(doc, "symbionts", source, where);
  const Json& jh = json_field(doc, "hosts", source, where);
  if (!js.is_array() || !jh.is_array())
    json_error(source, where + "'symbionts' and 'hosts' must be arrays");
  for (std::size_t k = 0; k < js.size(); ++k) {
    const std::string w = where + "symbionts[" + std::to_string(k) + "] ";
    Symbiont s;
    s.id = static_cast<Id>(json_integer_field(js[k], "id", source, w, 1, kMaxId));
    s.action = static_cast<int>(json_integer_field(js[k], "action", source, w, 0, num_actions - 1));
    s.birth_gen =
        static_cast<int>(json_integer_field(js[k], "birth_gen", source, w, 0, kMaxGeneration));
    const Json& code = json_field(js[k], "program", source, w);
    if (!code.is_array() || code.empty() || code.size() > 100000)
      json_error(source, w + "'program' must be a non-empty array of instructions");
    std::vector<lgp::Instruction> instructions;
    for (std::size_t i = 0; i < code.size(); ++i)
      instructions.push_back(static_cast<lgp::Instruction>(json_integer(
          code[i], source, w + "program[" + std::to_string(i) + "] (a 23-bit instruction)", 0,
          lgp::kInstructionMask)));
    s.program = lgp::Program(std::move(instructions), registers, inputs);
    if (!p.symbionts.emplace(s.id, std::move(s)).second)
      json_error(source, w + "repeats a symbiont id");
  }
  for (std::size_t k = 0; k < jh.size(); ++k) {
    const std::string w = where + "hosts[" + std::to_string(k) + "] ";
    Host h;
    h.id = static_cast<Id>(json_integer_field(jh[k], "id", source, w, 1, kMaxId));
    h.birth_gen =
        static_cast<int>(json_integer_field(jh[k], "birth_gen", source, w, 0, kMaxGeneration));
    auto ids = [&](const char* key) {
      std::vector<Id> out;
      const Json& a = json_field(jh[k], key, source, w);
      if (!a.is_array()) json_error(source, w + "'" + key + "' must be an array of symbiont ids");
      for (const Json& m : a) {
        const auto id = static_cast<Id>(json_integer(m, source, w + key, 1, kMaxId));
        if (!p.symbionts.contains(id))
          json_error(source,
                     w + key + ": " + std::to_string(id) + " is not a symbiont of this level");
        out.push_back(id);
      }
      if (!std::is_sorted(out.begin(), out.end()) ||
          std::adjacent_find(out.begin(), out.end()) != out.end())
        json_error(source, w + "'" + key + "' must be ascending without repeats");
      return out;
    };
    h.members = ids("members");
    if (h.members.size() < 2) json_error(source, w + "'members' must list at least 2 symbionts");
    if (jh[k].contains("active"))
      for (Id a : ids("active")) h.active.insert(a);
    if (!p.hosts.empty() && h.id <= p.hosts.back().id)
      json_error(source, w + "host ids must be ascending");
    p.add_host(std::move(h));
  }
  return p;
}

}  // namespace testbed::sbb
