#include "app/report/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/report/report_kit.hpp"
#include "app/report/summary_stats.hpp"
#include "core/atomic_file.hpp"
#include "core/rank_sum.hpp"
#include "evolve/run/toml_fields.hpp"

namespace testbed::cli {

namespace {

using run::parse_toml_document;
using run::toml_fail;
using run::toml_reject_unknown;
using run::toml_text;

constexpr std::pair<const char*, Expect> kExpectNames[] = {{"greater", Expect::greater},
                                                           {"less", Expect::less},
                                                           {"at-least", Expect::at_least},
                                                           {"at-most", Expect::at_most},
                                                           {"narrower", Expect::narrower}};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// A measure name with its parameter ("field:25" -> "field", "25").
std::pair<std::string, std::string> split_measure(const std::string& m) {
  const auto colon = m.find(':');
  if (colon == std::string::npos) return {m, ""};
  return {m.substr(0, colon), m.substr(colon + 1)};
}

// Every measure a claim may name, with its task and what follows its colon: the one list
// the parser, the per-task check and the messages read.
// A yes/no measure (1 or 0 per run) is shown as a count of runs, not as medians or a shift.
enum class Argument { none, level, side };
struct MeasureName {
  const char* name;
  const char* task;
  Argument argument;
  bool yes_no = false;
};
constexpr MeasureName kMeasures[] = {{"final", "keepaway", Argument::none},
                                     {"phase-end", "keepaway", Argument::level},
                                     {"field", "keepaway", Argument::side},
                                     {"hanging-time", "acrobot", Argument::none},
                                     {"generalisation", "acrobot", Argument::none},
                                     {"reaches-goal", "acrobot", Argument::none, true},
                                     {"evaluations-to-solve", "doublepole", Argument::none}};

bool yes_no_measure(const std::string& m) {
  const std::string name = split_measure(m).first;
  return std::any_of(std::begin(kMeasures), std::end(kMeasures),
                     [&](const MeasureName& x) { return name == x.name && x.yes_no; });
}

// "3 of 4 runs": how many of a yes/no measure's runs say yes.
std::string runs_saying_yes(const std::vector<double>& v) {
  return std::to_string(std::count(v.begin(), v.end(), 1.0)) + " of " + std::to_string(v.size()) +
         " runs";
}

// As the messages show it: "phase-end:N", "field:F", "final".
std::string shown(const MeasureName& m) {
  return std::string(m.name) + (m.argument == Argument::level  ? ":N"
                                : m.argument == Argument::side ? ":F"
                                                               : "");
}

bool known_measure(const std::string& m) {
  const auto [name, arg] = split_measure(m);
  const auto* k = std::find_if(std::begin(kMeasures), std::end(kMeasures),
                               [&](const MeasureName& x) { return name == x.name; });
  if (k == std::end(kMeasures)) return false;
  if (k->argument == Argument::level)  // a level number: 1, 2, ...
    return !arg.empty() && arg.size() < 4 &&
           std::all_of(arg.begin(), arg.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
           std::atoi(arg.c_str()) > 0;
  if (k->argument == Argument::side) {
    char* end = nullptr;
    const double x = std::strtod(arg.c_str(), &end);
    return !arg.empty() && end && *end == '\0' && x > 0 && std::isfinite(x);
  }
  return arg.empty();
}

// One value per run of the measure (see claim_measures()), or nothing for a run without it.
std::optional<double> measure_of(const RunResult& r, const std::string& m) {
  const auto [name, arg] = split_measure(m);
  if (name == "final") {
    if (r.champions.empty()) return std::nullopt;
    return r.champions.back().mean;
  }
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
  if (name == "hanging-time") return r.hanging_time_s;
  if (name == "generalisation") return 100 * r.generalisation_solved;
  if (name == "reaches-goal") return r.hanging_time_s ? 1.0 : 0.0;
  return r.evaluations_to_solve;
}

// The field a keepaway measure is played on: field:F's F, else the trained field.
double field_of(const RunResult& r, const std::string& m) {
  const auto [name, arg] = split_measure(m);
  return name == "field" ? std::strtod(arg.c_str(), nullptr) : r.trained_field;
}

// One claim's test: its p-value and the direction the data lean (+1: a above, or narrower
// for a spread; -1 the other way; 0 even).
struct Outcome {
  std::string ours, test, untestable;
  double p = 1;
  int direction = 0;
  std::string not_tested;  // why there is no test (too few runs, no baselines yet), or empty
};

constexpr const char* kTooFew = "fewer than 2 finished runs";

int sign_of(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

Outcome against_value(const std::vector<double>& a, double value, const std::string& what,
                      bool yes_no) {
  Outcome o;
  int above = 0, below = 0;
  for (double x : a) {
    above += x > value;
    below += x < value;
  }
  o.p = sign_test_p(above, below);
  o.direction = sign_of(above - below);
  o.ours = (yes_no ? runs_saying_yes(a) : "median " + f2(five_numbers(a).median)) + " vs " + what;
  o.test = "sign test: " + std::to_string(above) + " above, " + std::to_string(below) +
           " below (n " + std::to_string(a.size()) + ")";
  return o;
}

// Whether a configuration's runs were still moving when the batch's scale stopped them:
// the best score at the end against the one halfway, run by run (two-sided sign test).
// Either way counts, since the score's sense differs between learners (Eq. 2 fitness
// grows, Sarsa's decisions to the goal shrink).
std::string still_changing(const ExperimentResults& e, const std::string& config, double alpha) {
  int higher = 0, lower = 0;
  for (const RunResult* r : e.finished_runs(config)) {
    if (r->curve.size() < 2) continue;
    const CurvePoint& end = r->curve.back();
    const CurvePoint& mid = r->curve[(r->curve.size() - 1) / 2];
    higher += end.best > mid.best;
    lower += end.best < mid.best;
  }
  const double p = sign_test_p(higher, lower);
  if (p >= alpha) return {};
  return config + " still changing (best score at the end above halfway's in " +
         std::to_string(higher) + " runs, below in " + std::to_string(lower) + "; sign test p " +
         p_value(p) + ")";
}

// The size of the difference a claim like "about 3 s longer" names: the Hodges-Lehmann
// shift with its distribution-free (1 - alpha) interval, not adjusted over the rows.
// With the seed's own size, whether the interval holds it.
std::string shift_of(const std::vector<double>& a, const std::vector<double>& b, double alpha,
                     std::optional<double> seed_size) {
  const ShiftEstimate h = hodges_lehmann_shift(a, b, 1 - alpha);
  const std::string level = num(100 * (1 - alpha)) + " %";
  std::string out = "shift " + with_sign(h.estimate);
  if (!h.interval) return out + " (Hodges-Lehmann; too few runs for a " + level + " interval)";
  out += ", " + level + " interval " + with_sign(h.interval->low) + " to " +
         with_sign(h.interval->high) + " (Hodges-Lehmann)";
  if (seed_size)
    out += "; the seed's " + with_sign(*seed_size) +
           (*seed_size >= h.interval->low && *seed_size <= h.interval->high ? " inside it"
                                                                            : " outside it");
  return out;
}

Outcome test_claim(const ExperimentResults& e, const Claim& c, double alpha) {
  const std::vector<double> a =
      sample(e, c.a, [&](const RunResult& r) { return measure_of(r, c.measure); });
  Outcome o;
  if (!c.b.empty()) {
    const std::vector<double> b =
        sample(e, c.b, [&](const RunResult& r) { return measure_of(r, c.measure); });
    if (a.size() < 2 || b.size() < 2) return {.not_tested = kTooFew};
    const RankSumResult t = wilcoxon_rank_sum(a, b);
    const double ma = five_numbers(a).median, mb = five_numbers(b).median;
    o.p = t.p;
    o.direction = sign_of(t.u - 0.5 * static_cast<double>(a.size() * b.size()));
    o.ours = yes_no_measure(c.measure)
                 ? runs_saying_yes(a) + " vs " + runs_saying_yes(b)
                 : f2(ma) + " vs " + f2(mb) + " (medians; difference " + with_sign(ma - mb) +
                       "); " + shift_of(a, b, alpha, c.size);
    o.test = "rank-sum: W " + f2(t.w) + ", n " + std::to_string(a.size()) + " / " +
             std::to_string(b.size()) + (t.exact ? ", exact" : "");
  } else if (c.value) {
    if (a.size() < 2) return {.not_tested = kTooFew};
    o = against_value(a, *c.value, f2(*c.value), yes_no_measure(c.measure));
  } else if (!c.baseline.empty()) {
    if (a.size() < 2) return {.not_tested = kTooFew};
    // A batch writes its baselines after its last run.
    if (e.baselines.empty()) return {.not_tested = "the batch has no baselines yet"};
    const double field = field_of(*e.finished_runs(c.a).front(), c.measure);
    const BaselineResult& b = e.baselines.at(field).at(c.baseline);  // check_against()
    o = against_value(a, b.mean,
                      c.baseline + " " + f2(b.mean) + " ± " + f2(b.stderr_) + " (" +
                          std::to_string(e.baseline_games) + " games)",
                      false);  // baselines are keepaway's, in seconds
  } else {
    // Spread at `measure` against spread at `against`, run by run: a run counts toward
    // "narrower" when it lies closer to its sample's median at `measure` than at `against`.
    std::vector<std::pair<double, double>> pairs;
    for (const RunResult* r : e.finished_runs(c.a)) {
      const auto x = measure_of(*r, c.measure), y = measure_of(*r, c.against);
      if (x && y) pairs.emplace_back(*x, *y);
    }
    if (pairs.size() < 2) return {.not_tested = kTooFew};
    std::vector<double> xs, ys;
    for (const auto& [x, y] : pairs) {
      xs.push_back(x);
      ys.push_back(y);
    }
    const FiveNumbers fx = five_numbers(xs), fy = five_numbers(ys);
    int closer = 0, farther = 0;
    for (const auto& [x, y] : pairs) {
      const double dx = std::abs(x - fx.median), dy = std::abs(y - fy.median);
      closer += dx < dy;
      farther += dx > dy;
    }
    o.p = sign_test_p(closer, farther);
    o.direction = sign_of(closer - farther);
    o.ours = "interquartile range " + f2(fx.q3 - fx.q1) + " vs " + f2(fy.q3 - fy.q1) + " at " +
             c.against;
    o.test = "paired sign test on distances to the median: " + std::to_string(closer) +
             " closer, " + std::to_string(farther) + " farther (n " + std::to_string(pairs.size()) +
             ")";
  }
  if (e.scale < 1) {
    std::vector<std::string> why;
    for (const std::string& config : {c.a, c.b})
      if (!config.empty())
        if (std::string w = still_changing(e, config, alpha); !w.empty()) why.push_back(w);
    o.untestable = joined(why);
  }
  return o;
}

std::string verdict(const Claim& c, const Outcome& o, double holm_p, double alpha, double scale) {
  if (!o.not_tested.empty()) return "not tested: " + o.not_tested;
  const std::string at = " at scale " + num(scale);
  if (!o.untestable.empty()) return "not testable" + at + ": " + o.untestable;
  const bool shown = holm_p < alpha;
  // The direction the claim asks for: a above (greater, at-least), a below (less,
  // at-most), a narrower (narrower).
  const int wanted = c.expect == Expect::less || c.expect == Expect::at_most ? -1 : 1;
  const bool lenient = c.expect == Expect::at_least || c.expect == Expect::at_most;
  if (shown && o.direction == wanted) return std::string("**reproduced**") + at;
  if (shown) return std::string("**reversed**") + at;
  if (lenient) return std::string("**reproduced**") + at + " (no difference shown)";
  return std::string("**not reproduced**") + at + " (no difference shown)";
}

std::string comparison_text(const Claim& c) {
  if (!c.b.empty()) return c.a + " vs " + c.b;
  if (c.value) return c.a + " vs " + f2(*c.value);
  if (!c.baseline.empty()) return c.a + " vs " + c.baseline;
  return c.a + ": " + c.measure + " vs " + c.against;
}

void check_against(const ExperimentResults& e, const ClaimSet& s, std::size_t i) {
  const Claim& c = s.claims[i];
  const std::string where = "claim[" + std::to_string(i + 1) + "].";
  for (const std::string* config : {&c.a, &c.b}) {
    if (config->empty()) continue;
    if (std::find(e.configs.begin(), e.configs.end(), *config) == e.configs.end())
      toml_fail(s.source, where + (config == &c.a ? "a" : "b"),
                "'" + *config + "' is not a configuration of experiment " + e.name +
                    " (allowed: " + joined(e.configs) + ")");
  }
  if (const auto runs = e.finished_runs(c.a);
      !c.baseline.empty() && !runs.empty() && !e.baselines.empty()) {
    const double field = field_of(*runs.front(), c.measure);
    const auto at = e.baselines.find(field);
    if (at == e.baselines.end() || !at->second.count(c.baseline))
      toml_fail(s.source, where + "baseline",
                "the experiment has no " + c.baseline + " baseline on the " + f2(field) +
                    " m field (its spec's tests.baselines)");
  }
  const std::vector<std::string> allowed = claim_measures(e.task);
  for (const std::string* m : {&c.measure, &c.against}) {
    if (m->empty()) continue;
    const std::string name = split_measure(*m).first;
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const std::string& a) {
      return split_measure(a).first == name;
    });
    if (!ok)
      toml_fail(s.source, where + (m == &c.measure ? "measure" : "against"),
                "'" + *m + "' is not a measure of " + e.task +
                    " experiments (allowed: " + joined(allowed) + ")");
  }
}

Claim read_claim(const toml::table& t, const std::string& source, const std::string& where) {
  toml_reject_unknown(
      t, {"text", "seed", "measure", "a", "b", "value", "baseline", "against", "expect", "size"},
      source, where);
  Claim c;
  c.text = toml_text(t, "text", source, where, true);
  c.seed = toml_text(t, "seed", source, where, false);
  c.measure = toml_text(t, "measure", source, where, true);
  c.a = toml_text(t, "a", source, where, true);
  c.b = toml_text(t, "b", source, where, false);
  c.baseline = toml_text(t, "baseline", source, where, false);
  c.against = toml_text(t, "against", source, where, false);
  for (auto [key, field] : {std::pair{"value", &c.value}, std::pair{"size", &c.size}}) {
    const toml::node* v = t.get(key);
    if (!v) continue;
    const std::optional<double> x = v->value<double>();
    if (!x || !std::isfinite(*x)) toml_fail(source, where + key, "must be a finite number");
    *field = x;
  }
  for (const std::string* m : {&c.measure, &c.against}) {
    if (m->empty() || known_measure(*m)) continue;
    std::vector<std::string> allowed;
    for (const MeasureName& k : kMeasures) allowed.push_back(shown(k));
    toml_fail(source, where + (m == &c.measure ? "measure" : "against"),
              "'" + *m + "' is not a measure (allowed: " + joined(allowed) + ")");
  }
  const int compared =
      !c.b.empty() + c.value.has_value() + !c.baseline.empty() + !c.against.empty();
  if (compared != 1)
    toml_fail(source, where + "b", "give exactly one of b, value, baseline or against");
  if (c.size && c.b.empty())
    toml_fail(source, where + "size", "goes with 'b' only (the size of a - b)");
  if (c.size && yes_no_measure(c.measure))
    toml_fail(source, where + "size", "does not go with a yes/no measure (" + c.measure + ")");
  const std::string expect = toml_text(t, "expect", source, where, true);
  const auto* e = std::find_if(std::begin(kExpectNames), std::end(kExpectNames),
                               [&](const auto& p) { return expect == p.first; });
  if (e == std::end(kExpectNames))
    toml_fail(
        source, where + "expect",
        "'" + expect + "' is not allowed (allowed: greater, less, at-least, at-most, narrower)");
  c.expect = e->second;
  if ((c.expect == Expect::narrower) != !c.against.empty())
    toml_fail(source, where + "expect",
              "'narrower' goes with 'against', and 'against' with it only");
  return c;
}

}  // namespace

std::vector<std::string> claim_measures(const std::string& task) {
  std::vector<std::string> out;
  for (const MeasureName& k : kMeasures)
    if (task == k.task) out.push_back(shown(k));
  return out;
}

ClaimSet parse_claims(const std::string& text, const std::string& source) {
  const toml::table doc = parse_toml_document(text, source);
  ClaimSet s;
  s.source = source;
  toml_reject_unknown(doc, {"claims", "claim"}, source, "");
  if (const toml::table* head = doc.get_as<toml::table>("claims")) {
    toml_reject_unknown(*head, {"title", "alpha"}, source, "claims.");
    s.title = toml_text(*head, "title", source, "claims.", false);
    if (const toml::node* a = head->get("alpha")) {
      const std::optional<double> x = a->value<double>();
      if (!x || !(*x > 0 && *x < 1))
        toml_fail(source, "claims.alpha", "must be a number in (0, 1)");
      s.alpha = *x;
    }
  }
  const toml::array* list = doc.get_as<toml::array>("claim");
  if (list == nullptr || list->empty())
    toml_fail(source, "claim", "missing: give at least one [[claim]]");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* t = list->get(i)->as_table();
    if (t == nullptr) toml_fail(source, "claim", "each [[claim]] must be a table");
    s.claims.push_back(read_claim(*t, source, "claim[" + std::to_string(i + 1) + "]."));
  }
  return s;
}

