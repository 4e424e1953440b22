#include "app/check_report.hpp"

#include <cstdio>

#include "core/json_file.hpp"

namespace testbed::cli {

void print_checks(const std::vector<Check>& checks) {
  std::printf("%-64s %12s  %-10s %s\n", "check", "value", "bound", "result");
  for (const auto& c : checks) {
    std::printf("%-64s %12.6g  %-10s %s\n", c.name.c_str(), c.value, c.bound_text().c_str(),
                c.pass() ? "pass" : "FAIL");
    if (!c.detail.empty()) std::printf("    %s\n", c.detail.c_str());
  }
}

int count_failed(const std::vector<Check>& checks) {
  int failed = 0;
  for (const auto& c : checks) failed += c.pass() ? 0 : 1;
  return failed;
}

int checks_suite(const std::string& suite, const std::vector<Check>& checks, bool json) {
  const int failed = count_failed(checks);
  if (json) {
    Json list = Json::array();
    for (const auto& c : checks) list.push_back(to_json(c));
    std::printf(
        "%s\n",
        Json{
            {"suite", suite}, {"checks", list}, {"pass", failed == 0}, {"provenance", provenance()}}
            .dump(2)
            .c_str());
  } else {
    print_checks(checks);
    std::printf("%s cross-validation: %zu checks, %d failed\n", suite.c_str(), checks.size(),
                failed);
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace testbed::cli
