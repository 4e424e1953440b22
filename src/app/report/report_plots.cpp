#include "app/report/report_plots.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "app/report/summary_stats.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace testbed::cli {

namespace fs = std::filesystem;

namespace {

const char* kPalette[] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad", "#d68910", "#117a65"};

std::string colour(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof *kPalette)]; }

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string num(double x) { return fmt("%.10g", x); }

// Median and quartiles over the finished runs at each step all of them reached.
std::string curve_table(const std::vector<const RunResult*>& runs) {
  std::string out = "# step\tmedian_sim_hours\tq1\tmedian\tq3\n";
  std::size_t steps = runs.empty() ? 0 : runs.front()->curve.size();
  for (const RunResult* r : runs) steps = std::min(steps, r->curve.size());
  for (std::size_t i = 0; i < steps; ++i) {
    std::vector<double> best, hours;
    for (const RunResult* r : runs) {
      best.push_back(r->curve[i].best);
      hours.push_back(r->curve[i].sim_hours);
    }
    const FiveNumbers f = five_numbers(best);
    out += std::to_string(runs.front()->curve[i].step) + "\t" + num(five_numbers(hours).median) +
           "\t" + num(f.q1) + "\t" + num(f.median) + "\t" + num(f.q3) + "\n";
  }
  return out;
}

std::string box_row(double x, const std::vector<double>& v, const std::string& label) {
  const FiveNumbers f = five_numbers(v);
  return num(x) + "\t" + num(f.min) + "\t" + num(f.q1) + "\t" + num(f.median) + "\t" + num(f.q3) +
         "\t" + num(f.max) + "\t\"" + label + "\"\n";
}

class Script {
 public:
  explicit Script(const fs::path& plots) : plots_(plots) {
    text_ =
        "# Written by testbed report; run `gnuplot report.gp` in this directory to redraw.\n"
        "set terminal pngcairo size 900,540 font 'sans,11'\n"
        "set grid ytics lc rgb '#dddddd'\n"
        "set key top left box opaque\n"
        "set style fill solid 0.35 border -1\n";
  }
  void data(const std::string& name, const std::string& text) {
    write_file_atomic(plots_ / name, text);
  }
  void add(const std::string& s) { text_ += s; }
  void finish() { write_file_atomic(plots_ / "report.gp", text_); }

 private:
  fs::path plots_;
  std::string text_;
};

void learning_curves(const ExperimentResults& e, Script& gp, std::vector<Plot>& plots) {
  std::string by_gen, by_hours;
  for (std::size_t c = 0; c < e.configs.size(); ++c) {
    const auto runs = e.finished_runs(e.configs[c]);
    if (runs.empty()) continue;
    const std::string file = "curve-" + e.configs[c] + ".tsv";
    gp.data(file, curve_table(runs));
    const std::string style = " lc rgb '" + colour(c) + "'";
    const std::string title = e.configs[c] + " (" + std::to_string(runs.size()) + " runs)";
    by_gen += (by_gen.empty() ? "" : ", ") + std::string("'") + file +
              "' using 1:3:5 with filledcurves fs transparent solid 0.2" + style +
              " notitle, '' using 1:4 with lines lw 2" + style + " title '" + title + "'";
    by_hours += (by_hours.empty() ? "" : ", ") + std::string("'") + file +
                "' using 2:3:5 with filledcurves fs transparent solid 0.2" + style +
                " notitle, '' using 2:4 with lines lw 2" + style + " title '" + title + "'";
  }
  if (by_gen.empty()) return;
  const std::string y =
      e.task == "keepaway" ? "best host's mean episode duration (s)" : "best host's fitness";
  gp.add(
      "set output '../learning-generations.png'\nset xlabel 'generation (all phases)'\nset ylabel "
      "\"" +
      y + "\"\nset title 'Learning curves: median and quartiles over runs'\nplot " + by_gen + "\n");
  gp.add(
      "set output '../learning-hours.png'\nset xlabel 'simulated hours (median over runs)'\nplot " +
      by_hours + "\n");
  plots.push_back({"learning-generations.png",
                   "Learning curves against generations: median (line) and quartiles (band) over "
                   "the finished runs of the best host's score in each generation."});
  plots.push_back({"learning-hours.png", "The same curves against simulated hours."});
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

}  // namespace

std::vector<Plot> write_plots(const ExperimentResults& e) {
  const fs::path plots_dir = e.dir / "plots";
  fs::create_directories(plots_dir);
  Script gp(plots_dir);
  std::vector<Plot> plots;
  learning_curves(e, gp, plots);
  if (e.task == "keepaway") {
    champion_boxes(e, gp, plots);
    field_chart(e, gp, plots);
  } else if (e.task != "doublepole") {  // the double pole's champions are the tables' alone
    acrobot_boxes(e, gp, plots);
  }
  gp.finish();
  const std::string cmd = "cd '" + plots_dir.string() + "' && gnuplot report.gp";
  const int rc = std::system(cmd.c_str());
  if (rc != 0)
    throw UserError("'" + cmd + "' failed (exit status " + std::to_string(rc) +
                    "); is gnuplot installed (scripts/setup installs gnuplot-nox)? The data and "
                    "the script are in " +
                    plots_dir.string());
  return plots;
}

}  // namespace testbed::cli
