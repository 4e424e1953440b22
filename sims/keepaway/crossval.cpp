#include "sims/keepaway/crossval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.hpp"
#include "core/rank_sum.hpp"
#include "core/stats.hpp"

namespace testbed::keepaway {

namespace fs = std::filesystem;

namespace {

using Op = Check::Op;

constexpr const char* kNoiseFreeRun = "sayfix-nonoise-hand-20";
constexpr const char* kNoisyRun = "sayfix-hand-20";
constexpr const char* kFullPrecisionNoiseFreeRun = "fullprec-nonoise-hand-20";
constexpr const char* kFullPrecisionNoisyRun = "fullprec-hand-20";
// Always Hold: contested balls, and the drop balls its ball stuck in the corner brings.
constexpr const char* kFullPrecisionHoldRun = "fullprec-hold-20";
constexpr double kFamilyAlpha = 0.01;

Check check(std::string name, double value, Op op, double bound, std::string source,
            std::string detail = "") {
  return Check{std::move(name), value, op, bound, 0.0, std::move(source), std::move(detail)};
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

long last_command_time(const rcss::CommandLog& log) {
  return log.by_time.empty() ? -1 : log.by_time.rbegin()->first;
}

// The run's episodes up to the last cycle its command log covers.
rcss::ReferenceRun within_commands(rcss::ReferenceRun run) {
  const long last = last_command_time(run.commands);
  auto& eps = run.episodes.episodes;
  eps.erase(std::remove_if(eps.begin(), eps.end(),
                           [&](const rcss::EpisodeRecord& e) { return e.end > last + 1; }),
            eps.end());
  return run;
}

void add_replay_checks(std::vector<Check>& checks, const ReplayedLog& log) {
  const ReplayResult& r = log.result;
  const std::string label = "replay " + log.name;
  const std::string rounding = log.full_precision
                                   ? "our single-precision positions (the log prints full doubles)"
                                   : "the log's rounding (1e-4 m, m/cycle; 1e-3 deg)";
  const std::string source =
      (log.noisy ? "rcssserver's noise model (player_rand 0.1, ball_rand 0.05, kick_rand 0.1) "
                   "plus "
                 : "") +
      rounding + " carried through the transition";
  const double ambiguous = r.transitions > 0 ? static_cast<double>(r.ambiguous) / r.transitions : 0;
  std::string detail = fmt("%.0f skipped (a command counter rose with no such command logged)",
                           static_cast<double>(r.skipped));
  if (r.drop_balls > 0)
    detail += fmt("; %.0f ended by the referee's drop ball (modelled)",
                  static_cast<double>(r.drop_balls));
  const std::string contacts =
      fmt("%.0f cycles with three or more bodies in contact (compared)",
          static_cast<double>(r.crowded)) +
      (log.noisy ? fmt("; %.0f cycles whose collision or kick onset the noise moved "
                       "(not compared)",
                       static_cast<double>(r.onset_moved_by_noise))
                 : std::string());
  if (!log.full_precision) {
    // Which side of a threshold the server was on is what the 1e-4 rounding hides: the
    // full-precision logs decide it, and the 0.1 % is judged there.
    detail += fmt("; %.0f of %.0f cycles ambiguous", static_cast<double>(r.ambiguous),
                  static_cast<double>(r.transitions)) +
              fmt(" (%.3g %%, within the rounding of a threshold: not compared, and judged on "
                  "the full-precision logs); ",
                  100 * ambiguous) +
              contacts;
  }
  checks.push_back(check(label + ": transitions replayed", static_cast<double>(r.transitions),
                         Op::at_least, 1, "a replay must replay something", detail));
  if (log.full_precision)
    checks.push_back(check(label + ": ambiguous fraction", ambiguous, Op::at_most, 0.001,
                           "issue 36: at most 0.1 % of cycles within rounding of a threshold "
                           "(an overlap's onset, the kickable distance), on full-precision "
                           "positions",
                           fmt("%.0f of %.0f cycles; ", static_cast<double>(r.ambiguous),
                               static_cast<double>(r.transitions)) +
                               contacts));
  for (const auto& [name, cat] : r.categories) {
    checks.push_back(check(label + ": " + name + " violations", static_cast<double>(cat.violations),
                           Op::at_most, 0, source,
                           fmt("%.0f objects compared, worst residual / bound %.3g",
                               static_cast<double>(cat.checks), cat.worst)));
  }
  for (const auto& [name, sample] : r.noise) {
    checks.push_back(check(
        label + ": noise distribution, " + name + " (KS p)", sample.ks_p, Op::at_least, 0.01,
        "Kolmogorov-Smirnov test of the normalised residual against "
        "U(0, 1), rcssserver's noise model",
        fmt("D = %.4f over %.0f residuals", sample.ks_d, static_cast<double>(sample.u.size()))));
  }
}

double normal_two_sided_p(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

StatisticRow compare(const std::string& policy, const StatisticValue& ref,
                     const StatisticValue& ours) {
  StatisticRow row;
  row.policy = policy;
  row.name = ref.name;
  row.unit = ref.unit;
  row.ref = ref.ratio.mean();
  row.ref_se = ref.ratio.se();
  row.ours = ours.ratio.mean();
  row.ours_se = ours.ratio.se();
  const double se = std::hypot(row.ref_se, row.ours_se);
  row.z = se > 0 ? (row.ours - row.ref) / se : 0.0;
  row.p = se > 0 ? normal_two_sided_p(row.z) : 1.0;
  return row;
}

std::vector<double> durations(const std::vector<EpisodeFrames>& eps) {
  std::vector<double> d;
  for (const EpisodeFrames& e : eps) d.push_back(static_cast<double>(e.cycles()) * 0.1);
  return d;
}

double mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x / static_cast<double>(v.size());
  return m;
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double out_share(const std::vector<EpisodeFrames>& eps) {
  long out = 0;
  for (const EpisodeFrames& e : eps) out += e.out;
  return eps.empty() ? 0.0 : static_cast<double>(out) / static_cast<double>(eps.size());
}

// `ref_s`, `our_s`: the episodes' durations (durations()).
void add_agreement_checks(std::vector<Check>& checks, const std::string& policy,
                          const std::vector<EpisodeFrames>& ref,
                          const std::vector<EpisodeFrames>& mine,
                          const std::vector<double>& ref_s, const std::vector<double>& our_s) {
  const double ref_mean = mean(ref_s), our_mean = mean(our_s);
  checks.push_back(check(policy + ": mean duration, relative difference",
                         std::abs(our_mean / ref_mean - 1.0), Op::at_most, 0.10,
                         "issue 37: durations within 10 % of the server's",
                         fmt("ours %.3f s, rcssserver %.3f s", our_mean, ref_mean)));
  const double ref_out = out_share(ref), our_out = out_share(mine);
  checks.push_back(check(policy + ": out-of-bounds share, difference (points)",
                         100.0 * std::abs(our_out - ref_out), Op::at_most, 10.0,
                         "issue 37: out/taken within 10 points of the server's",
                         fmt("ours %.1f %%, rcssserver %.1f %%", 100 * our_out, 100 * ref_out)));
}

// The baselines' episode statistics against the reference runs' (`refs`: policy, run),
// judged together by Holm's correction; with restricted vision each mean duration and
// out-of-bounds share is also held to the 10 % and 10 points.
void add_statistics(CrossvalReport& report,
                    const std::vector<std::pair<std::string, const rcss::ReferenceRun*>>& refs,
                    const OurEpisodes& ours, const CrossvalOptions& o) {
  for (const auto& [policy, run] : refs) {
    const std::vector<EpisodeFrames> ref = episodes_from_log(*run);
    if (ref.size() < 2)
      throw FileError(run->folder.string() + ": fewer than 2 complete episodes");
    const std::vector<EpisodeFrames> mine = ours(policy, o.our_episodes);
    const std::vector<StatisticValue> a = episode_statistics(ref), b = episode_statistics(mine);
    for (std::size_t i = 0; i < a.size(); ++i)
      report.statistics.push_back(compare(policy, a[i], b[i]));
    // The distribution of durations (its median and spread), by the rank-sum test.
    const std::vector<double> da = durations(ref), db = durations(mine);
    const RankSumResult w = wilcoxon_rank_sum(db, da);
    StatisticRow row;
    row.policy = policy;
    row.name = "duration median (rank-sum test)";
    row.unit = "s";
    row.ref = median(da);
    row.ours = median(db);
    row.z = w.z;
    row.p = w.p;
    row.note = fmt("sd %.2f s (rcssserver) and %.2f s (ours)", sd(da), sd(db));
    report.statistics.push_back(row);
    if (o.restricted) add_agreement_checks(report.checks, policy, ref, mine, da, db);
  }
  std::vector<double> p;
  for (const StatisticRow& r : report.statistics) p.push_back(r.p);
  const std::vector<double> adjusted = holm_adjust(p);
  long failing = 0, large_z = 0;
  std::string listed;
  for (std::size_t i = 0; i < report.statistics.size(); ++i) {
    StatisticRow& r = report.statistics[i];
    r.p_holm = adjusted[i];
    failing += r.p_holm < kFamilyAlpha;
    if (std::abs(r.z) > 3) {
      ++large_z;
      listed += (listed.empty() ? "" : "; ") + r.policy + " " + r.name + fmt(" z = %+.1f", r.z);
    }
  }
  report.checks.push_back(check(
      "episode statistics failing Holm's correction", static_cast<double>(failing), Op::at_most, 0,
      "Holm (1979) over every statistic of the three baselines, family-wise "
      "alpha 0.01; z from each side's standard error (episodes as clusters)",
      fmt("%.0f statistics, %.0f with |z| > 3", static_cast<double>(report.statistics.size()),
          static_cast<double>(large_z)) +
          (listed.empty() ? "" : ": " + listed)));
}

void add_see_checks(std::vector<Check>& checks, const CheckedSees& c) {
  const SeeCheck& r = c.result;
  const std::string label = "sees " + c.name;
  const std::string source =
      "rcssserver's see quantisation (log steps of 0.1 to 0.1 m, directions to the degree), "
      "open only within the game log's rounding (1e-4 m, 1e-3 deg)";
  checks.push_back(check(label + ": messages compared", static_cast<double>(r.messages),
                         Op::at_least, 1, "a comparison must compare something",
                         fmt("%.0f of cycle 0 and %.0f without a show not compared; %.0f "
                             "receivers",
                             static_cast<double>(r.before_play),
                             static_cast<double>(r.without_show),
                             static_cast<double>(r.receivers))));
  checks.push_back(check(label + ": objects sent by one side only, or as another kind",
                         static_cast<double>(r.set_violations), Op::at_most, 0,
                         "rcssserver's view cone (|direction| < visible_angle / 2) and "
                         "close range (distance <= visible_distance)",
                         fmt("%.0f objects judged, %.0f ambiguous (within the log's rounding "
                             "of the cone's edge or visible_distance: not judged)",
                             static_cast<double>(r.objects), static_cast<double>(r.ambiguous))));
  checks.push_back(check(label + ": distance violations", static_cast<double>(r.distance_violations),
                         Op::at_most, 0, source,
                         fmt("%.0f distances", static_cast<double>(r.distances))));
  checks.push_back(check(label + ": direction violations",
                         static_cast<double>(r.direction_violations), Op::at_most, 0, source,
                         fmt("%.0f directions", static_cast<double>(r.directions))));
  checks.push_back(check(label + ": players sent without their number within 20 m",
                         static_cast<double>(r.anonymous_near), Op::at_most, 0,
                         "rcssserver calcNoUnumProb: 0 up to unum_far_length (20 m)"));
  checks.push_back(check(label + ": sees off two cycles of three", static_cast<double>(r.timing_violations),
                         Op::at_most, 0,
                         "rcssserver's synchronous visual timer: a see every 4 ticks of 37.5 ms "
                         "at normal width and high quality"));
}

// The restricted-vision suite: every see of the three runs against our model, then the
// baselines' statistics under our restricted vision.
CrossvalReport run_restricted_crossval(const CrossvalOptions& o, const OurEpisodes& ours) {
  if (o.params.vision.visible_angle != 90.0 || o.params.vision.width != ViewWidth::normal ||
      o.params.vision.quality != ViewQuality::high)
    throw ConfigError(
        "crossval keepaway --vision restricted: the reference runs saw the server's 90-degree "
        "cone at normal width and high quality; keepaway.visible_angle must be 90, view_width "
        "normal and view_quality high");
  CrossvalReport report;
  const std::pair<const char*, const char*> policies[] = {
      {"always-hold", "see-hold-20"}, {"random", "see-rand-20"}, {"hand-coded", "see-hand-20"}};
  // Every file read before anything is compared or played.
  std::vector<rcss::ReferenceRun> runs;
  std::vector<std::vector<rcss::LoggedSee>> sees;
  for (const auto& [policy, folder] : policies) {
    runs.push_back(rcss::read_reference_run(o.reference / folder, false));
    sees.push_back(rcss::read_see_log(rcss::find_log(o.reference / folder, "see.log", true)));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CheckedSees c{policies[i].second, check_sees(runs[i].game, sees[i], o.params.vision)};
    add_see_checks(report.checks, c);
    report.sees.push_back(std::move(c));
  }
  if (!o.statistics) return report;
  std::vector<std::pair<std::string, const rcss::ReferenceRun*>> refs;
  for (std::size_t i = 0; i < runs.size(); ++i) refs.emplace_back(policies[i].first, &runs[i]);
  add_statistics(report, refs, ours, o);
  return report;
}

}  // namespace

long CrossvalReport::transition_cycles() const {
  long cycles = 0;
  for (const ReplayedLog& log : replays) cycles += log.result.transitions;
  return cycles;
}

bool CrossvalReport::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass(); });
}

