#pragma once
// A seed's claims tested on an experiment's runs (`testbed report DIR --claims FILE`):
// one table row per claim with its test, p-value (Holm over the table) and verdict:
// reproduced, not reproduced, reversed, or not testable at the batch's scale. The claims
// live in their own TOML file (assets/experiments/*.claims.toml), so a batch already
// running keeps its spec, and one batch can be read against several sets of claims.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/report/experiment_results.hpp"

namespace testbed::cli {

enum class Expect { greater, less, at_least, at_most, narrower };

struct Claim {
  std::string text;     // the claim in words
  std::string seed;     // the seed's own figure, shown beside ours ("" when none)
  std::string measure;  // see claim_measures(): final, phase-end:N, field:F, generalisation, ...
  std::string a;        // the configuration the claim is about
  // What `a` is compared with: exactly one of these is set.
  std::string b;                // another configuration (rank-sum test)
  std::optional<double> value;  // a number, e.g. a published figure (sign test)
  std::string baseline;         // a keepaway baseline's mean on the measure's field (sign test)
  std::string against;          // a's own spread at this other measure (paired sign test)
  Expect expect = Expect::greater;
  // With b only: the size of a - b the seed states ("about 3 s longer": 3), checked
  // against the interval of the Hodges-Lehmann shift.
  std::optional<double> size;
};

struct ClaimSet {
  std::string source;  // the file, for messages
  std::string title;
  double alpha = 0.05;  // family-wise, over the table (Holm)
  std::vector<Claim> claims;
};

// The measure names a task's claims may use, e.g. {"final", "phase-end:N", "field:F"}.
std::vector<std::string> claim_measures(const std::string& task);

// Errors name the file, the claim's index and key, and the allowed values.
ClaimSet parse_claims(const std::string& text, const std::string& source);
ClaimSet read_claims(const std::filesystem::path& file);

// The report's section; a claim naming a configuration or measure the experiment lacks is
// an error naming the claims file.
std::string claims_section(const ExperimentResults& e, const ClaimSet& claims);

}  // namespace testbed::cli
