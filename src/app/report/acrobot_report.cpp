// testbed report on acrobot experiments: the champions' time to goal from hanging and
// generalisation share (seed 001 Figs. 2-5 as tables and boxes), compared within a case.
#include "app/report/report_task.hpp"
#include "app/report/summary_stats.hpp"

namespace testbed::cli {

namespace {

std::string acrobot_tables(const ExperimentResults& e, Measures& measures) {
  const Measure time = [](const RunResult& r) { return r.hanging_time_s; };
  const Measure share = [](const RunResult& r) -> std::optional<double> {
    return 100 * r.generalisation_solved;
  };
  measures.push_back({"time to goal from hanging (s)", time});
  measures.push_back({"generalisation starts solved (%)", share});
  std::string s =
      "## Champions (seed 001 Figs. 2–5 as tables)\n\n"
      "Each cell: median [quartiles]; mean ± standard error over runs.\n\n" +
      champions_table(e, "champion reaches the goal from hanging", time,
                      {{"time to goal (s)", time}, {"generalisation starts solved (%)", share}});
  s += "\n### Published figures\n\n"
       "Seed 001 reports, for its value-function comparators (attributed to its reference "
       "[9]; specs/acrobot.md §4), 95 % confidence intervals of the time to goal: Sarsa with "
       "LSTD [16.54, 19.96] s, with RGD [12.35, 15.3] s. The seed's own SBB and NEAT "
       "distributions are in its figures, whose values are not in the specs.\n\n";
  return s;
}

void acrobot_boxes(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) {
  std::string time_rows, gen_rows, tics;
  for (std::size_t c = 0; c < e.configs.size(); ++c) {
    std::vector<double> times, shares;
    for (const RunResult* r : e.finished_runs(e.configs[c])) {
      if (r->hanging_time_s) times.push_back(*r->hanging_time_s);
      shares.push_back(100 * r->generalisation_solved);
    }
    const double x = static_cast<double>(c + 1);
    if (!times.empty()) time_rows += box_row(x, times, e.configs[c]);
    if (!shares.empty()) gen_rows += box_row(x, shares, e.configs[c]);
    tics += (tics.empty() ? "" : ", ") + std::string("'") + e.configs[c] + "' " + num(x);
  }
  if (gen_rows.empty()) return;
  const std::string header = "# x\tmin\tq1\tmedian\tq3\tmax\tlabel\n";
  gp.data("acrobot-time.tsv", header + time_rows);
  gp.data("acrobot-generalisation.tsv", header + gen_rows);
  const std::string setup = "set boxwidth 0.5 absolute\nset xrange [0.4:" +
                            num(static_cast<double>(e.configs.size()) + 0.6) + "]\nset xtics (" +
                            tics + ") rotate by -20\nset xlabel ''\nunset key\n";
  const std::string box =
      "using 1:3:2:6:5 with candlesticks whiskerbars lc rgb '#1f5fbf', '' "
      "using 1:4:4:4:4 with candlesticks lw 2 lc rgb 'black'";
  if (!time_rows.empty()) {
    gp.add("set output '../acrobot-time-to-goal.png'\n" + setup +
           "set ylabel 'time to goal from hanging (s)'\nset title 'Champions: time to reach the "
           "goal from hanging (runs that reached it)'\nplot 'acrobot-time.tsv' " +
           box + "\n");
    plots.push_back({"acrobot-time-to-goal.png",
                     "Time to goal from hanging of each run's final champion (only runs whose "
                     "champion reached the goal; the tables count the others)."});
  }
  gp.add("set output '../acrobot-generalisation.png'\n" + setup +
         "set ylabel 'generalisation starts solved (%)'\nset title 'Champions: share of the 100 "
         "generalisation starts solved within 20 s'\nplot 'acrobot-generalisation.tsv' " +
         box + "\nset key top left box opaque\nset xtics autofreq norotate\nset xrange [*:*]\n");
  plots.push_back({"acrobot-generalisation.png",
                   "Share of the 100 generalisation starts each run's final champion solves "
                   "within 20 s of simulated time."});
}

// Comparisons within one update case (configurations named *-case1 / *-case2).
bool same_case(const std::string& a, const std::string& b) {
  const auto tail = [](const std::string& n) {
    const auto at = n.rfind("case");
    return at == std::string::npos ? std::string() : n.substr(at);
  };
  return tail(a) == tail(b);
}

// The claims' measures (claim_measures.hpp), of the champion at the last reporting point
// (or `back` before it): time to goal from hanging (a failure counts at the episode
// limit), generalisation starts solved, whether it reaches the goal.
std::optional<double> hanging_time(const RunResult& r, const std::string&, int back) {
  const AcrobotReport* a = from_end(r.acrobot_reports, back);
  if (a == nullptr) return std::nullopt;
  return a->hanging_s;
}

std::optional<double> generalisation(const RunResult& r, const std::string&, int back) {
  const AcrobotReport* a = from_end(r.acrobot_reports, back);
  return a ? std::optional<double>(100 * a->generalisation_solved) : std::nullopt;
}

std::optional<double> reaches_goal(const RunResult& r, const std::string&, int back) {
  const AcrobotReport* a = from_end(r.acrobot_reports, back);
  return a ? std::optional<double>(a->hanging_solved ? 1.0 : 0.0) : std::nullopt;
}

bool failed_to_reach_goal(const RunResult& r) {
  return !r.acrobot_reports.empty() && !r.acrobot_reports.back().hanging_solved;
}

// Margins of equivalence fixed before the data (claim_measures.hpp).
constexpr MeasureInfo kMeasures[] = {
    {"hanging-time", MeasureArgument::none, "s", 2.0, false, hanging_time, failed_to_reach_goal},
    {"generalisation", MeasureArgument::none, "starts", 10.0, false, generalisation},
    {"reaches-goal", MeasureArgument::none, "runs", 0.15, true, reaches_goal},
    {"size", MeasureArgument::name, "", 0, false, policy_size},
};

}  // namespace

const ReportTask kAcrobotReport{.name = "acrobot",
                                .tables = acrobot_tables,
                                .plots = acrobot_boxes,
                                .comparable = same_case,
                                .claim_measures = kMeasures};

}  // namespace testbed::cli
