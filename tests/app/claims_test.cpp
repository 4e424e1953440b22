// The claims table of `testbed report --claims`: each kind of comparison on runs whose
// values are set by hand, so every verdict below follows from the sign test's or the
// rank-sum test's exact p-values (or TOST's, issue 31), and bad claims files are refused by
// name.
#include "app/report/claims.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "evolve/experiment/experiment.hpp"

namespace testbed::cli {
namespace {

// A finished keepaway run whose phase-1 and final champions scored `p1` and `final` s.
RunResult keepaway_run(const std::string& config, double p1, double final, double best_mid = 1,
                       double best_end = 1) {
  RunResult r;
  r.name = config;
  r.config = config;
  r.finished = true;
  r.trained_field = 20;
  r.champions = {{1, 250, p1, 0.5}, {2, 125, final, 0.5}, {2, 250, final, 0.5}};
  r.other_fields[25] = final + 5;
  r.curve = {{1, 0, 0}, {2, 0, best_mid}, {3, 0, best_end}};
  return r;
}

// Eight runs each of "div" (finals 20..27 s) and "plain" (finals 10..17 s): wholly apart,
// so the exact rank-sum p is 2 / C(16, 8) = 1.6e-4.
ExperimentResults keepaway_batch(double scale = 1) {
  ExperimentResults e;
  e.name = "batch";
  e.task = "keepaway";
  e.scale = scale;
  e.configs = {"div", "plain"};
  for (int i = 0; i < 8; ++i) {
    // Phase 1 ends at 10..24 s, the final champions score 20..27 s: a narrower spread.
    e.runs.push_back(keepaway_run("div", 10 + 2 * i, 20 + i, 1, 2));
    e.runs.push_back(keepaway_run("plain", 9, 10 + i));
  }
  e.baselines[20]["hand-coded"] = {21.5, 0.3};
  e.baseline_games = 1000;
  return e;
}

std::string claim(const std::string& body) {
  return "[claims]\ntitle = \"T\"\n[[claim]]\ntext = \"the claim\"\na = \"div\"\n" + body;
}

// A finished acrobot run: its champions' times from hanging (`limit` when it failed) and
// generalisation starts solved, level by level.
RunResult acrobot_run(const std::string& config, std::vector<double> times, double limit,
                      std::vector<double> solved) {
  RunResult r;
  r.name = r.config = config;
  r.finished = true;
  for (std::size_t i = 0; i < times.size(); ++i)
    r.acrobot_reports.push_back({times[i], times[i] < limit, solved[i] / 100});
  r.generalisation_solved = solved.back() / 100;
  if (times.back() < limit) r.hanging_time_s = times.back();
  return r;
}

// The verdict cell of the table's only row.
std::string verdict_of(const ExperimentResults& e, const std::string& body) {
  const std::string section = claims_section(e, parse_claims(claim(body), "c.toml"));
  const auto row = section.find("| the claim |");
  EXPECT_NE(row, std::string::npos) << section;
  const std::string line = section.substr(row, section.find('\n', row) - row);
  return line.substr(line.rfind('|', line.size() - 2) + 2);
}

TEST(Claims, TwoConfigurationsWhollyApartAreReproducedOrReversedByDirection) {
  const ExperimentResults e = keepaway_batch();
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n"),
            "**reproduced** |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"less\"\n"),
            "**reversed** |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"differs\"\n"),
            "**reproduced** |");
  // Field 25 m: the same order, read from each run's other fields.
  EXPECT_EQ(verdict_of(e, "measure = \"field:25\"\nb = \"plain\"\nexpect = \"greater\"\n"),
            "**reproduced** |");
  // The size beside the test: the 64 differences are 10 + (i - j), so the Hodges-Lehmann
  // shift is 10 and the exact 95 % interval of 8 and 8 runs (C = 14) runs from 7 to 13.
  const std::string section = claims_section(
      e,
      parse_claims(claim("measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n"), "c.toml"));
  EXPECT_NE(section.find("23.50 vs 13.50 (medians); shift +10.00, 95 % interval +7.00 to "
                         "+13.00 (Hodges-Lehmann) |"),
            std::string::npos)
      << section;
  EXPECT_NE(section.find("| 8 / 8 (scale 1) |"), std::string::npos) << section;
  // A size the seed states is read against that interval.
  const auto with_size = [&](const std::string& size) {
    return claims_section(e, parse_claims(claim("measure = \"final\"\nb = \"plain\"\nsize = " +
                                                size + "\nexpect = \"greater\"\n"),
                                          "c.toml"));
  };
  EXPECT_NE(with_size("3").find("(Hodges-Lehmann); the seed's +3.00 outside it |"),
            std::string::npos);
  EXPECT_NE(with_size("13").find("the seed's +13.00 inside it |"), std::string::npos);
  EXPECT_NE(with_size("13.5").find("the seed's +13.50 outside it |"), std::string::npos);
}

