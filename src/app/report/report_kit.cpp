#include "app/report/report_kit.hpp"

#include <cstdio>

#include "app/report/summary_stats.hpp"

namespace testbed::cli {

namespace {

const char* kPalette[] = {"#1f5fbf", "#c0392b", "#27ae60", "#8e44ad", "#d68910", "#117a65"};

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

}  // namespace

std::string f2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string num(double x) { return fmt("%.10g", x); }

std::string with_sign(double x) { return (x >= 0 ? "+" : "") + f2(x); }

std::string p_value(double p) { return fmt(p < 0.001 ? "%.1e" : "%.3f", p); }

std::string describe(const std::vector<double>& v) {
  if (v.empty()) return "—";
  const FiveNumbers f = five_numbers(v);
  return f2(f.median) + " [" + f2(f.q1) + ", " + f2(f.q3) + "]; " + f2(f.mean) + " ± " + f2(f.se) +
         " (n " + std::to_string(f.n) + ")";
}

// Built with append(): g++ 12 warns falsely (-Wrestrict) on + chains here.
std::string table_row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& c : cells) row.append(" ").append(c).append(" |");
  return row.append("\n");
}

std::vector<double> sample(const ExperimentResults& e, const std::string& config,
                           const Measure& m) {
  std::vector<double> v;
  for (const RunResult* r : e.finished_runs(config))
    if (const auto x = m(*r)) v.push_back(*x);
  return v;
}

std::string champions_table(const ExperimentResults& e, const std::string& counted_header,
                            const Measure& counted, const Measures& columns) {
  std::vector<std::string> header{"configuration", "finished runs", counted_header};
  for (const auto& column : columns) header.push_back(column.first);
  std::string s = table_row(header);
  for (std::size_t i = 0; i < header.size(); ++i) s += i == 0 ? "|---|" : "---|";
  s += "\n";
  for (const std::string& c : e.configs) {
    const auto runs = e.finished_runs(c);
    std::size_t with = 0;
    for (const RunResult* r : runs) with += counted(*r).has_value();
    std::vector<std::string> row{c, std::to_string(runs.size()), std::to_string(with)};
    for (const auto& column : columns) row.push_back(describe(sample(e, c, column.second)));
    s += table_row(row);
  }
  return s;
}

std::string colour(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof *kPalette)]; }

std::string box_row(double x, const std::vector<double>& v, const std::string& label) {
  const FiveNumbers f = five_numbers(v);
  return num(x) + "\t" + num(f.min) + "\t" + num(f.q1) + "\t" + num(f.median) + "\t" + num(f.q3) +
         "\t" + num(f.max) + "\t\"" + label + "\"\n";
}

}  // namespace testbed::cli
