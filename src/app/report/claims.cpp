#include "app/report/claims.hpp"

#include <algorithm>
#include <cmath>

#include "app/report/claim_measures.hpp"
#include "app/report/report_kit.hpp"
#include "core/rank_sum.hpp"
#include "evolve/training/toml_fields.hpp"

namespace testbed::cli {

namespace {

using run::toml_fail;

void check_part_against(const ExperimentResults& e, const ClaimSet& s, const ClaimPart& p,
                        const std::string& where) {
  for (const std::string* config : {&p.a, &p.b}) {
    if (config->empty()) continue;
    if (std::find(e.configs.begin(), e.configs.end(), *config) == e.configs.end())
      toml_fail(s.source, where + (config == &p.a ? "a" : "b"),
                "'" + *config + "' is not a configuration of experiment " + e.name +
                    " (allowed: " + joined(e.configs) + ")");
  }
  const std::vector<std::string> allowed = measure_names(e.task);
  for (const std::string* m : {&p.measure, &p.b_measure, &p.against}) {
    if (m->empty()) continue;
    const std::string name = m->substr(0, m->find(':'));
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const std::string& a) {
      return a.substr(0, a.find(':')) == name;
    });
    if (!ok)
      toml_fail(s.source,
                where + (m == &p.measure ? "measure" : m == &p.b_measure ? "b_measure" : "against"),
                "'" + *m + "' is not a measure of " + e.task +
                    " experiments (allowed: " + joined(allowed) + ")");
  }
  if (const auto runs = e.finished_runs(p.a);
      !p.baselines.empty() && !runs.empty() && !e.baselines.empty()) {
    const double field = field_of(*runs.front(), p.measure);
    const auto at = e.baselines.find(field);
    for (const std::string& b : p.baselines)
      if (at == e.baselines.end() || !at->second.count(b))
        toml_fail(s.source, where + "baseline",
                  "the experiment has no " + b + " baseline on the " + f2(field) +
                      " m field (its spec's tests.baselines)");
  }
}

void check_against(const ExperimentResults& e, const ClaimSet& s) {
  for (std::size_t i = 0; i < s.claims.size(); ++i) {
    const Claim& c = s.claims[i];
    const std::string where = "claim[" + std::to_string(i + 1) + "].";
    for (std::size_t k = 0; k < c.parts.size(); ++k)
      check_part_against(e, s, c.parts[k],
                         c.parts.size() == 1 ? where
                                             : where + "part[" + std::to_string(k + 1) + "].");
  }
}

// The row's test over its parts (an intersection-union test: the claim holds only if
// every part does, so its p is the largest part's); its direction when every part agrees.
void combine(ClaimRow& row) {
  const ClaimKind kind = kind_of(row.claim->expect);
  row.tested = kind == ClaimKind::difference || kind == ClaimKind::equivalence;
  int plus = 0, minus = 0;
  double least_differs = 1;
  row.p = 0;
  for (const PartResult& p : row.parts) {
    if (!p.not_tested.empty()) row.tested = false;
    row.p = std::max(row.p, p.p);
    least_differs = std::min(least_differs, p.p_differs);
    plus += p.direction > 0;
    minus += p.direction < 0;
  }
  // "differs" holds when any part differs: Bonferroni within the row.
  row.p_differs = std::min(1.0, least_differs * static_cast<double>(row.parts.size()));
  if (kind == ClaimKind::difference) row.p_differs = row.p;
  const int n = static_cast<int>(row.parts.size());
  row.lean = plus == n ? "+" : minus == n ? "-" : "mixed";
}

std::string untested_reason(const ClaimRow& row) {
  for (const PartResult& p : row.parts)
    if (!p.not_tested.empty()) return p.not_tested;
  return "";
}