// Issue 31: "as good as" needs equivalence shown, never a failed difference test. div and
// plain lie 10 s apart, so no margin of 1 s makes them equivalent; a copy of div shifted
// by 0.1 s is within it (8 against 8 runs, both one-sided tests exact).
TEST(Claims, AsGoodAsIsEquivalenceWithinTheMarginNotTheAbsenceOfADifference) {
  ExperimentResults e = keepaway_batch();
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"at-most\"\n"),
            "**differs** (a above) |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"at-least\"\n"),
            "**equivalent** (a difference inside the margin is significant too) |");
  e.configs.push_back("twin");
  for (int i = 0; i < 8; ++i) e.runs.push_back(keepaway_run("twin", 10, 20.1 + i));
  // Finals 20..27 against 20.1..27.1: a shift of -0.1, but with 8 runs a side spread over
  // 7 s the one-sided tests at -1 and +1 give p 0.36 and 0.14 (R's wilcox.test agrees).
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"twin\"\nexpect = \"equivalent\"\n"),
            "not shown equivalent |");
  // Twenty a side spread over 3.8 s show it: p 0.015 and 0.0047 (R's wilcox.test agrees).
  ExperimentResults wide;
  wide.name = "batch";
  wide.task = "keepaway";
  wide.configs = {"div", "twin"};
  for (int i = 0; i < 20; ++i) {
    wide.runs.push_back(keepaway_run("div", 10, 20 + 0.2 * i));
    wide.runs.push_back(keepaway_run("twin", 10, 20.1 + 0.2 * i));
  }
  EXPECT_EQ(verdict_of(wide, "measure = \"final\"\nb = \"twin\"\nexpect = \"equivalent\"\n"),
            "**equivalent** |");
  const std::string section = claims_section(
      wide, parse_claims(claim("measure = \"final\"\nb = \"twin\"\nexpect = \"equivalent\"\n"),
                         "c.toml"));
  EXPECT_NE(section.find("shift, TOST within ±1.00 s (rank-sum)"), std::string::npos) << section;
}

TEST(Claims, TimeToGoalCountsEveryRunAFailureAtTheEpisodeLimit) {
  // "fast" reaches the goal in 10..13 s in 4 runs; "slow" in 8 s in one run and never in
  // three (50 s). Dropping the failures would make slow the faster.
  ExperimentResults e;
  e.name = "batch";
  e.task = "acrobot";
  e.configs = {"fast", "slow"};
  for (int i = 0; i < 4; ++i) {
    e.runs.push_back(acrobot_run("fast", {10.0 + i}, 50, {80}));
    e.runs.push_back(acrobot_run("slow", {i == 0 ? 8.0 : 50.0}, 50, {60}));
  }
  const std::string section = claims_section(
      e, parse_claims("[[claim]]\ntext = \"the claim\"\na = \"fast\"\nb = \"slow\"\n"
                      "measure = \"hanging-time\"\nexpect = \"less\"\n",
                      "c.toml"));
  EXPECT_NE(section.find("11.50 vs 50.00 (medians); fast 0 of 4 failed; slow 3 of 4 failed"),
            std::string::npos)
      << section;
}

