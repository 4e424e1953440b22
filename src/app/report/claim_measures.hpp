#pragma once
// The measures a claim may name, one value per finished run, and the margins of
// equivalence, fixed by issue 31 before any data: keepaway episode duration 1.0 s (seed
// 000's own 1.3 s spread across its three neuro-evolution learners), 10 of the 100
// generalisation starts, 2.0 s of time to goal, 0.15 of the runs reaching the goal.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/report/experiment_results.hpp"

namespace testbed::cli {

// What follows a measure's colon: nothing, a phase ("phase-end:1"), a field's side
// ("field:15") or the name of a size count ("size:instructions").
enum class MeasureArgument { none, level, side, name };

// A measure a claim may name, as a task's report lists it (ReportTask::claim_measures).
struct MeasureInfo {
  const char* name;
  MeasureArgument argument;
  const char* unit;   // "s", "starts", "runs", "h", ""
  double margin = 0;  // of equivalence; 0: no equivalence claim may use it
  bool yes_no = false;  // 1 or 0 per run, shown as counts of runs
  // The run's value, or nothing when it lacks it; `arg` is what follows the colon and
  // `back` as measure_of's.
  std::optional<double> (*value)(const RunResult& r, const std::string& arg, int back) = nullptr;
  // Whether the run failed the measure and counts at its limit (time to goal), for a
  // measure whose failures are counted; nullptr: none.
  bool (*failed)(const RunResult& r) = nullptr;
};

// The policy-size measure every task's list may carry (size:NAME, StoredPolicy::sizes()).
std::optional<double> policy_size(const RunResult& r, const std::string& name, int back);
// v[size - 1 - back], the reporting point `back` before the last, or nullptr.
template <class V>
const typename V::value_type* from_end(const V& v, int back) {
  return static_cast<int>(v.size()) > back ? &v[v.size() - 1 - static_cast<std::size_t>(back)]
                                           : nullptr;
}

// The measure's entry, or nullptr when `measure` (with its argument) is not a measure.
const MeasureInfo* find_measure(const std::string& measure);
// As messages show them: "final", "phase-end:N", "field:F", "size:NAME", ... of one task
// (or all, each once), or only those with a margin of equivalence.
std::vector<std::string> measure_names(const std::string& task = {}, bool with_margin = false);

// The run's value, or nothing when it lacks it. `back` = 1 asks for the reporting point
// before the last (keepaway: the champion tested before the final one; acrobot: the level
// below the last), where the measure has one. hanging-time counts an episode that never
// reached the goal at the episode limit, so a failed run ranks below every run that
// reaches it.
std::optional<double> measure_of(const RunResult& r, const std::string& measure, int back = 0);

// The field a keepaway measure is played on: field:F's F, else the trained field.
double field_of(const RunResult& r, const std::string& measure);

// How many of `runs` failed `measure` (MeasureInfo::failed), or nothing when the measure
// counts no failures.
std::optional<std::size_t> failures_of(const std::vector<const RunResult*>& runs,
                                       const std::string& measure);

}  // namespace testbed::cli
