// Double-pole balancing end to end: NEAT solves the velocity variant and the run stops
// there, with the evaluations it took in the result line and summary.json; the champion
// replays to the same figures with `testbed eval`; SBB trains on it through the same
// registry; Sarsa is refused; the cross-validation suite passes (rendering:
// render_cli_test.cpp).
#include "app/cli_fixture.hpp"
#include "app/tiny_configs.hpp"
#include "core/json_file.hpp"

namespace testbed {
namespace {

TEST_F(Cli, NeatSolvesTheDoublePoleWithVelocitiesAndStopsThere) {
  write("dpv.toml", kTinyDoublePole);
  const Result r = run("train dpv.toml --out dpv --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json summary = read_json_file(dir_ / "dpv/summary.json");
  ASSERT_TRUE(summary["evaluations_to_solve"].is_number()) << summary.dump(2);
  const long evaluations = summary["evaluations_to_solve"].get<long>();
  EXPECT_NE(r.out.find("solved after " + std::to_string(evaluations) + " evaluations"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(summary["task_id"], "doublepole-v1");
  // Solved before the last generation: the run ended there, its final champion the solver.
  EXPECT_LT(summary["generations_done"].get<int>(), 60);
  EXPECT_EQ(summary["status"], "finished");
  const Json& champion = summary["final_champion"];
  EXPECT_EQ(champion["balanced_decisions"], 100000);
  EXPECT_EQ(champion["evaluations_to_solve"], evaluations);
  // 150 genomes a generation, counted up to the solver.
  EXPECT_GT(evaluations, 150 * (summary["generations_done"].get<long>() - 1));
  EXPECT_LE(evaluations, 150 * summary["generations_done"].get<long>());

  const Result e = run("eval dpv/champion.json --json");
  ASSERT_EQ(e.code, 0) << e.err;
  const Json j = Json::parse(e.out);
  EXPECT_EQ(j["balanced_decisions"], 100000);
  EXPECT_EQ(j["generalisation_solved"], champion["generalisation_solved"]);
  // Flags its eval does not honour are named as ignored; the report is the same.
  const Result ignored = run("eval dpv/champion.json --episodes 3 --seed 2 --json");
  ASSERT_EQ(ignored.code, 0) << ignored.err;
  EXPECT_EQ(ignored.out, e.out);
  EXPECT_NE(ignored.err.find("--episodes, --seed do not apply to the doublepole task's eval (it "
                             "takes --record, --json); ignored"),
            std::string::npos)
      << ignored.err;
  EXPECT_EQ(e.err.find("ignored"), std::string::npos) << e.err;

  // One thread trains the same run.
  ASSERT_EQ(run("train dpv.toml --out one --threads 1 --quiet").code, 0);
  EXPECT_EQ(file("dpv/champion.json"), file("one/champion.json"));
}

// The paper's continuous force: one output neuron whose value sets one of 101 pushes. The
// policy file says so, and eval replays it (seed 17 solves in generation 20).
TEST_F(Cli, NeatWithOneLevelOutputSolvesAndReplays) {
  write("level.toml",
        std::string(kTinyDoublePole) + "outputs = \"level\"\n[doublepole]\nforce_levels = 101\n");
  const Result r = run("train level.toml --out level --set train.seed=17 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json policy = read_json_file(dir_ / "level/champion.json");
  EXPECT_EQ(policy["num_actions"], 101);
  EXPECT_EQ(policy["policy"]["output_decoding"], "level");
  const Json summary = read_json_file(dir_ / "level/summary.json");
  ASSERT_TRUE(summary["evaluations_to_solve"].is_number()) << summary.dump(2);
  const Result e = run("eval level/champion.json --json");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(Json::parse(e.out)["balanced_decisions"], 100000);
  // An argmax policy file (every file before the option) has no output_decoding key.
  ASSERT_EQ(run("train level.toml --out argmax --set neat.outputs=argmax --set train.generations=2 "
                "--quiet")
                .code,
            0);
  EXPECT_FALSE(read_json_file(dir_ / "argmax/champion.json")["policy"].contains("output_decoding"));
}

// neat.bias_input (NEAT 1.2.1's pole code feeds 0.5): the policy file keeps it, so eval
// replays the champion as training played it; files without the key mean 1.
TEST_F(Cli, NeatsBiasInputIsKeptInThePolicyFileAndReplayed) {
  write("bias.toml", kTinyDoublePole);
  const Result r =
      run("train bias.toml --out half --set neat.bias_input=0.5 --set train.generations=3 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  Json policy = read_json_file(dir_ / "half/champion.json");
  EXPECT_EQ(policy["policy"]["bias_input"], 0.5);
  const Json trained = read_json_file(dir_ / "half/summary.json")["final_champion"];
  const Result e = run("eval half/champion.json --json");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(Json::parse(e.out)["balanced_decisions"], trained["balanced_decisions"]);
  EXPECT_EQ(Json::parse(e.out)["generalisation_solved"], trained["generalisation_solved"]);
  policy["policy"]["bias_input"] = "half";
  write("bad.json", policy.dump());
  expect_bad_input({{"eval bad.json", "bad.json: policy: bias_input"},
                    {"train bias.toml --out x --set neat.bias_input=inf", "neat.bias_input"}});
  ASSERT_EQ(run("train bias.toml --out one --set train.generations=1 --quiet").code, 0);
  EXPECT_FALSE(read_json_file(dir_ / "one/champion.json")["policy"].contains("bias_input"));
}

TEST_F(Cli, SbbTrainsOnTheDoublePoleAndSarsaIsRefused) {
  write("sbb.toml",
        "[train]\ntask = \"doublepole\"\nlevels = 2\ngenerations = 2\n"
        "[sbb]\nhosts = 10\ngap = 5\n[doublepole]\nmax_decisions = 500\n");
  const Result r = run("train sbb.toml --out sbb");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("result: final champion balances "), std::string::npos) << r.out;
  EXPECT_TRUE(read_json_file(dir_ / "sbb/summary.json").contains("evaluations_to_solve"));
  write("sarsa.toml", "[train]\ntask = \"doublepole\"\nalgorithm = \"sarsa\"\n");
  expect_bad_input({{"train sarsa.toml --out s", "does not train on train.task = \"doublepole\""}});
}

TEST_F(Cli, DoublePoleCrossvalPasses) {
  const Result r = run("crossval doublepole --json");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["suite"], "doublepole");
  EXPECT_TRUE(j["pass"].get<bool>());
  EXPECT_EQ(j["checks"].size(), 10u);
}

}  // namespace
}  // namespace testbed
