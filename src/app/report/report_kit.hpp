#pragma once
// What the report's writers share: number formats, table rows, samples over runs and the
// gnuplot script the plots go into. The tasks' own tables and plots (*_report.cpp) and the
// common parts (report_markdown.cpp, report_plots.cpp) are written with these.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/report/experiment_results.hpp"
#include "core/atomic_file.hpp"
#include "core/names.hpp"

namespace testbed::cli {

std::string f2(double x);
std::string with_sign(double x);  // f2 with a leading "+" for x >= 0
std::string num(double x);        // %.10g, for plot data
std::string p_value(double p);    // %.3f, or %.1e below 0.001
// joined(): core/names.hpp.
// "median [q1, q3]; mean ± se (n N)" of a sample, or a dash.
std::string describe(const std::vector<double>& v);
// "| a | b |\n".
std::string table_row(const std::vector<std::string>& cells);

// One value per run, or nothing for a run that lacks it.
using Measure = std::function<std::optional<double>(const RunResult&)>;
// The measures the rank-sum comparisons test, each with its label.
using Measures = std::vector<std::pair<std::string, Measure>>;
// The measure over the finished runs of one configuration.
std::vector<double> sample(const ExperimentResults& e, const std::string& config, const Measure& m);
// The champions' table: its header row and, per configuration, its finished runs, how
// many of them have `counted` (reached the goal, solved), and each column's measure
// described (columns: header and measure).
std::string champions_table(const ExperimentResults& e, const std::string& counted_header,
                            const Measure& counted, const Measures& columns);

std::string colour(std::size_t i);  // the i-th configuration's plot colour
// "x min q1 median q3 max label" of a sample, one box of a candlestick plot.
std::string box_row(double x, const std::vector<double>& v, const std::string& label);

struct Plot {
  std::string file;     // PNG name in the experiment directory
  std::string caption;  // for report.md
};

// The gnuplot script of the report's plots and the data files beside it (DIR/plots/).
class Script {
 public:
  explicit Script(const std::filesystem::path& plots) : plots_(plots) {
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
  std::filesystem::path plots_;
  std::string text_;
};

}  // namespace testbed::cli
