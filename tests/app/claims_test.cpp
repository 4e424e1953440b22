// The claims table of `testbed report --claims`: each kind of comparison on runs whose
// values are set by hand, so every verdict below follows from the sign test's or the
// rank-sum test's exact p-values, and bad claims files are refused by name.
#include "app/report/claims.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "evolve/run/experiment.hpp"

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
  r.champions = {{1, 250, p1, 0.5}, {2, 250, final, 0.5}};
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
            "**reproduced** at scale 1 |");
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"less\"\n"),
            "**reversed** at scale 1 |");
  // "As good as": ahead is reproduced, behind reversed.
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"at-most\"\n"),
            "**reversed** at scale 1 |");
  // Field 25 m: the same order, read from each run's other fields.
  EXPECT_EQ(verdict_of(e, "measure = \"field:25\"\nb = \"plain\"\nexpect = \"greater\"\n"),
            "**reproduced** at scale 1 |");
  // The size beside the test: the 64 differences are 10 + (i - j), so the Hodges-Lehmann
  // shift is 10 and the exact 95 % interval of 8 and 8 runs (C = 14) runs from 7 to 13.
  const std::string section = claims_section(
      e,
      parse_claims(claim("measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n"), "c.toml"));
  EXPECT_NE(section.find("(medians; difference +10.00); shift +10.00, 95 % interval +7.00 to "
                         "+13.00 (Hodges-Lehmann) |"),
            std::string::npos)
      << section;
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

TEST(Claims, AYesNoMeasureIsCountedInRunsNotInMediansOrShifts) {
  // "div" reaches the goal from hanging in 3 of 4 runs, "plain" in 1 of 4.
  ExperimentResults e;
  e.name = "batch";
  e.task = "acrobot";
  e.scale = 1;
  e.configs = {"div", "plain"};
  for (int i = 0; i < 4; ++i) {
    for (const char* config : {"div", "plain"}) {
      RunResult r;
      r.name = r.config = config;
      r.finished = true;
      r.generalisation_solved = 0.5;
      if (i < (std::string(config) == "div" ? 3 : 1)) r.hanging_time_s = 20;
      e.runs.push_back(r);
    }
  }
  const auto row = [&](const std::string& body) {
    const std::string section = claims_section(e, parse_claims(claim(body), "c.toml"));
    return section.substr(section.find("| the claim |"));
  };
  const std::string two = row("measure = \"reaches-goal\"\nb = \"plain\"\nexpect = \"at-least\"\n");
  EXPECT_NE(two.find("| 3 of 4 runs vs 1 of 4 runs |"), std::string::npos) << two;
  EXPECT_EQ(two.find("shift"), std::string::npos) << two;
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
            "**reproduced** at scale 1 |");
  // Against Hand-coded's 21.5: 6 above, 2 below, p = 0.29.
  EXPECT_EQ(verdict_of(e, "measure = \"final\"\nbaseline = \"hand-coded\"\nexpect = \"greater\"\n"),
            "**not reproduced** at scale 1 (no difference shown) |");
  EXPECT_EQ(
      verdict_of(e, "measure = \"final\"\nbaseline = \"hand-coded\"\nexpect = \"at-least\"\n"),
      "**reproduced** at scale 1 (no difference shown) |");
  // Phase 1 ends at 10..24 s: 4 above 16.5 and 4 below.
  EXPECT_EQ(verdict_of(e, "measure = \"phase-end:1\"\nvalue = 16.5\nexpect = \"greater\"\n"),
            "**not reproduced** at scale 1 (no difference shown) |");
}

