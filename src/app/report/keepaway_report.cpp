// testbed report on keepaway experiments: champion tests at each reporting point (seed 000
// Fig. 1 layout), final champions on other fields, the baselines, and their plots.
#include <cstdlib>
#include <set>

#include "app/report/report_task.hpp"
#include "app/report/summary_stats.hpp"
#include "sims/keepaway/params.hpp"

namespace testbed::cli {

namespace {

std::string keepaway_tables(const ExperimentResults& e, Measures& measures) {
  std::set<std::pair<int, int>> points;
  for (const RunResult& r : e.runs)
    for (const ChampionTest& t : r.champions) points.insert({t.phase, t.generation});
  std::string s =
      "## Champion tests (seed 000 Fig. 1 layout)\n\n"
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
       "Seed 000's Table 2 (each learner's champion, averaged over 1000 test games; the "
       "simulated hours its training took), beside the rcssserver v19 baselines of "
       "specs/keepaway.md §7. Table 2's learners ran on older soccer servers than this "
       "simulator models, so their absolute seconds compare across simulators:\n\n"
       "| policy / learner | published mean episode duration | simulated hours | source |\n"
       "|---|---|---|---|\n"
       "| HyperNEAT, bird's-eye view | 15.4 s | unknown | seed 000 Table 2 |\n"
       "| EANT | 14.9 s | ≈ 200 h | seed 000 Table 2 |\n"
       "| NEAT | 14.1 s | ≈ 800 h | seed 000 Table 2 |\n"
       "| Sarsa with RBF | 12.5 s | ≈ 50 h | seed 000 Table 2 |\n"
       "| Hand-coded (rcssserver v19) | 11.3 ± 0.35 s | – | specs/keepaway.md §7, measured |\n"
       "| Random (rcssserver v19) | 5.08 ± 0.08 s | – | specs/keepaway.md §7, measured |\n"
       "| Always Hold (rcssserver v19) | 2.91 ± 0.05 s | – | specs/keepaway.md §7, measured |\n\n";
  if (!e.baselines.empty())
    s += "This simulator's own baselines are in the table above (docs/keepaway.md's "
         "calibration compares them with the rcssserver figures).\n\n";
  else if (!e.baselines_asked)
    s += "This batch's spec asks for no baselines of its own ([tests] baselines).\n\n";
  else
    s += "This simulator's own baselines are written when the batch's last run has "
         "finished (baselines.json); this batch has none yet.\n\n";
  return s;
}

void champion_boxes(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) {
  std::string plot_cmd, tics;
  double x = 1;
  std::set<std::pair<int, int>> points;
  for (const RunResult& r : e.runs)
    for (const ChampionTest& t : r.champions) points.insert({t.phase, t.generation});
  if (points.empty()) return;
  const double width = 0.8 / static_cast<double>(e.configs.size());
  for (std::size_t c = 0; c < e.configs.size(); ++c) {
    std::string rows;
    const auto runs = e.finished_runs(e.configs[c]);
    double px = 1;
    for (const auto& [phase, gen] : points) {
      std::vector<double> v;
      for (const RunResult* r : runs)
        for (const ChampionTest& t : r->champions)
          if (t.phase == phase && t.generation == gen) v.push_back(t.mean);
      const double at = px - 0.4 + width * (static_cast<double>(c) + 0.5);
      if (!v.empty()) rows += box_row(at, v, "");
      ++px;
    }
    if (rows.empty()) continue;
    const std::string file = "champions-" + e.configs[c] + ".tsv";
    gp.data(file, "# x\tmin\tq1\tmedian\tq3\tmax\tlabel\n" + rows);
    const std::string style = " lc rgb '" + colour(c) + "'";
    plot_cmd += (plot_cmd.empty() ? "" : ", ") + std::string("'") + file +
                "' using 1:3:2:6:5 with candlesticks whiskerbars" + style + " title '" +
                e.configs[c] +
                "', '' using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black' notitle";
  }
  for (const auto& [phase, gen] : points) {
    tics += (tics.empty() ? "" : ", ") + std::string("\"phase ") + std::to_string(phase) +
            "\\ngen " + std::to_string(gen) + "\" " + num(x);
    ++x;
  }
  gp.add(
      "set output '../champions-box.png'\nset xlabel ''\nset ylabel 'champion test mean (s)'\n"
      "set title 'Champion test games at each reporting point (one box per run set)'\n"
      "set boxwidth " +
      num(width * 0.9) + " absolute\nset xrange [0.4:" + num(x - 0.4) + "]\nset xtics (" + tics +
      ")\nset bmargin 6\nplot " + plot_cmd +
      "\nset xtics autofreq\nset xrange [*:*]\nunset bmargin\n");
  plots.push_back({"champions-box.png",
                   "Champion test performance at each reporting point: boxes are quartiles over "
                   "runs, the black bar the median, whiskers the minimum and maximum (each run "
                   "contributes its champion's mean over the test games)."});
}

void field_chart(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) {
  std::set<double> fields;
  for (const RunResult& r : e.runs)
    for (const auto& [f, m] : r.other_fields) fields.insert(f);
  if (fields.empty()) return;
  for (const RunResult& r : e.runs)
    if (r.trained_field > 0) fields.insert(r.trained_field);
  std::string plot_cmd;
  for (std::size_t c = 0; c < e.configs.size(); ++c) {
    std::string rows = "# field_m\tq1\tmedian\tq3\n";
    for (double f : fields) {
      std::vector<double> v;
      for (const RunResult* r : e.finished_runs(e.configs[c])) {
        if (r->other_fields.count(f))
          v.push_back(r->other_fields.at(f));
        else if (f == r->trained_field && !r->champions.empty())
          v.push_back(r->champions.back().mean);  // the final champion's own test
      }
      if (v.empty()) continue;
      const FiveNumbers s = five_numbers(v);
      rows += num(f) + "\t" + num(s.q1) + "\t" + num(s.median) + "\t" + num(s.q3) + "\n";
    }
    const std::string file = "fields-" + e.configs[c] + ".tsv";
    gp.data(file, rows);
    plot_cmd += (plot_cmd.empty() ? "" : ", ") + std::string("'") + file +
                "' using 1:3:2:4 with yerrorlines lw 2 lc rgb '" + colour(c) + "' title '" +
                e.configs[c] + " (median, quartiles)'";
  }
  std::map<std::string, std::string> baseline_rows;
  for (const auto& [f, by_name] : e.baselines)
    for (const auto& [name, b] : by_name)
      baseline_rows[name] += num(f) + "\t" + num(b.mean) + "\t" + num(b.stderr_) + "\n";
  std::size_t k = 0;
  for (const auto& [name, rows] : baseline_rows) {
    const std::string file = "fields-baseline-" + name + ".tsv";
    gp.data(file, "# field_m\tmean\tstderr\n" + rows);
    plot_cmd += ", '" + file + "' using 1:2:3 with yerrorlines dt 2 lc rgb '" +
                std::string(k == 0   ? "#555555"
                            : k == 1 ? "#999999"
                                     : "#333333") +
                "' pt " + std::to_string(4 + 2 * k) + " title '" + name + "'";
    ++k;
  }
  gp.add(
      "set output '../fields.png'\nset xlabel 'field side (m)'\nset ylabel 'mean episode duration "
      "(s)'\n"
      "set xrange [" +
      num(*fields.begin() - 2) + ":" + num(*fields.rbegin() + 2) +
      "]\n"
      "set title 'Final champions on other field sizes, without retraining'\nplot " +
      plot_cmd + "\n");
  plots.push_back({"fields.png",
                   "Final champions on each field size (median and quartiles over runs of each "
                   "champion's test mean; the trained field is the champion's own test) beside "
                   "the baselines (mean and standard error)."});
}

void plots(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) {
  champion_boxes(e, gp, plots);
  field_chart(e, gp, plots);
}

// The side the run trained on, read as training read it (its default and bounds).
double trained_field(ConfigReader& reader) { return keepaway::read_params(reader).length; }

// The claims' measures (claim_measures.hpp): the final champion's test, each phase's last
// champion, the final champion on a field, and the simulated hours to a phase's end.
std::optional<double> final_test(const RunResult& r, const std::string&, int back) {
  const ChampionTest* t = from_end(r.champions, back);
  return t ? std::optional<double>(t->mean) : std::nullopt;
}

std::optional<double> phase_end(const RunResult& r, const std::string& arg, int back) {
  if (back > 0) return std::nullopt;  // one value per run
  const int phase = std::atoi(arg.c_str());
  std::optional<double> last;
  for (const ChampionTest& t : r.champions)
    if (t.phase == phase) last = t.mean;
  return last;
}

std::optional<double> on_field(const RunResult& r, const std::string& arg, int back) {
  if (back > 0) return std::nullopt;
  const double side = std::strtod(arg.c_str(), nullptr);
  if (r.other_fields.count(side)) return r.other_fields.at(side);
  if (side == r.trained_field) return final_test(r, "", 0);
  return std::nullopt;
}

// The simulated hours at the end of phase `arg`: the last generation of that phase.
std::optional<double> phase_hours(const RunResult& r, const std::string& arg, int back) {
  if (back > 0) return std::nullopt;
  const int phase = std::atoi(arg.c_str());
  std::optional<double> hours;
  for (const CurvePoint& p : r.curve)
    if (p.step <= phase * r.generations_per_phase) hours = p.sim_hours;
  if (r.curve.empty() || r.curve.back().step < phase * r.generations_per_phase)
    return std::nullopt;  // the run never finished that phase
  return hours;
}

// Margins of equivalence fixed before the data (claim_measures.hpp): 1.0 s.
constexpr MeasureInfo kMeasures[] = {
    {"final", MeasureArgument::none, "s", 1.0, false, final_test},
    {"phase-end", MeasureArgument::level, "s", 1.0, false, phase_end},
    {"field", MeasureArgument::side, "s", 1.0, false, on_field},
    {"phase-hours", MeasureArgument::level, "h", 0, false, phase_hours},
};

}  // namespace

const ReportTask kKeepawayReport{.name = "keepaway",
                                 .fitness_label = "best host's mean episode duration (s)",
                                 .tables = keepaway_tables,
                                 .plots = plots,
                                 .trained_field = trained_field,
                                 .claim_measures = kMeasures};

}  // namespace testbed::cli