void give_verdict(ClaimRow& row, double alpha) {
  const Claim& c = *row.claim;
  const ClaimKind kind = kind_of(c.expect);
  const std::string& direction = row.lean;
  if (kind == ClaimKind::describe) {
    row.outcome = "description";
    row.verdict = "description (no test)";
    return;
  }
  if (const std::string why = untested_reason(row); !why.empty()) {
    row.outcome = "not tested";
    row.verdict = "not tested: " + why;
    return;
  }
  if (kind == ClaimKind::estimate) {
    const bool inside = std::all_of(row.parts.begin(), row.parts.end(),
                                    [](const PartResult& p) { return p.inside.value_or(false); });
    const bool published = !c.parts.front().published.empty();
    row.outcome = inside ? "inside" : "outside";
    row.verdict = published ? (inside ? "overlaps a published interval" : "overlaps none")
                            : (inside ? "the seed's figure inside our interval"
                                      : "the seed's figure outside our interval");
    return;
  }
  if (kind == ClaimKind::equivalence) {
    if (row.holm_p < alpha) {
      row.outcome = "equivalent";
      row.verdict = "**equivalent**" + std::string(row.holm_differs < alpha
                                                       ? " (a difference inside the margin is "
                                                         "significant too)"
                                                       : "");
    } else if (row.holm_differs < alpha) {
      row.outcome = "differs";
      row.verdict = std::string("**differs**") +
                    (direction == "+" ? " (a above)" : direction == "-" ? " (a below)" : "");
    } else {
      row.outcome = "not shown equivalent";
      row.verdict = "not shown equivalent";
    }
    return;
  }
  const bool shown = row.holm_p < alpha;
  const std::string wanted = c.expect == Expect::less ? "-" : "+";
  if (shown && (c.expect == Expect::differs || direction == wanted)) {
    row.outcome = "reproduced";
    row.verdict = "**reproduced**";
  } else if (shown && direction != "mixed") {
    row.outcome = "reversed";
    row.verdict = "**reversed**";
  } else {
    row.outcome = "not reproduced";
    row.verdict = std::string("not reproduced") +
                  (shown ? " (its parts lean different ways)" : "");
  }
}

std::string runs_cell(const ClaimRow& row, double scale) {
  std::vector<std::string> counts;
  for (const PartResult& p : row.parts) {
    const std::string c = std::to_string(p.runs_a) + (p.runs_b ? " / " + std::to_string(p.runs_b) : "");
    if (std::find(counts.begin(), counts.end(), c) == counts.end()) counts.push_back(c);
  }
  return joined(counts, "; ") + " (scale " + num(scale) + ")";
}

// One part's cell text, prefixed by what it compares when the row has several.
std::string part_cells(const ClaimRow& row, std::string PartResult::*field) {
  const bool measures_differ =
      std::any_of(row.parts.begin(), row.parts.end(),
                  [&](const PartResult& p) { return p.measure != row.parts.front().measure; });
  std::vector<std::string> cells;
  for (const PartResult& p : row.parts) {
    const std::string text = p.*field;
    if (text.empty()) continue;
    const bool named = p.compared.find(p.measure) != std::string::npos;
    const std::string label =
        p.compared + (measures_differ && !named ? " (" + p.measure + ")" : "");
    cells.push_back(row.parts.size() > 1 ? label + ": " + text : text);
  }
  return cells.empty() ? "–" : joined(cells, "; ");
}

}  // namespace

ClaimsTable test_claims(const ExperimentResults& e, const ClaimSet& s) {
  check_against(e, s);
  ClaimsTable t;
  t.claims = &s;
  t.scale = e.scale;
  for (const Claim& c : s.claims) {
    ClaimRow row;
    row.claim = &c;
    for (const ClaimPart& p : c.parts) row.parts.push_back(test_part(e, p, s.alpha));
    combine(row);
    t.rows.push_back(std::move(row));
  }
  // Holm over the rows with a test; for equivalence rows a second pass with their
  // two-sided p in its place gives "differs" at the same family-wise level.
  std::vector<double> p, p_differs;
  for (const ClaimRow& row : t.rows)
    if (row.tested) {
      p.push_back(row.p);
      p_differs.push_back(row.p_differs);
    }
  t.family = p.size();
  const std::vector<double> holm = holm_adjust(p);
  std::vector<double> mixed = p;
  std::size_t k = 0;
  for (ClaimRow& row : t.rows) {
    if (!row.tested) continue;
    row.holm_p = holm[k];
    if (kind_of(row.claim->expect) == ClaimKind::equivalence) {
      mixed[k] = p_differs[k];
      row.holm_differs = holm_adjust(mixed)[k];
      mixed[k] = p[k];
    } else {
      row.holm_differs = row.holm_p;
    }
    ++k;
  }
  for (ClaimRow& row : t.rows) give_verdict(row, s.alpha);
  return t;
}