TEST(Claims, AYesNoMeasureIsCountedInRunsAndTestedForEquivalenceAsProportions) {
  // "div" reaches the goal from hanging in 3 of 4 runs, "plain" in 1 of 4.
  ExperimentResults e;
  e.name = "batch";
  e.task = "acrobot";
  e.scale = 1;
  e.configs = {"div", "plain"};
  for (int i = 0; i < 4; ++i)
    for (const char* config : {"div", "plain"}) {
      const bool reached = i < (std::string(config) == "div" ? 3 : 1);
      e.runs.push_back(acrobot_run(config, {reached ? 20.0 : 50.0}, 50, {50}));
    }
  const auto row = [&](const std::string& body) {
    const std::string section = claims_section(e, parse_claims(claim(body), "c.toml"));
    return section.substr(section.find("| the claim |"));
  };
  const std::string two = row("measure = \"reaches-goal\"\nb = \"plain\"\nexpect = \"greater\"\n");
  EXPECT_NE(two.find("| 3 of 4 runs vs 1 of 4 runs |"), std::string::npos) << two;
  EXPECT_EQ(two.find("shift"), std::string::npos) << two;
  const std::string at_least =
      row("measure = \"reaches-goal\"\nb = \"plain\"\nexpect = \"at-least\"\n");
  EXPECT_NE(at_least.find("difference +0.50, 95 % interval"), std::string::npos) << at_least;
  EXPECT_NE(at_least.find("one-sided against -0.15 of the runs (Newcombe)"), std::string::npos)
      << at_least;
  const std::string one = row("measure = \"reaches-goal\"\nvalue = 0.5\nexpect = \"greater\"\n");
  EXPECT_NE(one.find("| 3 of 4 runs vs 0.50 |"), std::string::npos) << one;
  // A measured quantity keeps its medians and shift.
  EXPECT_NE(row("measure = \"generalisation\"\nb = \"plain\"\nexpect = \"greater\"\n")
                .find("shift +0.00"),
            std::string::npos);
}

TEST(Claims, AgainstANumberOrABaselineTheSignTestDecides) {
  const ExperimentResults e = keepaway_batch();
  // Finals 20..27 against 19.5: 8 of 8 above, p = 2 / 256 = 0.0078.
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nvalue = 19.5\nexpect = \"greater\"\n"),
            "**reproduced** |");
  // Several thresholds: tested against the hardest (21.5: 6 above, 2 below, p 0.29).
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nvalue = [12, 19.5, 21.5]\nexpect = \"greater\"\n"),
            "not reproduced |");
  // Against Hand-coded's 21.5: 6 above, 2 below, p = 0.29.
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nbaseline = \"hand-coded\"\nexpect = \"greater\"\n"),
            "not reproduced |");
  // Phase 1 ends at 10..24 s: 4 above 16.5 and 4 below.
  EXPECT_EQ(verdict_of(e, "measure = \"phase-end:1\"\nvalue = 16.5\nexpect = \"greater\"\n"),
            "not reproduced |");
  // Run by run against its own other measure: the 25 m field is 5 s above the final.
  EXPECT_EQ(verdict_of(e, "measure = \"field:25\"\nagainst = \"final\"\nexpect = \"greater\"\n"),
            "**reproduced** |");
}

// A claim of several parts holds only if each does: its p is the largest part's, and
// parts that lean different ways reproduce nothing.
TEST(Claims, PartsAreAnIntersectionUnionTest) {
  const ExperimentResults e = keepaway_batch();
  const std::string both =
      claim("expect = \"greater\"\n[[claim.part]]\nmeasure = \"final\"\nb = \"plain\"\n"
            "[[claim.part]]\nmeasure = \"final\"\nvalue = 21.5\n");
  const std::string section = claims_section(e, parse_claims(both, "c.toml"));
  // Parts: rank-sum p 1.6e-4 and sign test p 0.29; the row's p is 0.29.
  EXPECT_NE(section.find("| 0.289 | 0.289 |"), std::string::npos) << section;
  EXPECT_NE(section.find("div vs plain: rank-sum"), std::string::npos) << section;
  const std::string mixed =
      claim("expect = \"greater\"\n[[claim.part]]\nmeasure = \"final\"\nb = \"plain\"\n"
            "[[claim.part]]\nmeasure = \"final\"\nvalue = 30\n");
  EXPECT_NE(claims_section(e, parse_claims(mixed, "c.toml"))
                .find("not reproduced (its parts lean different ways) |"),
            std::string::npos);
}