CrossvalReport run_keepaway_crossval(const CrossvalOptions& o, const OurEpisodes& ours) {
  std::error_code ec;
  if (!fs::is_directory(o.reference, ec))
    throw FileError(o.reference.string() +
                    ": no reference folder (give --reference DIR, a folder of rcssserver runs "
                    "such as " +
                    (o.restricted ? "results/rcss-restricted" : "shared/reference/keepaway-rcss/data") +
                    ")");
  if (o.restricted) return run_restricted_crossval(o, ours);
  if (!fs::is_directory(o.full_precision, ec))
    throw FileError(o.full_precision.string() +
                    ": no full-precision reference folder (give --full-precision DIR, a "
                    "folder of diagnostic rcssserver runs such as results/rcss-full-precision)");
  CrossvalReport report;
  const auto replay = [&](const rcss::ReferenceRun& run, const char* name, bool noisy) {
    ReplayedLog log{name, noisy, run.game.full_precision, {}};
    log.result =
        replay_transitions(noisy ? within_commands(run) : run, o.params, noisy, o.max_transitions);
    add_replay_checks(report.checks, log);
    report.replays.push_back(std::move(log));
  };
  // Every log read before anything is replayed: a missing or malformed one is an error
  // at once, not after minutes of replay.
  const auto read = [](const fs::path& folder, const char* name, bool need_commands = true) {
    return rcss::read_reference_run(folder / name, need_commands);
  };
  const rcss::ReferenceRun full_quiet = read(o.full_precision, kFullPrecisionNoiseFreeRun);
  const rcss::ReferenceRun full_noisy = read(o.full_precision, kFullPrecisionNoisyRun);
  const rcss::ReferenceRun full_hold = read(o.full_precision, kFullPrecisionHoldRun);
  const rcss::ReferenceRun quiet = read(o.reference, kNoiseFreeRun);
  // The noisy Hand-coded run serves the replay and the Hand-coded statistics.
  const rcss::ReferenceRun noisy = read(o.reference, kNoisyRun);
  const std::pair<const char*, const char*> policies[] = {
      {"always-hold", "sayfix-hold-20"}, {"random", "sayfix-rand-20"}, {"hand-coded", kNoisyRun}};
  std::map<std::string, rcss::ReferenceRun> others;
  if (o.statistics) {
    for (const auto& [policy, folder] : policies) {
      if (folder != std::string(kNoisyRun))
        others.emplace(folder, read(o.reference, folder, false));
    }
  }
  replay(full_quiet, kFullPrecisionNoiseFreeRun, false);
  replay(full_noisy, kFullPrecisionNoisyRun, true);
  replay(full_hold, kFullPrecisionHoldRun, true);
  replay(quiet, kNoiseFreeRun, false);
  replay(noisy, kNoisyRun, true);
  if (!o.statistics) return report;
  std::vector<std::pair<std::string, const rcss::ReferenceRun*>> refs;
  for (const auto& [policy, folder] : policies)
    refs.emplace_back(policy, folder == std::string(kNoisyRun) ? &noisy : &others.at(folder));
  add_statistics(report, refs, ours, o);
  return report;
}