std::string claims_markdown(const ClaimsTable& t) {
  const ClaimSet& s = *t.claims;
  std::string out =
      "## " + (s.title.empty() ? std::string("The seed's claims") : s.title) +
      "\n\nOne row per claim of `" + s.source + "`, tested on this batch's finished runs at scale " +
      num(t.scale) +
      ". A difference: two configurations by the Wilcoxon rank-sum test, two-sided, with the "
      "Hodges-Lehmann shift and its distribution-free 95 % interval (not adjusted); one "
      "configuration against a number or a baseline by the sign test, two-sided, against the "
      "hardest where the claim names several; a spread by the paired sign test of each run's "
      "distance to its sample's median. An equivalence (\"as good as\", \"at least as\"): two "
      "one-sided rank-sum tests of the shift against margins fixed before the data (keepaway "
      "duration ±1.0 s, generalisation ±10 starts of 100, time to goal ±2.0 s), or of the "
      "difference of two proportions (reaching the goal, ±0.15 of the runs; Newcombe's "
      "interval); an \"at least\" claim one-sided against the lower margin. Time to goal "
      "counts every run: one that never reaches the goal counts at the episode limit. A claim "
      "of several parts holds only if each does (the largest part's p). Holm's correction over "
      "the " +
      std::to_string(t.family) + " rows with a test at " + num(s.alpha) +
      "; estimates and descriptions are not tested and stay out. \"Still changing\": a "
      "configuration whose measure moved between its last two reporting points in "
      "significantly many runs (paired sign test); the verdict stands.\n\n";
  out +=
      "| # | claim | seed | ours | test | p | Holm p | runs (scale) | still changing | verdict |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ClaimRow& row : t.rows) {
    const Claim& c = *row.claim;
    const bool untested = row.outcome == "not tested";
    std::vector<std::string> changing;
    for (const PartResult& p : row.parts)
      changing.insert(changing.end(), p.still_changing.begin(), p.still_changing.end());
    out += table_row({c.id.empty() ? "–" : c.id, c.text, c.seed.empty() ? "–" : c.seed,
                      untested ? "–" : part_cells(row, &PartResult::ours),
                      untested ? "–" : part_cells(row, &PartResult::test),
                      row.tested ? p_value(row.p) : "–", row.tested ? p_value(row.holm_p) : "–",
                      runs_cell(row, t.scale), changing.empty() ? "–" : joined(changing, "; "),
                      row.verdict});
  }
  return out + "\n";
}

Json claims_json(const ClaimsTable& t) {
  Json rows = Json::array();
  for (const ClaimRow& row : t.rows) {
    const Claim& c = *row.claim;
    Json parts = Json::array();
    for (std::size_t i = 0; i < row.parts.size(); ++i) {
      const PartResult& p = row.parts[i];
      const ClaimPart& spec = c.parts[i];
      Json j = p.json;
      j["compared"] = p.compared;
      j["measure"] = spec.measure;
      j["expect"] = expect_name(spec.expect);
      j["a"] = spec.a;
      if (!spec.b.empty()) j["b"] = spec.b;
      j["runs"] = p.runs_b ? Json{p.runs_a, p.runs_b} : Json{p.runs_a};
      j["ours"] = p.ours;
      j["test"] = p.test;
      if (!p.not_tested.empty()) j["not_tested"] = p.not_tested;
      if (kind_of(spec.expect) == ClaimKind::difference ||
          kind_of(spec.expect) == ClaimKind::equivalence) {
        j["p"] = p.p;
        j["direction"] = p.direction;
      }
      if (kind_of(spec.expect) == ClaimKind::equivalence) j["p_differs"] = p.p_differs;
      if (p.inside) j["inside"] = *p.inside;
      j["still_changing"] = p.still_changing;
      parts.push_back(std::move(j));
    }
    Json r = {{"id", c.id},         {"text", c.text},         {"seed", c.seed},
              {"kind", expect_name(c.expect)}, {"tested", row.tested},
              {"outcome", row.outcome}, {"verdict", row.verdict}, {"parts", parts}};
    if (row.tested) {
      r["p"] = row.p;
      r["holm_p"] = row.holm_p;
      if (kind_of(c.expect) == ClaimKind::equivalence) {
        r["p_differs"] = row.p_differs;
        r["holm_p_differs"] = row.holm_differs;
      }
    }
    rows.push_back(std::move(r));
  }
  return Json{{"format", "testbed-claims"}, {"version", 1},
              {"title", t.claims->title},   {"source", t.claims->source},
              {"scale", t.scale},           {"alpha", t.claims->alpha},
              {"holm_family", t.family},    {"rows", rows}};
}

std::string claims_section(const ExperimentResults& e, const ClaimSet& claims) {
  return claims_markdown(test_claims(e, claims));
}

}  // namespace testbed::cli