TEST(Claims, ASpreadIsComparedRunByRunAgainstTheSameRunsOtherMeasure) {
  ExperimentResults e = keepaway_batch();
  // Phase-1 distances to the median 17: 7, 5, 3, 1, 1, 3, 5, 7; final ones to 23.5: 3.5,
  // 2.5, 1.5, 0.5, 0.5, 1.5, 2.5, 3.5. Closer in all 8 runs: p = 0.0078.
  EXPECT_EQ(
      verdict_of(e, "measure = \"final\"\nagainst = \"phase-end:1\"\nexpect = \"narrower\"\n"),
      "**reproduced** at scale 1 |");
  const std::string section = claims_section(
      e, parse_claims(claim("measure = \"final\"\nagainst = \"phase-end:1\"\nexpect = "
                            "\"narrower\"\n"),
                      "c.toml"));
  EXPECT_NE(section.find("8 closer, 0 farther (n 8)"), std::string::npos) << section;
}

TEST(Claims, AtAReducedScaleAConfigurationStillChangingMakesTheClaimUntestable) {
  // div's best score rises from 1 to 2 over its second half in all 8 runs (p 0.0078).
  const ExperimentResults e = keepaway_batch(0.1);
  const std::string v = verdict_of(e, "measure = \"final\"\nb = \"plain\"\nexpect = \"greater\"\n");
  EXPECT_EQ(v.rfind("not testable at scale 0.1: div still changing", 0), 0u) << v;
  // plain's curve is flat, so its claim against a number is tested.
  ExperimentResults flat = keepaway_batch(0.1);
  for (RunResult& r : flat.runs) r.curve.back().best = r.curve[1].best;
  EXPECT_EQ(verdict_of(flat, "measure = \"final\"\nvalue = 19.5\nexpect = \"greater\"\n"),
            "**reproduced** at scale 0.1 |");
  // A score still falling (Sarsa's decisions to the goal) counts as well.
  ExperimentResults falling = keepaway_batch(0.1);
  for (RunResult& r : falling.runs) r.curve.back().best = r.curve[1].best - 1;
  EXPECT_EQ(verdict_of(falling, "measure = \"final\"\nvalue = 19.5\nexpect = \"greater\"\n")
                .rfind("not testable at scale 0.1: div still changing (best score at the end "
                       "above halfway's in 0 runs, below in 8",
                       0),
            0u);
}

TEST(Claims, HolmAdjustsOverTheRows) {
  // Two rows with p 0.0078 each: Holm gives 0.0156 to both, still below 0.05.
  const std::string text = claim("measure = \"final\"\nvalue = 19.5\nexpect = \"greater\"\n") +
                           "[[claim]]\ntext = \"second\"\na = \"div\"\nmeasure = \"final\"\n"
                           "value = 19.5\nexpect = \"greater\"\n";
  const std::string section = claims_section(keepaway_batch(), parse_claims(text, "c.toml"));
  EXPECT_NE(section.find("| 0.008 | 0.016 | **reproduced** at scale 1 |"), std::string::npos)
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
       "phase-end:N, field:F)"},
      {claim("measure = \"final\"\nb = \"plain\"\nvalue = 3\nexpect = \"greater\"\n"),
       "claim[1].b: give exactly one of b, value, baseline or against"},
      {claim("measure = \"final\"\nvalue = 3\nsize = 1\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: goes with 'b' only"},
      {claim("measure = \"final\"\nb = \"plain\"\nsize = \"3 s\"\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: must be a finite number"},
      {claim("measure = \"reaches-goal\"\nb = \"plain\"\nsize = 1\nexpect = \"greater\"\n"),
       "c.toml: claim[1].size: does not go with a yes/no measure (reaches-goal)"},
      {claim("measure = \"final\"\nb = \"plain\"\nexpect = \"bigger\"\n"),
       "claim[1].expect: 'bigger' is not allowed (allowed: greater, less, at-least, at-most, "
       "narrower)"},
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
  EXPECT_NE(section.find("| 0.008 | 0.008 | **reproduced** at scale 1 |"), std::string::npos)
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
  EXPECT_GE(files, 3);  // seed 000, seed 001 and its lc sensitivity
}

}  // namespace
}  // namespace testbed::cli
