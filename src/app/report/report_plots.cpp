#include "app/report/report_plots.hpp"

#include <cstdio>
#include <cstdlib>

#include "app/report/summary_stats.hpp"
#include "app/report/report_task.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace testbed::cli {

namespace fs = std::filesystem;

namespace {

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
  const ReportTask* task = find_report_task(e.task);
  const std::string y = task ? task->fitness_label : ReportTask{}.fitness_label;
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

}  // namespace

std::vector<Plot> write_plots(const ExperimentResults& e) {
  const fs::path plots_dir = e.dir / "plots";
  fs::create_directories(plots_dir);
  Script gp(plots_dir);
  std::vector<Plot> plots;
  learning_curves(e, gp, plots);
  if (const ReportTask* task = find_report_task(e.task); task && task->plots)
    task->plots(e, gp, plots);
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
