#include "app/report/report_markdown.hpp"

#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>

#include "app/report/summary_stats.hpp"
#include "core/rank_sum.hpp"

namespace testbed::cli {

namespace {

std::string f2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string p_value(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, p < 0.001 ? "%.1e" : "%.3f", p);
  return buf;
}

// "median [q1, q3], mean +- se (n)" of a sample, or a dash.
std::string describe(const std::vector<double>& v) {
  if (v.empty()) return "—";
  const FiveNumbers f = five_numbers(v);
  return f2(f.median) + " [" + f2(f.q1) + ", " + f2(f.q3) + "]; " + f2(f.mean) + " ± " + f2(f.se) +
         " (n " + std::to_string(f.n) + ")";
}

// "| a | b |\n". Built with append(): g++ 12 warns falsely (-Wrestrict) on + chains here.
std::string table_row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& c : cells) row.append(" ").append(c).append(" |");
  return row.append("\n");
}

// One sample per configuration, or nothing for a run that lacks the value.
using Measure = std::function<std::optional<double>(const RunResult&)>;

std::vector<double> sample(const ExperimentResults& e, const std::string& config,
                           const Measure& m) {
  std::vector<double> v;
  for (const RunResult* r : e.finished_runs(config))
    if (const auto x = m(*r)) v.push_back(*x);
  return v;
}

struct Comparison {
  std::string what, a, b;
  std::size_t na = 0, nb = 0;
  double median_a = 0, median_b = 0;
  RankSumResult test;
};

// Every pair of configurations on each measure; Holm over the whole family.
std::string comparisons_section(
    const ExperimentResults& e, const std::vector<std::pair<std::string, Measure>>& measures,
    const std::function<bool(const std::string&, const std::string&)>& pair_ok) {
  std::vector<Comparison> all;
  for (const auto& [what, m] : measures)
    for (std::size_t i = 0; i < e.configs.size(); ++i)
      for (std::size_t j = i + 1; j < e.configs.size(); ++j) {
        if (!pair_ok(e.configs[i], e.configs[j])) continue;
        const auto a = sample(e, e.configs[i], m), b = sample(e, e.configs[j], m);
        if (a.size() < 2 || b.size() < 2) continue;
        all.push_back({what, e.configs[i], e.configs[j], a.size(), b.size(), five_numbers(a).median,
                       five_numbers(b).median, wilcoxon_rank_sum(a, b)});
      }
  std::string s = "## Statistical tests\n\n";
  if (all.empty())
    return s + "Too few finished runs (at least 2 per configuration) to compare.\n\n";
  std::vector<double> p;
  for (const Comparison& c : all) p.push_back(c.test.p);
  const std::vector<double> holm = holm_adjust(p);
  s += "Wilcoxon rank-sum tests, two-sided, between configurations (exact null "
       "distribution without ties, otherwise the normal approximation with tie and "
       "continuity corrections); p-values adjusted by Holm's method over all " +
       std::to_string(all.size()) +
       " comparisons of this table.\n\n"
       "| measure | A | B | median A | median B | n A / n B | W (A) | p | Holm p | at 5 % |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Comparison& c = all[k];
    s += "| " + c.what + " | " + c.a + " | " + c.b + " | " + f2(c.median_a) + " | " +
         f2(c.median_b) + " | " + std::to_string(c.na) + " / " + std::to_string(c.nb) + " | " +
         f2(c.test.w) + " | " + p_value(c.test.p) + (c.test.exact ? " (exact)" : "") + " | " +
         p_value(holm[k]) + " | " + (holm[k] < 0.05 ? "differ" : "not shown to differ") + " |\n";
  }
  return s + "\n";
}