ClaimSet read_claims(const std::filesystem::path& file) {
  return parse_claims(read_file(file), file.string());
}

std::string claims_section(const ExperimentResults& e, const ClaimSet& s) {
  for (std::size_t i = 0; i < s.claims.size(); ++i) check_against(e, s, i);
  // Holm over the rows that have a test; the others keep a dash.
  std::vector<Outcome> outcomes;
  std::vector<double> p;
  for (const Claim& c : s.claims) {
    outcomes.push_back(test_claim(e, c, s.alpha));
    if (outcomes.back().not_tested.empty()) p.push_back(outcomes.back().p);
  }
  const std::vector<double> adjusted = holm_adjust(p);
  std::vector<double> holm;
  for (std::size_t i = 0, k = 0; i < outcomes.size(); ++i)
    holm.push_back(outcomes[i].not_tested.empty() ? adjusted[k++] : 1.0);
  std::string out =
      "## " + (s.title.empty() ? std::string("The seed's claims") : s.title) +
      "\n\nOne row per claim of `" + s.source +
      "`, tested on this batch's finished runs at scale " + num(e.scale) +
      ". Two configurations: Wilcoxon rank-sum, two-sided, with the Hodges-Lehmann shift (the "
      "median of the differences between their runs' values) and its distribution-free "
      "interval at the claims' level, not adjusted (a yes/no measure shows its counts of runs "
      "instead). One configuration against a number "
      "or a baseline's mean: the sign test of its runs' values, two-sided. A spread: the paired "
      "sign test of each run's distance to its sample's median at the two measures. p-values "
      "adjusted by Holm's method over the " +
      std::to_string(p.size()) +
      " rows with a test; a claim is reproduced or reversed when its Holm p is below " +
      num(s.alpha) +
      ". At a scale below 1 a claim is not testable while a configuration it names was still "
      "changing when the scale stopped it (best score at the end above, or below, halfway's "
      "in significantly many runs).\n\n";
  out +=
      "| claim | compared | measure | seed | ours | test | p | Holm p | verdict |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < s.claims.size(); ++i) {
    const Claim& c = s.claims[i];
    const Outcome& o = outcomes[i];
    const bool tested = o.not_tested.empty();
    out += table_row({c.text, comparison_text(c), c.measure, c.seed.empty() ? "–" : c.seed,
                      tested ? o.ours : "–", tested ? o.test : "–", tested ? p_value(o.p) : "–",
                      tested ? p_value(holm[i]) : "–", verdict(c, o, holm[i], s.alpha, e.scale)});
  }
  return out + "\n";
}

}  // namespace testbed::cli
