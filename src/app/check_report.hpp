#pragma once
// Printing a cross-validation suite's checks: a table, or the suite as JSON.
#include <string>
#include <vector>

#include "sims/check.hpp"

namespace testbed::cli {

// One line per check (name, value, bound, pass/FAIL) and its detail.
void print_checks(const std::vector<Check>& checks);
int count_failed(const std::vector<Check>& checks);
// A suite that is only its checks: prints them (or {"suite", "checks", "pass",
// "provenance"} with `json`); returns 1 if any failed, else 0.
int checks_suite(const std::string& suite, const std::vector<Check>& checks, bool json);

}  // namespace testbed::cli
