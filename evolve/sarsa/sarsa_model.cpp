#include "evolve/sarsa/sarsa_model.hpp"

#include <limits>

namespace testbed::sarsa {

std::unique_ptr<SarsaAgents> frozen_agents(const Model& m) {
  return std::make_unique<SarsaAgents>(m.params, *m.coder, m.num_actions, m.num_agents, m.values);
}

std::unique_ptr<Policy> frozen_policy(const Model& m) { return frozen_agents(m); }

namespace {
Json tilings(const TileCoder& c) {
  Json out = Json::array();
  for (const TilingGroup& g : c.groups())
    out.push_back({{"vars", g.vars}, {"tilings", g.tilings}, {"widths", g.widths}});
  return out;
}
}  // namespace

Json model_to_json(const Model& m) {
  Json groups = Json::array();
  for (const auto& w : m.values.weights) {
    Json pairs = Json::array();
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i] != 0.0) pairs.push_back({i, w[i]});
    groups.push_back(std::move(pairs));
  }
  return Json{{"alpha", m.params.alpha},
              {"gamma", m.params.gamma},
              {"lambda", m.params.lambda},
              {"epsilon", m.params.epsilon},
              {"frozen_epsilon", m.params.frozen_epsilon},
              {"tilings", m.params.tilings},
              {"memory_bits", m.params.memory_bits},
              {"shared", m.params.shared},
              {"agents", m.num_agents},
              {"tile_groups", tilings(*m.coder)},
              {"weights", groups}};
}

Model model_from_json(const Json& doc, int inputs, int num_actions, std::string_view src,
                      const std::string& w) {
  Model m;
  m.num_actions = num_actions;
  auto number = [&](const char* key, double lo, double hi) {
    return json_number_field(doc, key, src, w, lo, hi);
  };
  m.params.alpha = number("alpha", 0, 1e6);
  m.params.gamma = number("gamma", 0, 1);
  m.params.lambda = number("lambda", 0, 1);
  m.params.epsilon = number("epsilon", 0, 1);
  m.params.frozen_epsilon = number("frozen_epsilon", 0, 1);
  m.params.tilings = static_cast<int>(json_integer_field(doc, "tilings", src, w, 1, 4096));
  m.params.memory_bits = static_cast<int>(json_integer_field(doc, "memory_bits", src, w, 4, 26));
  m.params.shared = json_boolean_field(doc, "shared", src, w);
  m.num_agents = static_cast<int>(json_integer_field(doc, "agents", src, w, 1, 64));
  const Json& jg = json_field(doc, "tile_groups", src, w);
  if (!jg.is_array() || jg.empty()) json_error(src, w + "'tile_groups' must be a non-empty array");
  std::vector<TilingGroup> tg;
  for (const Json& g : jg) {
    TilingGroup t;
    t.tilings = static_cast<int>(
        json_integer(json_field(g, "tilings", src, w), src, w + "tile group tilings", 1, 4096));
    const Json& vars = json_field(g, "vars", src, w);
    const Json& widths = json_field(g, "widths", src, w);
    if (!vars.is_array() || !widths.is_array() || vars.empty() || vars.size() > 8 ||
        vars.size() != widths.size())
      json_error(src, w + "a tile group needs 1 to 8 'vars' and as many 'widths'");
    for (const Json& v : vars)
      t.vars.push_back(
          static_cast<int>(json_integer(v, src, w + "tile group variable", 0, inputs - 1)));
    for (const Json& x : widths)
      t.widths.push_back(json_number(x, src, w + "tile width", 1e-9, 1e9));
    tg.push_back(std::move(t));
  }
  m.coder = std::make_shared<const TileCoder>(std::move(tg), m.params.memory_bits);
  const Json& groups = json_field(doc, "weights", src, w);
  const std::size_t expected = m.params.shared ? 1 : static_cast<std::size_t>(m.num_agents);
  if (!groups.is_array() || groups.size() != expected)
    json_error(src, w + "'weights' must hold " + std::to_string(expected) + " weight set(s)");
  const long size = 1L << m.params.memory_bits;
  for (const Json& g : groups) {
    std::vector<double> table(static_cast<std::size_t>(size), 0.0);
    if (!g.is_array()) json_error(src, w + "a weight set must be an array of [index, weight]");
    for (const Json& p : g) {
      if (!p.is_array() || p.size() != 2) json_error(src, w + "a weight must be [index, weight]");
      const long i = json_integer(p[0], src, w + "weight index", 0, size - 1);
      table[static_cast<std::size_t>(i)] = json_number(p[1], src, w + "weight", -1e300, 1e300);
    }
    m.values.weights.push_back(std::move(table));
  }
  return m;
}

}  // namespace testbed::sarsa
