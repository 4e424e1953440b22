#include "app/report/claim_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "app/report/report_task.hpp"

namespace testbed::cli {

namespace {

// The names of StoredPolicy::sizes() over the learners (evolve/*/..._stored_policy.cpp).
constexpr const char* kSizeNames[] = {"symbionts", "instructions", "instructions-per-symbiont",
                                      "nodes",     "links",        "nodes-links",
                                      "nonzero-weights"};

// A measure name with its argument ("field:25" -> "field", "25").
std::pair<std::string, std::string> split(const std::string& m) {
  const auto colon = m.find(':');
  if (colon == std::string::npos) return {m, ""};
  return {m.substr(0, colon), m.substr(colon + 1)};
}

bool valid_argument(MeasureArgument kind, const std::string& arg) {
  switch (kind) {
    case MeasureArgument::none:
      return arg.empty();
    case MeasureArgument::level:  // 1, 2, ...
      return !arg.empty() && arg.size() < 4 &&
             std::all_of(arg.begin(), arg.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
             std::atoi(arg.c_str()) > 0;
    case MeasureArgument::side: {
      char* end = nullptr;
      const double x = std::strtod(arg.c_str(), &end);
      return !arg.empty() && end && *end == '\0' && x > 0 && std::isfinite(x);
    }
    case MeasureArgument::name:
      return std::any_of(std::begin(kSizeNames), std::end(kSizeNames),
                         [&](const char* n) { return arg == n; });
  }
  return false;
}

// Every task's measures with the task's name, each name once (the first task's entry).
const std::vector<std::pair<std::string, const MeasureInfo*>>& all_measures() {
  static const auto all = [] {
    std::vector<std::pair<std::string, const MeasureInfo*>> out;
    for (const ReportTask* report : report_tasks())
      for (const MeasureInfo& m : report->claim_measures)
        if (std::none_of(out.begin(), out.end(),
                         [&](const auto& e) { return std::string(e.second->name) == m.name; }))
          out.emplace_back(std::string(report->name), &m);
    return out;
  }();
  return all;
}

}  // namespace

const MeasureInfo* find_measure(const std::string& measure) {
  const auto [name, arg] = split(measure);
  for (const auto& [task, m] : all_measures())
    if (name == m->name) return valid_argument(m->argument, arg) ? m : nullptr;
  return nullptr;
}

std::vector<std::string> measure_names(const std::string& task, bool with_margin) {
  std::vector<std::string> out;
  for (const auto& [of, m] : all_measures()) {
    if ((!task.empty() && task != of) || (with_margin && m->margin <= 0)) continue;
    const char* suffix = m->argument == MeasureArgument::level  ? ":N"
                         : m->argument == MeasureArgument::side ? ":F"
                         : m->argument == MeasureArgument::name ? ":NAME"
                                                                : "";
    out.push_back(std::string(m->name) + suffix);
  }
  return out;
}

double field_of(const RunResult& r, const std::string& measure) {
  const auto [name, arg] = split(measure);
  return name == "field" ? std::strtod(arg.c_str(), nullptr) : r.trained_field;
}

std::optional<std::size_t> failures_of(const std::vector<const RunResult*>& runs,
                                       const std::string& measure) {
  const MeasureInfo* m = find_measure(measure);
  if (m == nullptr || m->failed == nullptr) return std::nullopt;
  std::size_t failed = 0;
  for (const RunResult* r : runs) failed += m->failed(*r);
  return failed;
}

std::optional<double> policy_size(const RunResult& r, const std::string& name, int back) {
  if (back > 0) return std::nullopt;  // one value per run
  const auto it = r.sizes.find(name);
  return it == r.sizes.end() ? std::nullopt : std::optional<double>(it->second);
}

std::optional<double> measure_of(const RunResult& r, const std::string& measure, int back) {
  const auto [name, arg] = split(measure);
  const MeasureInfo* m = find_measure(measure);
  if (m == nullptr) return std::nullopt;
  return m->value(r, arg, back);
}

}  // namespace testbed::cli
