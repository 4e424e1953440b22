// testbed report: report.md and PNG plots of an experiment directory.
#include <cstdio>

#include "app/args.hpp"
#include "app/commands.hpp"
#include "app/report/claims.hpp"
#include "app/report/experiment_results.hpp"
#include "app/report/report_markdown.hpp"
#include "app/report/report_plots.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace testbed::cli {

int report_command(std::span<const std::string> args) {
  ArgParser parser("testbed report",
                   "Writes DIR/report.md and its PNG plots (gnuplot, pngcairo) from an\n"
                   "experiment directory: learning curves, champion box plots, the field-size\n"
                   "chart or the acrobot distributions, tables beside the published figures,\n"
                   "and Wilcoxon rank-sum tests with Holm's correction. Unfinished runs are\n"
                   "left out and counted. With --claims, a table tests a seed's claims one\n"
                   "row each (e.g. assets/experiments/seed000-keepaway.claims.toml), also\n"
                   "written as DIR/claims.json; --json prints that table instead of the\n"
                   "line saying what was written.\n\n"
                   "  testbed report DIR [--claims FILE [--json]]");
  std::string dir, claims_file;
  bool json = false;
  parser.positional("DIR", "experiment directory (testbed experiment --out DIR)", &dir, true);
  parser.option("--claims", "FILE", "claims to test (TOML: [claims] and [[claim]] tables)",
                [&](const std::string& v) { claims_file = v; });
  parser.flag("--json", "print the claims table as JSON (with --claims)", &json);
  if (!parser.parse(args)) return 0;
  if (json && claims_file.empty()) throw UsageError("--json goes with --claims FILE");
  // The claims are read and checked before anything is written.
  const std::optional<ClaimSet> claims =
      claims_file.empty() ? std::nullopt : std::optional<ClaimSet>(read_claims(claims_file));
  const ExperimentResults e = load_experiment(dir);
  std::optional<ClaimsTable> table;
  if (claims) table = test_claims(e, *claims);
  const std::vector<Plot> plots = write_plots(e);
  const std::filesystem::path out = std::filesystem::path(dir) / "report.md";
  write_file_atomic(out, report_markdown(e, plots, table ? claims_markdown(*table) : ""));
  if (table) {
    const std::string text = claims_json(*table).dump(2) + "\n";
    write_file_atomic(std::filesystem::path(dir) / "claims.json", text);
    if (json) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
  }
  std::printf("report: %s and %zu plots in %s\n", out.string().c_str(), plots.size(), dir.c_str());
  return 0;
}

}  // namespace testbed::cli
