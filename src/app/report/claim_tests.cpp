#include "app/report/claim_tests.hpp"

#include <algorithm>
#include <cmath>

#include "app/report/claim_measures.hpp"
#include "app/report/report_kit.hpp"
#include "app/report/summary_stats.hpp"
#include "core/equivalence.hpp"
#include "core/rank_sum.hpp"

namespace testbed::cli {

namespace {

constexpr const char* kTooFew = "fewer than 2 finished runs";
constexpr double kConfidence = 0.95;  // of the intervals shown (not adjusted over rows)

int sign_of(double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

std::vector<double> values_of(const ExperimentResults& e, const std::string& config,
                              const std::string& measure) {
  return sample(e, config, [&](const RunResult& r) { return measure_of(r, measure); });
}

// "3 of 20 runs": how many of a yes/no measure's runs say yes.
std::string yes_count(const std::vector<double>& v) {
  return std::to_string(std::count(v.begin(), v.end(), 1.0)) + " of " + std::to_string(v.size()) +
         " runs";
}

// "13 of 20 failed" for a measure that counts failures (time to goal), else "".
std::string failures(const ExperimentResults& e, const std::string& config,
                     const std::string& measure) {
  const std::vector<const RunResult*> runs = e.finished_runs(config);
  const std::optional<std::size_t> failed = failures_of(runs, measure);
  if (!failed) return "";
  return std::to_string(*failed) + " of " + std::to_string(runs.size()) + " failed";
}

// Whether a configuration's runs still moved on the measure between their last two
// reporting points: the paired sign test at the claims' level, either direction.
std::string still_changing(const ExperimentResults& e, const std::string& config,
                           const std::string& measure, double alpha) {
  int up = 0, down = 0;
  for (const RunResult* r : e.finished_runs(config)) {
    const auto last = measure_of(*r, measure), before = measure_of(*r, measure, 1);
    if (!last || !before) continue;
    up += *last > *before;
    down += *last < *before;
  }
  const double p = sign_test_p(up, down);
  if (up + down == 0 || p >= alpha) return "";
  return config + ": " + measure + " up in " + std::to_string(up) + " runs, down in " +
         std::to_string(down) + " since the reporting point before (sign test p " + p_value(p) +
         ")";
}

// The shift's words: "shift +0.92, 95 % interval -0.16 to +2.34 (Hodges-Lehmann)", and the
// seed's size against the interval.
std::string shift_words(const ShiftEstimate& h, std::optional<double> size, PartResult& r) {
  std::string out = "shift " + with_sign(h.estimate);
  r.json["shift"] = h.estimate;
  if (!h.interval) return out + " (Hodges-Lehmann; too few runs for an interval)";
  r.json["shift_interval"] = {h.interval->low, h.interval->high};
  out += ", 95 % interval " + with_sign(h.interval->low) + " to " + with_sign(h.interval->high) +
         " (Hodges-Lehmann)";
  if (size) {
    r.inside = *size >= h.interval->low && *size <= h.interval->high;
    out += "; the seed's " + with_sign(*size) + (*r.inside ? " inside it" : " outside it");
  }
  return out;
}

// The equivalence test's name and p for the claim's kind (shift or proportions).
template <typename AtLeast, typename AtMost>
double equivalence_p(Expect expect, AtLeast at_least, AtMost at_most) {
  if (expect == Expect::at_least) return at_least();
  if (expect == Expect::at_most) return at_most();
  return std::max(at_least(), at_most());
}

std::string equivalence_words(Expect expect, double margin, const std::string& unit) {
  const std::string m = f2(margin) + (unit.empty() ? "" : " " + unit);
  if (expect == Expect::at_least) return "one-sided against -" + m;
  if (expect == Expect::at_most) return "one-sided against +" + m;
  return "TOST within ±" + m;
}

void two_configurations(const ExperimentResults& e, const ClaimPart& p, PartResult& r) {
  const std::string b_measure = p.b_measure.empty() ? p.measure : p.b_measure;
  const std::vector<double> a = values_of(e, p.a, p.measure), b = values_of(e, p.b, b_measure);
  r.runs_a = a.size();
  r.runs_b = b.size();
  r.compared = p.a + " vs " + p.b + (p.b_measure.empty() ? "" : " (" + b_measure + ")");
  if (a.size() < 2 || b.size() < 2) {
    r.not_tested = kTooFew;
    return;
  }
  const MeasureInfo& m = *find_measure(p.measure);
  const RankSumResult two = wilcoxon_rank_sum(a, b);
  r.p_differs = two.p;
  r.json["rank_sum"] = {{"u", two.u}, {"p", two.p}, {"exact", two.exact}};
  const std::string rank_sum = "rank-sum: W " + f2(two.w) + ", n " + std::to_string(a.size()) +
                               " / " + std::to_string(b.size()) + (two.exact ? ", exact" : "") +
                               ", p " + p_value(two.p);
  const ClaimKind kind = kind_of(p.expect);
  if (m.yes_no) {
    const int ya = static_cast<int>(std::count(a.begin(), a.end(), 1.0));
    const int yb = static_cast<int>(std::count(b.begin(), b.end(), 1.0));
    const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
    r.direction = sign_of(static_cast<double>(ya) / na - static_cast<double>(yb) / nb);
    r.ours = yes_count(a) + " vs " + yes_count(b);
    r.json["yes"] = {ya, yb};
    if (kind == ClaimKind::equivalence) {
      const ProportionDifference d = newcombe_interval(ya, na, yb, nb, kConfidence);
      r.ours += "; difference " + with_sign(d.estimate) + ", 95 % interval " + with_sign(d.low) +
                " to " + with_sign(d.high) + " (Newcombe)";
      r.json["difference_interval"] = {d.low, d.high};
      r.p = equivalence_p(
          p.expect, [&] { return proportion_at_least_p(ya, na, yb, nb, m.margin); },
          [&] { return proportion_at_most_p(ya, na, yb, nb, m.margin); });
      r.test = "proportions, " + equivalence_words(p.expect, m.margin, "of the runs") +
               " (Newcombe); " + rank_sum;
    } else {
      r.p = two.p;
      r.test = rank_sum;
    }
    return;
  }
  const double ma = five_numbers(a).median, mb = five_numbers(b).median;
  r.direction = sign_of(two.u - 0.5 * static_cast<double>(a.size() * b.size()));
  r.json["medians"] = {ma, mb};
  r.ours = f2(ma) + " vs " + f2(mb) + " (medians)";
  for (const auto& [config, measure] : {std::pair{p.a, p.measure}, std::pair{p.b, b_measure}})
    if (const std::string f = failures(e, config, measure); !f.empty())
      r.ours += "; " + config + " " + f;
  r.ours += "; " + shift_words(hodges_lehmann_shift(a, b, kConfidence), p.size, r);
  if (kind == ClaimKind::estimate && !r.inside) r.not_tested = "too few runs for a 95 % interval";
  if (kind == ClaimKind::equivalence) {
    r.p = equivalence_p(
        p.expect, [&] { return shift_at_least_p(a, b, m.margin); },
        [&] { return shift_at_most_p(a, b, m.margin); });
    r.test = "shift, " + equivalence_words(p.expect, m.margin, m.unit) + " (rank-sum); " + rank_sum;
  } else if (kind == ClaimKind::difference) {
    r.p = two.p;
    r.test = rank_sum;
  }
}

// The sign test of a's runs against one number.
void against_number(const std::vector<double>& a, double value, const std::string& what,
                    bool yes_no, PartResult& r) {
  int above = 0, below = 0;
  for (double x : a) {
    above += x > value;
    below += x < value;
  }
  r.p = sign_test_p(above, below);
  r.direction = sign_of(above - below);
  r.ours = (yes_no ? yes_count(a) : "median " + f2(five_numbers(a).median)) + " vs " + what;
  r.test = "sign test: " + std::to_string(above) + " above, " + std::to_string(below) +
           " below (n " + std::to_string(a.size()) + ")";
  r.json["above"] = above;
  r.json["below"] = below;
  r.json["against"] = value;
}

// The hardest of several thresholds for the claim's direction: the highest to be above,
// the lowest to be below.
std::size_t hardest(const std::vector<double>& thresholds, Expect expect) {
  const auto it = expect == Expect::less
                      ? std::min_element(thresholds.begin(), thresholds.end())
                      : std::max_element(thresholds.begin(), thresholds.end());
  return static_cast<std::size_t>(it - thresholds.begin());
}

void against_values(const ExperimentResults& e, const ClaimPart& p, PartResult& r) {
  const std::vector<double> a = values_of(e, p.a, p.measure);
  r.runs_a = a.size();
  const double v = p.values[hardest(p.values, p.expect)];
  r.compared = p.a + " vs " + f2(v) + (p.values.size() > 1 ? " (the hardest of " +
                                                                 std::to_string(p.values.size()) +
                                                                 ")"
                                                           : "");
  if (a.size() < 2) {
    r.not_tested = kTooFew;
    return;
  }
  against_number(a, v, f2(v), find_measure(p.measure)->yes_no, r);
  if (const std::string f = failures(e, p.a, p.measure); !f.empty()) r.ours += "; " + f;
}

void against_baselines(const ExperimentResults& e, const ClaimPart& p, PartResult& r) {
  const std::vector<double> a = values_of(e, p.a, p.measure);
  r.runs_a = a.size();
  r.compared =
      p.a + " vs " + (p.baselines.size() > 1 ? "the best of " : "") + joined(p.baselines);
  if (a.size() < 2) {
    r.not_tested = kTooFew;
    return;
  }
  if (e.baselines.empty()) {  // a batch writes its baselines after its last run
    r.not_tested = "the batch has no baselines yet";
    return;
  }
  const double field = field_of(*e.finished_runs(p.a).front(), p.measure);
  std::vector<double> means;
  for (const std::string& b : p.baselines) means.push_back(e.baselines.at(field).at(b).mean);
  const std::size_t k = hardest(means, p.expect);
  const BaselineResult& b = e.baselines.at(field).at(p.baselines[k]);
  against_number(a, b.mean,
                 p.baselines[k] + " " + f2(b.mean) + " ± " + f2(b.stderr_) + " (" +
                     std::to_string(e.baseline_games) + " games, " + f2(field) + " m)",
                 false, r);
}

// a at `measure` against a at `against`, run by run: their difference's sign, or (narrower)
// whether the run lies closer to its sample's median at `measure` than at `against`.
void against_itself(const ExperimentResults& e, const ClaimPart& p, PartResult& r) {
  std::vector<std::pair<double, double>> pairs;
  for (const RunResult* run : e.finished_runs(p.a)) {
    const auto x = measure_of(*run, p.measure), y = measure_of(*run, p.against);
    if (x && y) pairs.emplace_back(*x, *y);
  }
  r.runs_a = pairs.size();
  r.compared = p.a + ": " + p.measure + " vs " + p.against;
  if (pairs.size() < 2) {
    r.not_tested = kTooFew;
    return;
  }
  std::vector<double> xs, ys;
  for (const auto& [x, y] : pairs) {
    xs.push_back(x);
    ys.push_back(y);
  }
  const FiveNumbers fx = five_numbers(xs), fy = five_numbers(ys);
  int plus = 0, minus = 0;
  for (const auto& [x, y] : pairs) {
    const double d = p.expect == Expect::narrower
                         ? std::abs(y - fy.median) - std::abs(x - fx.median)
                         : x - y;
    plus += d > 0;
    minus += d < 0;
  }
  r.p = sign_test_p(plus, minus);
  r.direction = sign_of(plus - minus);
  r.json["plus"] = plus;
  r.json["minus"] = minus;
  if (p.expect == Expect::narrower) {
    r.ours = "interquartile range " + f2(fx.q3 - fx.q1) + " vs " + f2(fy.q3 - fy.q1);
    r.test = "paired sign test on distances to the median: " + std::to_string(plus) +
             " closer, " + std::to_string(minus) + " farther (n " + std::to_string(pairs.size()) +
             ")";
  } else {
    r.ours = "medians " + f2(fx.median) + " vs " + f2(fy.median);
    r.test = "paired sign test: " + std::to_string(plus) + " higher, " + std::to_string(minus) +
             " lower (n " + std::to_string(pairs.size()) + ")";
  }
}

// One configuration's estimate: the median's interval against the seed's figure and the
// published intervals; or, as a description, its five numbers.
void one_configuration(const ExperimentResults& e, const ClaimPart& p, PartResult& r) {
  const std::vector<double> a = values_of(e, p.a, p.measure);
  r.runs_a = a.size();
  r.compared = p.a;
  if (a.empty()) {
    r.not_tested = "no finished runs";
    return;
  }
  const std::string f = failures(e, p.a, p.measure);
  if (p.expect == Expect::describe) {
    const FiveNumbers n = five_numbers(a);
    r.ours = "median " + f2(n.median) + " [" + f2(n.q1) + ", " + f2(n.q3) + "], range " +
             f2(n.min) + " to " + f2(n.max) + " (n " + std::to_string(n.n) + ")" +
             (f.empty() ? "" : "; " + f);
    r.json["five_numbers"] = {n.min, n.q1, n.median, n.q3, n.max};
    return;
  }
  const MedianEstimate m = median_interval(a, kConfidence);
  r.ours = "median " + f2(m.median) + (f.empty() ? "" : "; " + f);
  r.json["median"] = m.median;
  if (!m.interval) {
    r.ours += " (too few runs for an interval)";
    if (p.expect == Expect::estimate) r.not_tested = "too few runs for a 95 % interval";
    return;
  }
  r.json["median_interval"] = {m.interval->low, m.interval->high};
  r.ours += ", 95 % interval " + f2(m.interval->low) + " to " + f2(m.interval->high) +
            " (distribution-free, " + f2(100 * m.coverage) + " %)";
  if (p.size) {
    r.inside = *p.size >= m.interval->low && *p.size <= m.interval->high;
    r.ours += "; the seed's " + f2(*p.size) + (*r.inside ? " inside it" : " outside it");
  }
  std::vector<std::string> overlaps;
  for (const Published& pub : p.published) {
    const bool overlap = pub.low <= m.interval->high && pub.high >= m.interval->low;
    r.ours += "; " + pub.name + " [" + f2(pub.low) + ", " + f2(pub.high) + "] " +
              (overlap ? "overlaps it" : "does not overlap it");
    if (overlap) overlaps.push_back(pub.name);
  }
  if (!p.published.empty()) {
    r.inside = !overlaps.empty();
    r.json["overlaps"] = overlaps;
  }
}

}  // namespace

PartResult test_part(const ExperimentResults& e, const ClaimPart& p, double alpha) {
  PartResult r;
  r.json = Json::object();
  r.measure = p.measure;
  if (!p.b.empty())
    two_configurations(e, p, r);
  else if (!p.values.empty())
    against_values(e, p, r);
  else if (!p.baselines.empty())
    against_baselines(e, p, r);
  else if (!p.against.empty())
    against_itself(e, p, r);
  else
    one_configuration(e, p, r);
  if (kind_of(p.expect) != ClaimKind::equivalence) r.p_differs = r.p;
  if (r.not_tested.empty())
    for (const auto& [config, measure] :
         {std::pair{p.a, p.measure}, std::pair{p.b, p.b_measure.empty() ? p.measure : p.b_measure}})
      if (!config.empty())
        if (std::string w = still_changing(e, config, measure, alpha); !w.empty())
          r.still_changing.push_back(w);
  return r;
}

}  // namespace testbed::cli
