#include "app/report/report_markdown.hpp"

#include <cstdio>
#include <map>

#include "app/report/report_kit.hpp"
#include "app/report/summary_stats.hpp"
#include "app/report/report_task.hpp"
#include "core/rank_sum.hpp"

namespace testbed::cli {

namespace {

struct Comparison {
  std::string what, a, b;
  std::size_t na = 0, nb = 0;
  double median_a = 0, median_b = 0;
  RankSumResult test;
  ShiftEstimate shift;
};

// "+0.92 [-0.16, +2.34]", or the shift alone when the runs are too few for an interval.
std::string shift_cell(const ShiftEstimate& h) {
  if (!h.interval) return with_sign(h.estimate) + " (too few runs)";
  return with_sign(h.estimate) + " [" + with_sign(h.interval->low) + ", " +
         with_sign(h.interval->high) + "]";
}

// Every pair of configurations on each measure (those `comparable`, when given); Holm over
// the whole family.
std::string comparisons_section(const ExperimentResults& e, const Measures& measures,
                                bool (*comparable)(const std::string&, const std::string&)) {
  std::vector<Comparison> all;
  for (const auto& [what, m] : measures)
    for (std::size_t i = 0; i < e.configs.size(); ++i)
      for (std::size_t j = i + 1; j < e.configs.size(); ++j) {
        if (comparable && !comparable(e.configs[i], e.configs[j])) continue;
        const auto a = sample(e, e.configs[i], m), b = sample(e, e.configs[j], m);
        if (a.size() < 2 || b.size() < 2) continue;
        all.push_back({what, e.configs[i], e.configs[j], a.size(), b.size(), five_numbers(a).median,
                       five_numbers(b).median, wilcoxon_rank_sum(a, b),
                       hodges_lehmann_shift(a, b)});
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
       " comparisons of this table. Shift: the Hodges-Lehmann estimate of A - B (the median "
       "of the differences between their runs' values) with its distribution-free 95 % "
       "interval, not adjusted.\n\n"
       "| measure | A | B | median A | median B | shift A - B [95 %] | n A / n B | W (A) | p | "
       "Holm p | at 5 % |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Comparison& c = all[k];
    s += "| " + c.what + " | " + c.a + " | " + c.b + " | " + f2(c.median_a) + " | " +
         f2(c.median_b) + " | " + shift_cell(c.shift) + " | " + std::to_string(c.na) + " / " +
         std::to_string(c.nb) + " | " + f2(c.test.w) + " | " + p_value(c.test.p) +
         (c.test.exact ? " (exact)" : "") + " | " + p_value(holm[k]) + " | " +
         (holm[k] < 0.05 ? "differ" : "not shown to differ") + " |\n";
  }
  return s + "\n";
}

}  // namespace

std::string report_markdown(const ExperimentResults& e, const std::vector<Plot>& plots,
                            const std::string& claims) {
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
                "commit %s), then `testbed report DIR`\n",
                e.spec_file.c_str(), e.scale, e.runs_per_config, e.commit.c_str());
  s += buf;
  // Runs brought in from a batch of another build (after it reproduced some of them) are
  // named with their own build.
  std::map<std::string, int> by_build;
  for (const RunResult& r : e.runs)
    if (r.finished && !r.commit.empty() && r.commit != e.commit) ++by_build[r.commit];
  if (!by_build.empty()) {
    s += "- Finished runs written by other builds:";
    for (const auto& [commit, n] : by_build)
      s += " " + std::to_string(n) + " by " + commit.substr(0, 7) + ";";
    s.back() = '\n';
  }
  s += "\n";
  s += "| configuration | algorithm | finished runs |\n|---|---|---|\n";
  for (const std::string& c : e.configs)
    s += "| " + c + " | " + e.algorithm_of.at(c) + " | " +
         std::to_string(e.finished_runs(c).size()) + " |\n";
  s += "\n";
  // An experiment mixing tasks gets the common parts only.
  const ReportTask* task = find_report_task(e.task);
  Measures measures;
  if (task && task->tables) s += task->tables(e, measures);
  s += claims;
  s += comparisons_section(e, measures, task ? task->comparable : nullptr);
  s += "## Plots\n\n";
  for (const Plot& p : plots) s += "![" + p.file + "](" + p.file + ")\n\n" + p.caption + "\n\n";
  s += "Data behind the plots: `plots/*.tsv`; redraw with `gnuplot plots/report.gp` (from "
       "`plots/`).\n";
  return s;
}

}  // namespace testbed::cli