std::string keepaway_tables(const ExperimentResults& e,
                            std::vector<std::pair<std::string, Measure>>& measures) {
  std::set<std::pair<int, int>> points;
  for (const RunResult& r : e.runs)
    for (const ChampionTest& t : r.champions) points.insert({t.phase, t.generation});
  std::string s =
      "## Champion tests (seed 000 Table 2 layout)\n\n"
      "Each cell: median [quartiles]; mean ± standard error over runs of the champion's mean "
      "episode duration in seconds over its test games.\n\n| reporting point |";
  for (const std::string& c : e.configs) s += " " + c + " |";
  s += "\n|---|";
  for (std::size_t i = 0; i < e.configs.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& [phase, gen] : points) {
    const std::string label = "phase " + std::to_string(phase) + " gen " + std::to_string(gen);
    const Measure m = [phase = phase, gen = gen](const RunResult& r) -> std::optional<double> {
      for (const ChampionTest& t : r.champions)
        if (t.phase == phase && t.generation == gen) return t.mean;
      return std::nullopt;
    };
    measures.push_back({label + " champion (s)", m});
    std::vector<std::string> cells{label};
    for (const std::string& c : e.configs) cells.push_back(describe(sample(e, c, m)));
    s += table_row(cells);
  }
  std::set<double> fields;
  for (const RunResult& r : e.runs)
    for (const auto& [f, v] : r.other_fields) fields.insert(f);
  for (double f : fields) {
    const Measure m = [f](const RunResult& r) -> std::optional<double> {
      if (r.other_fields.count(f)) return r.other_fields.at(f);
      return std::nullopt;
    };
    const std::string label = "final champion on " + f2(f) + " m";
    measures.push_back({label + " (s)", m});
    std::vector<std::string> cells{label};
    for (const std::string& c : e.configs) cells.push_back(describe(sample(e, c, m)));
    s += table_row(cells);
  }
  s += "\n";
  if (!e.baselines.empty()) {
    s += "### Baselines on the same fields (" + std::to_string(e.baseline_games) +
         " games each; mean ± standard error, s)\n\n| field (m) |";
    const auto& first = e.baselines.begin()->second;
    for (const auto& [name, b] : first) s += " " + name + " |";
    s += "\n|---|";
    for (std::size_t i = 0; i < first.size(); ++i) s += "---|";
    s += "\n";
    for (const auto& [f, by_name] : e.baselines) {
      std::vector<std::string> cells{f2(f)};
      for (const auto& [name, b] : by_name) cells.push_back(f2(b.mean) + " ± " + f2(b.stderr_));
      s += table_row(cells);
    }
    s += "\n";
  }
  s += "### Published figures (3v2, 20 × 20 m)\n\n"
       "Seed 000's own Table 2 values are not in the specs this project was given "
       "(specs/keepaway.md, specs/sbb.md), so they are not quoted here. For scale, the "
       "figures the keepaway spec does record (section 7; [U] = unverified secondary "
       "source):\n\n"
       "| policy / learner | published mean episode duration | source |\n|---|---|---|\n"
       "| Always Hold (rcssserver v19) | 2.91 ± 0.05 s | specs/keepaway.md §7, measured |\n"
       "| Random (rcssserver v19) | 5.08 ± 0.08 s | specs/keepaway.md §7, measured |\n"
       "| Hand-coded (rcssserver v19) | 11.3 ± 0.35 s | specs/keepaway.md §7, measured |\n"
       "| Sarsa(λ), linear tile coding | ≈ 12–14 s after 15–30 simulated h | AB05 [U] |\n"
       "| NEAT | 14.1 s | TWS06 via VS10 [U] |\n"
       "| EANT | 14.9 s | Metzen et al. 2008 via VS10 [U] |\n"
       "| HyperNEAT, bird's-eye view | 15.4 s | VS10 [U] |\n\n"
       "This simulator's own baselines are in the table above (README \"Keepaway "
       "calibration\" compares them with the rcssserver figures).\n\n";
  return s;
}

std::string acrobot_tables(const ExperimentResults& e,
                           std::vector<std::pair<std::string, Measure>>& measures) {
  const Measure time = [](const RunResult& r) { return r.hanging_time_s; };
  const Measure share = [](const RunResult& r) -> std::optional<double> {
    return 100 * r.generalisation_solved;
  };
  measures.push_back({"time to goal from hanging (s)", time});
  measures.push_back({"generalisation starts solved (%)", share});
  std::string s =
      "## Champions (seed 001 Figs. 2–5 as tables)\n\n"
      "Each cell: median [quartiles]; mean ± standard error over runs.\n\n"
      "| configuration | finished runs | champion reaches the goal from hanging | time to goal "
      "(s) | generalisation starts solved (%) |\n|---|---|---|---|---|\n";
  for (const std::string& c : e.configs) {
    const auto runs = e.finished_runs(c);
    std::size_t reached = 0;
    for (const RunResult* r : runs) reached += r->hanging_time_s.has_value();
    s += "| " + c + " | " + std::to_string(runs.size()) + " | " + std::to_string(reached) + " | " +
         describe(sample(e, c, time)) + " | " + describe(sample(e, c, share)) + " |\n";
  }
  s += "\n### Published figures\n\n"
       "Seed 001 reports, for its value-function comparators (attributed to its reference "
       "[9]; specs/acrobot.md §4), 95 % confidence intervals of the time to goal: Sarsa with "
       "LSTD [16.54, 19.96] s, with RGD [12.35, 15.3] s. The seed's own SBB and NEAT "
       "distributions are in its figures, whose values are not in the specs.\n\n";
  return s;
}