TEST(Claims, EstimatesReadTheSeedsFigureAgainstOurIntervalAndStayOutOfHolm) {
  const ExperimentResults e = keepaway_batch();
  // div's finals 20..27: with 8 runs the 95 % median interval is [x(1), x(8)] = [20, 27]
  // (P(B <= 0) = 0.004; P(B <= 1) = 0.035 > 0.025).
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nexpect = \"estimate\"\nsize = 26\n"),
            "the seed's figure inside our interval |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nexpect = \"estimate\"\nsize = 28\n"),
            "the seed's figure outside our interval |");
  // Two runs hold no 95 % interval of a median: not tested, rather than "outside".
  ExperimentResults two = e;
  two.runs.resize(4);
  EXPECT_EQ(verdict_of(two, "measure = \"final\"\nexpect = \"estimate\"\nsize = 26\n"),
            "not tested: too few runs for a 95 % interval |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nexpect = \"estimate\"\npublished = "
                          "[{ name = \"X\", low = 27.5, high = 30 }]\n"),
            "overlaps none |");
  const std::string text =
      claim("measure = \"final\"\nexpect = \"estimate\"\nsize = 26\n") +
      "[[claim]]\ntext = \"second\"\na = \"div\"\nmeasure = \"final\"\nvalue = 19.5\n"
      "expect = \"greater\"\n[[claim]]\ntext = \"third\"\na = \"div\"\nmeasure = \"final\"\n"
      "expect = \"describe\"\n";
  const std::string section = claims_section(e, parse_claims(text, "c.toml"));
  EXPECT_NE(section.find("Holm's correction over the 1 rows with a test"), std::string::npos)
      << section;
  EXPECT_NE(section.find("| 0.008 | 0.008 | 8 (scale 1) | – | **reproduced** |"),
            std::string::npos)
      << section;
  EXPECT_NE(section.find("| description (no test) |"), std::string::npos) << section;
}

TEST(Claims, AMeasureStillMovingIsSaidBesideAVerdictThatStands) {
  ExperimentResults e = keepaway_batch();
  // div's champion tested at phase 2 gen 125 scored 1 s less than its final in every run.
  for (RunResult& r : e.runs)
    if (r.config == "div") r.champions[1].mean -= 1;
  const std::string section = claims_section(
      e, parse_claims(claim("measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n"),
                      "c.toml"));
  EXPECT_NE(section.find("| div: final up in 8 runs, down in 0 since the reporting point before "
                         "(sign test p 0.008) | **reproduced** |"),
            std::string::npos)
      << section;
}

TEST(Claims, TheJsonTableHoldsWhatTheMarkdownShows) {
  const ExperimentResults e = keepaway_batch();
  const ClaimSet s = parse_claims(
      claim("id = \"1\"\nmeasure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\nsize = 3\n"),
      "c.toml");
  const Json j = claims_json(test_claims(e, s));
  EXPECT_EQ(j["format"], "testbed-claims");
  EXPECT_EQ(j["holm_family"], 1);
  const Json& row = j["rows"].at(0);
  EXPECT_EQ(row["id"], "1");
  EXPECT_EQ(row["outcome"], "reproduced");
  EXPECT_NEAR(row["p"].get<double>(), 2.0 / 12870, 1e-12);  // 2 / C(16, 8)
  EXPECT_EQ(row["parts"][0]["shift"], 10.0);
  EXPECT_EQ(row["parts"][0]["shift_interval"], (Json{7.0, 13.0}));
  EXPECT_EQ(row["parts"][0]["inside"], false);
  EXPECT_EQ(row["parts"][0]["runs"], (Json{8, 8}));
}

TEST(Claims, ASpreadIsComparedRunByRunAgainstTheSameRunsOtherMeasure) {
  ExperimentResults e = keepaway_batch();
  // Phase-1 distances to the median 17: 7, 5, 3, 1, 1, 3, 5, 7; final ones to 23.5: 3.5,
  // 2.5, 1.5, 0.5, 0.5, 1.5, 2.5, 3.5. Closer in all 8 runs: p = 0.0078.
  EXPECT_EQ(
      verdict_of(e, "measure = \"final\"\nagainst = \"phase-end:1\"\nexpect = \"narrower\"\n"),
      "**reproduced** |");
  const std::string section = claims_section(
      e, parse_claims(claim("measure = \"final\"\nagainst = \"phase-end:1\"\nexpect = "
                            "\"narrower\"\n"),
                      "c.toml"));
  EXPECT_NE(section.find("8 closer, 0 farther (n 8)"), std::string::npos) << section;
}

