#include "app/report/claim_measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace testbed::cli {

namespace {

constexpr MeasureInfo kMeasures[] = {
    {"final", "keepaway", MeasureArgument::none, "s", 1.0},
    {"phase-end", "keepaway", MeasureArgument::level, "s", 1.0},
    {"field", "keepaway", MeasureArgument::side, "s", 1.0},
    {"phase-hours", "keepaway", MeasureArgument::level, "h"},
    {"hanging-time", "acrobot", MeasureArgument::none, "s", 2.0},
    {"generalisation", "acrobot", MeasureArgument::none, "starts", 10.0},
    {"reaches-goal", "acrobot", MeasureArgument::none, "runs", 0.15, true},
    {"size", "acrobot", MeasureArgument::name, ""},
    {"evaluations-to-solve", "doublepole", MeasureArgument::none, ""},
};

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

// The simulated hours at the end of phase `phase`: the last generation of that phase.
std::optional<double> hours_to_end_of(const RunResult& r, int phase) {
  std::optional<double> hours;
  for (const CurvePoint& p : r.curve)
    if (p.step <= phase * r.generations_per_phase) hours = p.sim_hours;
  if (r.curve.empty() || r.curve.back().step < phase * r.generations_per_phase)
    return std::nullopt;  // the run never finished that phase
  return hours;
}

}  // namespace

const MeasureInfo* find_measure(const std::string& measure) {
  const auto [name, arg] = split(measure);
  for (const MeasureInfo& m : kMeasures)
    if (name == m.name) return valid_argument(m.argument, arg) ? &m : nullptr;
  return nullptr;
}

std::vector<std::string> measure_names(const std::string& task, bool with_margin) {
  std::vector<std::string> out;
  for (const MeasureInfo& m : kMeasures) {
    if ((!task.empty() && task != m.task) || (with_margin && m.margin <= 0)) continue;
    const char* suffix = m.argument == MeasureArgument::level  ? ":N"
                         : m.argument == MeasureArgument::side ? ":F"
                         : m.argument == MeasureArgument::name ? ":NAME"
                                                               : "";
    out.push_back(std::string(m.name) + suffix);
  }
  return out;
}

double field_of(const RunResult& r, const std::string& measure) {
  const auto [name, arg] = split(measure);
  return name == "field" ? std::strtod(arg.c_str(), nullptr) : r.trained_field;
}

bool failed_to_reach_goal(const RunResult& r) {
  return !r.acrobot_reports.empty() && !r.acrobot_reports.back().hanging_solved;
}

std::optional<double> measure_of(const RunResult& r, const std::string& measure, int back) {
  const auto [name, arg] = split(measure);
  const auto from_end = [back](const auto& v) -> const auto* {
    return static_cast<int>(v.size()) > back ? &v[v.size() - 1 - static_cast<std::size_t>(back)]
                                             : nullptr;
  };
  if (name == "final") {
    const ChampionTest* t = from_end(r.champions);
    return t ? std::optional<double>(t->mean) : std::nullopt;
  }
  if (name == "hanging-time" || name == "generalisation" || name == "reaches-goal") {
    const AcrobotReport* a = from_end(r.acrobot_reports);
    if (!a) return std::nullopt;
    if (name == "hanging-time") return a->hanging_s;
    if (name == "generalisation") return 100 * a->generalisation_solved;
    return a->hanging_solved ? 1.0 : 0.0;
  }
  if (back > 0) return std::nullopt;  // the others have one value per run
  if (name == "phase-end") {
    const int phase = std::atoi(arg.c_str());
    std::optional<double> last;
    for (const ChampionTest& t : r.champions)
      if (t.phase == phase) last = t.mean;
    return last;
  }
  if (name == "field") {
    const double side = std::strtod(arg.c_str(), nullptr);
    if (r.other_fields.count(side)) return r.other_fields.at(side);
    if (side == r.trained_field) return measure_of(r, "final");
    return std::nullopt;
  }
  if (name == "phase-hours") return hours_to_end_of(r, std::atoi(arg.c_str()));
  if (name == "size") {
    const auto it = r.sizes.find(arg);
    return it == r.sizes.end() ? std::nullopt : std::optional<double>(it->second);
  }
  return r.evaluations_to_solve;
}

}  // namespace testbed::cli
