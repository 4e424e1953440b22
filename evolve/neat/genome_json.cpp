#include "evolve/neat/genome_json.hpp"

#include <algorithm>
#include <limits>

namespace testbed::neat {

namespace {
const char* kind_name(NodeKind k) {
  switch (k) {
    case NodeKind::input:
      return "input";
    case NodeKind::bias:
      return "bias";
    case NodeKind::output:
      return "output";
    default:
      return "hidden";
  }
}
}  // namespace

Json genome_to_json(const Genome& g) {
  Json nodes = Json::array(), links = Json::array();
  for (const NodeGene& n : g.nodes) nodes.push_back({n.id, kind_name(n.kind)});
  for (const LinkGene& l : g.links)
    links.push_back({{"in", l.in},
                     {"out", l.out},
                     {"weight", l.weight},
                     {"enabled", l.enabled},
                     {"recurrent", l.recurrent},
                     {"innovation", l.innovation},
                     {"mutation_num", l.mutation_num}});
  return Json{{"id", g.id}, {"nodes", nodes}, {"links", links}};
}

Genome genome_from_json(const Json& doc, int inputs, int outputs, std::string_view source,
                        const std::string& where) {
  constexpr long kMax = std::numeric_limits<int>::max();
  Genome g;
  g.id = static_cast<std::uint64_t>(
      json_integer_field(doc, "id", source, where, 0, std::numeric_limits<long>::max()));
  const Json& nodes = json_field(doc, "nodes", source, where);
  if (!nodes.is_array()) json_error(source, where + "'nodes' must be an array of [id, kind]");
  for (const Json& n : nodes) {
    if (!n.is_array() || n.size() != 2 || !n[1].is_string())
      json_error(source, where + "a node must be [id, kind]");
    const int id = static_cast<int>(json_integer(n[0], source, where + "node id", 1, kMax));
    const std::string kind = n[1].get<std::string>();
    NodeKind k;
    if (kind == "input")
      k = NodeKind::input;
    else if (kind == "bias")
      k = NodeKind::bias;
    else if (kind == "output")
      k = NodeKind::output;
    else if (kind == "hidden")
      k = NodeKind::hidden;
    else
      json_error(source, where + "node kind '" + kind + "' (allowed: input, bias, output, hidden)");
    if (!g.nodes.empty() && id <= g.nodes.back().id)
      json_error(source, where + "node ids must be ascending");
    g.nodes.push_back({id, k});
  }
  const auto count = [&](NodeKind k) {
    return std::count_if(g.nodes.begin(), g.nodes.end(),
                         [&](const NodeGene& n) { return n.kind == k; });
  };
  if (count(NodeKind::input) != inputs || count(NodeKind::output) != outputs ||
      count(NodeKind::bias) != 1)
    json_error(source, where + "the genome must have " + std::to_string(inputs) +
                           " inputs, one bias and " + std::to_string(outputs) + " outputs");
  const Json& links = json_field(doc, "links", source, where);
  if (!links.is_array()) json_error(source, where + "'links' must be an array");
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::string w = where + "links[" + std::to_string(k) + "] ";
    const Json& l = links[k];
    LinkGene gene{};
    gene.in = static_cast<int>(json_integer_field(l, "in", source, w, 1, kMax));
    gene.out = static_cast<int>(json_integer_field(l, "out", source, w, 1, kMax));
    const NodeGene* in = g.node(gene.in);
    const NodeGene* out = g.node(gene.out);
    if (!in || !out) json_error(source, w + "links a node the genome does not have");
    if (out->sensor()) json_error(source, w + "ends at a sensor");
    gene.weight = json_number_field(l, "weight", source, w, -1e6, 1e6);
    gene.mutation_num = json_number_field(l, "mutation_num", source, w, -1e6, 1e6);
    gene.innovation = static_cast<int>(json_integer_field(l, "innovation", source, w, 1, kMax));
    gene.enabled = json_boolean_field(l, "enabled", source, w);
    gene.recurrent = json_boolean_field(l, "recurrent", source, w);
    if (!g.links.empty() && gene.innovation < g.links.back().innovation)
      json_error(source, w + "links must be in ascending innovation order");
    g.links.push_back(gene);
  }
  return g;
}

}  // namespace testbed::neat
