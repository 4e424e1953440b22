#pragma once
// A seed's claims as a claims file states them (assets/experiments/*.claims.toml), read and
// checked before a report is written. One [[claim]] is one table row; a claim that needs
// several things at once ("better on each field size") lists them as [[claim.part]]
// tables, and holds only when every part does (an intersection-union test: the row's p is
// the largest of its parts'). A part takes the claim's own keys as defaults.
#include <optional>
#include <string>
#include <vector>

namespace testbed::cli {

// What a claim says, and so how it is tested (claims.hpp):
//   difference: greater / less (a above or below what it is compared with), differs (a
//     difference in either direction), narrower (a's spread at `measure` narrower than at
//     `against`);
//   equivalence: equivalent (within the measure's margin either way), at-least (not worse
//     than the margin), at-most (not more than the margin above);
//   estimate: the seed's figure against our interval; describe: ours beside the seed's,
//     without a test.
enum class Expect {
  greater,
  less,
  differs,
  narrower,
  equivalent,
  at_least,
  at_most,
  estimate,
  describe
};
enum class ClaimKind { difference, equivalence, estimate, describe };
ClaimKind kind_of(Expect e);
const char* expect_name(Expect e);

// A published interval an estimate is read against ("Sarsa LSTD", 16.54 to 19.96 s).
struct Published {
  std::string name;
  double low = 0, high = 0;
};

struct ClaimPart {
  std::string measure;  // of `a` (claim_measures.hpp)
  std::string a;        // the configuration the part is about
  // What `a` is compared with; exactly one, except for describe and estimate parts.
  std::string b;                       // another configuration
  std::string b_measure;               // b's own measure, when not a's
  std::vector<double> values;          // numbers; several: tested against the hardest
  std::vector<std::string> baselines;  // keepaway baselines' means; several: the hardest
  std::string against;                 // a's own other measure, run by run
  Expect expect = Expect::greater;
  // estimate: with `b`, the seed's size of a - b, read against the Hodges-Lehmann
  // shift's interval; alone, the seed's figure on the measure, read against the median's.
  // With greater / less and `b`, shown beside the shift as well.
  std::optional<double> size;
  std::vector<Published> published;  // estimate alone: published intervals ours may overlap
};

struct Claim {
  std::string id;    // the seed's numbering in the issue ("1", "11a"), or ""
  std::string text;  // the claim in words
  std::string seed;  // the seed's own figure, shown beside ours ("" when none)
  Expect expect = Expect::greater;
  std::vector<ClaimPart> parts;  // at least one; all of one kind
};

struct ClaimSet {
  std::string source;  // the file, for messages
  std::string title;
  double alpha = 0.05;  // family-wise, over the rows with a test (Holm)
  std::vector<Claim> claims;
};

// Errors name the file, the claim's index and key, and the allowed values.
ClaimSet parse_claims(const std::string& text, const std::string& source);
ClaimSet read_claims(const std::string& file);

}  // namespace testbed::cli