std::string doublepole_tables(const ExperimentResults& e,
                              std::vector<std::pair<std::string, Measure>>& measures) {
  const Measure evaluations = [](const RunResult& r) { return r.evaluations_to_solve; };
  const Measure general = [](const RunResult& r) -> std::optional<double> {
    return r.generalisation_starts;
  };
  measures.push_back({"evaluations to solve", evaluations});
  measures.push_back({"generalisation starts balanced (of 625)", general});
  std::string s =
      "## Champions (docs/doublepole.md)\n\n"
      "Each cell: median [quartiles]; mean ± standard error over runs (evaluations: over the "
      "solved runs).\n\n"
      "| configuration | finished runs | solved | evaluations to solve | generalisation starts "
      "balanced (of 625) |\n|---|---|---|---|---|\n";
  for (const std::string& c : e.configs) {
    const auto runs = e.finished_runs(c);
    std::size_t solved = 0;
    for (const RunResult* r : runs) solved += r->evaluations_to_solve.has_value();
    s += table_row({c, std::to_string(runs.size()), std::to_string(solved),
                    describe(sample(e, c, evaluations)), describe(sample(e, c, general))});
  }
  s += "\n### Published figures\n\n"
       "Stanley & Miikkulainen 2002 (Evolutionary Computation 10(2)), as recalled in issue 17 "
       "(not checked against the paper): NEAT solves double-pole balancing with velocities in "
       "3 600 evaluations on average, with no failures, and without velocities in 33 184, its "
       "champions balancing 286 of the 625 generalisation starts.\n\n";
  return s;
}

// Comparisons within one update case (configurations named *-case1 / *-case2).
bool same_case(const std::string& a, const std::string& b) {
  const auto tail = [](const std::string& n) {
    const auto at = n.rfind("case");
    return at == std::string::npos ? std::string() : n.substr(at);
  };
  return tail(a) == tail(b);
}

}  // namespace

std::string report_markdown(const ExperimentResults& e, const std::vector<Plot>& plots) {
  std::string s = "# Experiment report: " + e.name + "\n\n";
  if (!e.description.empty()) s += e.description + "\n\n";
  std::size_t finished = 0;
  double hours = 0, wall = 0;
  for (const RunResult& r : e.runs) {
    finished += r.finished;
    hours += r.sim_hours;
    wall += r.wall_s;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "- Scale: **%g** (generations of every phase, reporting generations and test-game "
                "counts multiplied by it, rounded up; populations, games per generation and runs "
                "unchanged)\n- Runs per configuration: **%d**; finished: %zu of %zu\n"
                "- Simulated time over all runs: %.1f h; wall time of the runs: %.0f s\n",
                e.scale, e.runs_per_config, finished, e.runs.size(), hours, wall);
  s += buf;
  std::snprintf(buf, sizeof buf,
                "- Made with: `testbed experiment %s --out DIR --scale %g --runs %d` (build of "
                "commit %s), then `testbed report DIR`\n\n",
                e.spec_file.c_str(), e.scale, e.runs_per_config, e.commit.c_str());
  s += buf;
  s += "| configuration | algorithm | finished runs |\n|---|---|---|\n";
  for (const std::string& c : e.configs)
    s += "| " + c + " | " + e.algorithm_of.at(c) + " | " +
         std::to_string(e.finished_runs(c).size()) + " |\n";
  s += "\n";
  std::vector<std::pair<std::string, Measure>> measures;
  using PairFilter = std::function<bool(const std::string&, const std::string&)>;
  const PairFilter any_pair = [](const std::string&, const std::string&) { return true; };
  PairFilter pairs = any_pair;
  if (e.task == "keepaway") {
    s += keepaway_tables(e, measures);
  } else if (e.task == "doublepole") {
    s += doublepole_tables(e, measures);
  } else {
    s += acrobot_tables(e, measures);
    pairs = same_case;
  }
  s += comparisons_section(e, measures, pairs);
  s += "## Plots\n\n";
  for (const Plot& p : plots) s += "![" + p.file + "](" + p.file + ")\n\n" + p.caption + "\n\n";
  s += "Data behind the plots: `plots/*.tsv`; redraw with `gnuplot plots/report.gp` (from "
       "`plots/`).\n";
  return s;
}

}  // namespace testbed::cli
