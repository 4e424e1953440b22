// testbed report: report.md and PNG plots of an experiment directory.
#include <cstdio>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/report/experiment_results.hpp"
#include "app/report/report_markdown.hpp"
#include "app/report/report_plots.hpp"
#include "core/atomic_file.hpp"

namespace testbed::cli {

int report_command(std::span<const std::string> args) {
  ArgParser parser("testbed report",
                   "Writes DIR/report.md and its PNG plots (gnuplot, pngcairo) from an\n"
                   "experiment directory: learning curves, champion box plots, the field-size\n"
                   "chart or the acrobot distributions, tables beside the published figures,\n"
                   "and Wilcoxon rank-sum tests with Holm's correction. Unfinished runs are\n"
                   "left out and counted.\n\n"
                   "  testbed report DIR");
  std::string dir;
  parser.positional("DIR", "experiment directory (testbed experiment --out DIR)", &dir, true);
  if (!parser.parse(args)) return 0;
  const ExperimentResults e = load_experiment(dir);
  const std::vector<Plot> plots = write_plots(e);
  const std::filesystem::path out = std::filesystem::path(dir) / "report.md";
  write_file_atomic(out, report_markdown(e, plots));
  std::printf("report: %s and %zu plots in %s\n", out.string().c_str(), plots.size(), dir.c_str());
  return 0;
}

}  // namespace testbed::cli