Json to_json(const CrossvalReport& r) {
  Json checks = Json::array();
  for (const Check& c : r.checks) checks.push_back(to_json(c));
  Json violations = Json::array();
  Json replays = Json::array();
  for (const ReplayedLog& log : r.replays) {
    replays.push_back({{"log", log.name},
                       {"noisy", log.noisy},
                       {"full_precision", log.full_precision},
                       {"transitions", log.result.transitions},
                       {"ambiguous", log.result.ambiguous},
                       {"violations", log.result.violations.size()}});
    for (const TransitionViolation& v : log.result.violations) {
      violations.push_back({{"log", log.name},
                            {"cycle", v.cycle},
                            {"object", v.object},
                            {"category", v.category},
                            {"quantity", v.quantity},
                            {"residual", v.residual},
                            {"bound", v.bound}});
    }
  }
  Json stats = Json::array();
  for (const StatisticRow& s : r.statistics)
    stats.push_back({{"policy", s.policy},
                     {"name", s.name},
                     {"unit", s.unit},
                     {"rcssserver", s.ref},
                     {"rcssserver_se", s.ref_se},
                     {"ours", s.ours},
                     {"ours_se", s.ours_se},
                     {"z", s.z},
                     {"p", s.p},
                     {"p_holm", s.p_holm},
                     {"note", s.note}});
  Json sees = Json::array();
  for (const CheckedSees& c : r.sees) {
    const SeeCheck& s = c.result;
    sees.push_back({{"run", c.name},
                    {"messages", s.messages},
                    {"objects", s.objects},
                    {"ambiguous", s.ambiguous},
                    {"distances", s.distances},
                    {"directions", s.directions},
                    {"violations", s.violations()},
                    {"examples", s.examples}});
  }
  return Json{{"suite", r.sees.empty() ? "keepaway" : "keepaway restricted vision"},
              {"checks", checks},
              {"sees", sees},
              {"transition_cycles", r.transition_cycles()},
              {"replays", replays},
              {"violations", violations.size()},
              {"violation_list", violations},
              {"statistics", stats},
              {"pass", r.pass()}};
}

}  // namespace testbed::keepaway