TEST(Claims, HolmAdjustsOverTheRows) {
  // Two rows with p 0.0078 each: Holm gives 0.0156 to both, still below 0.05.
  const std::string text = claim("measure = \"final\"\nvalue = 19.5\nexpect = \"greater\"\n") +
                           "[[claim]]\ntext = \"second\"\na = \"div\"\nmeasure = \"final\"\n"
                           "value = 19.5\nexpect = \"greater\"\n";
  const std::string section = claims_section(keepaway_batch(), parse_claims(text, "c.toml"));
  EXPECT_NE(section.find("| 0.008 | 0.016 | 8 (scale 1) | – | **reproduced** |"), std::string::npos)
      << section;
}

TEST(Claims, BadClaimsAreRefusedNamingFileKeyAndAllowedValues) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      claims_section(keepaway_batch(), parse_claims(text, "c.toml"));
    } catch (const UserError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::pair<std::string, std::string> cases[] = {
      {claim("measure = \"final\"\nb = \"nobody\"\nexpect = \"greater\"\n"),
       "c.toml: claim[1].b: 'nobody' is not a configuration of experiment batch (allowed: div, "
       "plain)"},
      {claim("measure = \"height\"\nb = \"plain\"\nexpect = \"greater\"\n"),
       "c.toml: claim[1].measure: 'height' is not a measure (allowed: final, phase-end:N"},
      {claim("measure = \"phase-end:1.5\"\nb = \"plain\"\nexpect = \"greater\"\n"),
       "claim[1].measure: 'phase-end:1.5' is not a measure"},
      {claim("measure = \"field:-3\"\nb = \"plain\"\nexpect = \"greater\"\n"),
       "claim[1].measure: 'field:-3' is not a measure"},
      {claim("measure = \"generalisation\"\nb = \"plain\"\nexpect = \"greater\"\n"),
       "'generalisation' is not a measure of keepaway experiments (allowed: final, "
       "phase-end:N, field:F, phase-hours:N)"},
      {claim("measure = \"final\"\nb = \"plain\"\nvalue = 3\nexpect = \"greater\"\n"),
       "claim[1].b: give exactly one of b, value, baseline or against"},
      {claim("measure = \"final\"\nvalue = 3\nsize = 1\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: goes with 'estimate', or with greater / less against 'b'"},
      {claim("measure = \"final\"\nb = \"plain\"\nsize = \"3 s\"\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: must be a finite number"},
      {claim("measure = \"reaches-goal\"\nb = \"plain\"\nsize = 1\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: does not go with a yes/no measure (reaches-goal)"},
      {claim("measure = \"final\"\nb = \"plain\"\nexpect = \"bigger\"\n"),
       "claim[1].expect: 'bigger' is not allowed (allowed: greater, less, differs, narrower, "
       "equivalent, at-least, at-most, estimate, describe)"},
      {claim("measure = \"final\"\nvalue = 3\nexpect = \"at-least\"\n"),
       "claim[1].expect: 'at-least' compares two configurations: give 'b'"},
      {claim("measure = \"phase-hours:1\"\nb = \"plain\"\nexpect = \"equivalent\"\n"),
       "claim[1].measure: 'phase-hours:1' has no margin of equivalence (measures with one: "
       "final, phase-end:N, field:F, hanging-time, generalisation, reaches-goal)"},
      {claim("measure = \"final\"\nexpect = \"estimate\"\n"),
       "claim[1].size: an estimate needs the seed's 'size' or 'published'"},
      {claim("measure = \"final\"\nb = \"plain\"\n"), "claim[1].expect: missing"},
      {claim("measure = \"size:instrucshuns\"\nexpect = \"describe\"\n"),
       "claim[1].measure: 'size:instrucshuns' is not a measure"},
      {claim("measure = \"final\"\nagainst = \"phase-end:1\"\nexpect = \"describe\"\n"),
       "claim[1].against: goes with greater, less, differs or narrower"},
      {claim("expect = \"greater\"\n[[claim.part]]\nmeasure = \"final\"\nb = \"plain\"\n"
             "[[claim.part]]\nmeasure = \"final\"\nb = \"plain\"\nexpect = \"equivalent\"\n"),
       "claim[1].part[2].expect: a claim's parts must be of one kind (the claim's: greater)"},
      {claim("expect = \"greater\"\n[[claim.part]]\nb = \"plain\"\n"),
       "claim[1].part[1].measure: missing"},
      {claim("measure = \"final\"\nb = \"plain\"\nexpect = \"narrower\"\n"),
       "'narrower' goes with 'against'"},
      {claim("measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\ncolour = 1\n"),
       "claim[1].colour: unknown key"},
      {claim("measure = \"final\"\nbaseline = \"random\"\nexpect = \"greater\"\n"),
       "no random baseline on the 20.00 m field"},
      {"[claims]\nalpha = 2\n[[claim]]\n", "c.toml: claims.alpha: must be a number in (0, 1)"},
      {"[claims]\ntitle = \"none\"\n", "c.toml: claim: missing"},
      {"[[claim]\n", "c.toml:1:"},
  };
  for (const auto& [text, message] : cases)
    EXPECT_NE(error_of(text).find(message), std::string::npos) << error_of(text);
}

TEST(Claims, TooFewRunsOrNoBaselinesYetAreSaidNotTestedAndLeftOutOfHolm) {
  ExperimentResults e = keepaway_batch();
  e.runs.resize(2);  // one run of each configuration
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n"),
            "not tested: fewer than 2 finished runs |");
  // A batch still running has no baselines.json: its baseline claims wait, the others are
  // tested, and Holm counts only those (one row: p 0.0078 stays 0.0078).
  ExperimentResults running = keepaway_batch();
  running.baselines.clear();
  const std::string text =
      claim("measure = \"final\"\nbaseline = \"hand-coded\"\nexpect = \"greater\"\n") +
      "[[claim]]\ntext = \"second\"\na = \"div\"\nmeasure = \"final\"\nvalue = 19.5\n"
      "expect = \"greater\"\n";
  const std::string section = claims_section(running, parse_claims(text, "c.toml"));
  EXPECT_NE(section.find("not tested: the batch has no baselines yet |"), std::string::npos)
      << section;
  EXPECT_NE(section.find("| 0.008 | 0.008 | 8 (scale 1) | – | **reproduced** |"), std::string::npos)
      << section;
}

// Every shipped claims file names only configurations of the spec it belongs to (the same
// name without ".claims") and measures of that spec's task, so a typo shows here and not
// at the end of a batch of many core-hours.
TEST(Claims, ShippedClaimsFilesFitTheirSpecs) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TESTBED_SOURCE_DIR) / "assets" / "experiments";
  int files = 0;
  for (const fs::directory_entry& f : fs::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    const std::string suffix = ".claims.toml";
    if (name.size() <= suffix.size() || !name.ends_with(suffix)) continue;
    ++files;
    const fs::path spec_file = dir / (name.substr(0, name.size() - suffix.size()) + ".toml");
    ASSERT_TRUE(fs::exists(spec_file)) << name << " has no spec " << spec_file;
    const run::ExperimentSpec spec =
        run::parse_experiment_spec(read_file(spec_file), spec_file.string(), dir);
    ExperimentResults e;
    e.name = spec.name;
    e.task = run::plan_runs(spec, {1.0, 1}).front().task;
    for (const run::ExperimentConfig& c : spec.configs) e.configs.push_back(c.name);
    const ClaimSet claims = read_claims(f.path());
    const std::string section = claims_section(e, claims);  // throws on a name it lacks
    for (const Claim& c : claims.claims)
      EXPECT_NE(section.find("| " + c.text + " |"), std::string::npos) << name << ": " << c.text;
  }
  EXPECT_GE(files, 4);  // seed 000, seed 001 on RK4 and on ODE, and its lc sensitivity
}

}  // namespace
}  // namespace testbed::cli
