// Checkpoint round trips: the run state, and each learner's state, load back to the same
// bytes, and a restored learner continues exactly as the original.
#include "evolve/training/run_state.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "evolve/neat/neat_learner.hpp"
#include "evolve/sbb/sbb_learner.hpp"
#include "sims/acrobot/episode.hpp"

namespace testbed::run {
namespace {

namespace fs = std::filesystem;

// Scores every contestant by a hash of its id and the generation: enough to drive
// selection without playing games.
class FakeContext final : public GenerationContext {
 public:
  int gen = 1;
  int level() const override { return 0; }
  int generation() const override { return gen; }
  const Evaluation& evaluate(const Contestants& who) override {
    e_ = Evaluation{};
    for (std::size_t i = 0; i < who.size(); ++i) {
      const double f =
          static_cast<double>(mix64(who.id(i) * 977 + static_cast<std::uint64_t>(gen)) % 1000);
      e_.score[who.id(i)] = e_.selection[who.id(i)] = f;
      e_.states.push_back({0.1 * static_cast<double>(i), 1.0, -2.0, 0.5});
    }
    return e_;
  }
  const Evaluation& played(Id, const std::vector<Outcome>&) override { return e_; }
  bool last_of_level() const override { return false; }
  bool final() const override { return false; }
  void report(const Contestants&) override {}
  void finish_run() override {}
  void forget(const std::vector<Id>&) override {}
  Rng stream(std::uint64_t purpose) const override {
    return Rng::stream(1, {purpose, 0, static_cast<std::uint64_t>(gen)});
  }

 private:
  Evaluation e_;
};

template <class L, class P>
void expect_round_trip(const P& params) {
  const acrobot::AcrobotTask task(acrobot::Params::for_case(1, acrobot::EngineKind::rk4));
  L a(params, task, 7);
  a.start();
  FakeContext ctx;
  for (ctx.gen = 1; ctx.gen <= 3; ++ctx.gen) a.generation(ctx);
  const Json saved = a.save();
  L b(params, task, 7);
  b.load(saved, "test checkpoint");
  EXPECT_EQ(b.save().dump(), saved.dump());
  a.generation(ctx);
  b.generation(ctx);
  EXPECT_EQ(a.save().dump(), b.save().dump()) << "a restored learner continues differently";
}

TEST(Checkpoint, SbbLearnerStateRoundTripsAndContinuesIdentically) {
  sbb::Params p;
  p.hosts = 12;
  p.gap = 6;
  expect_round_trip<SbbLearner>(p);
}

TEST(Checkpoint, NeatLearnerStateRoundTripsAndContinuesIdentically) {
  neat::Params p;
  p.population = 30;
  expect_round_trip<NeatLearner>(p);
}

TEST(Checkpoint, SaveLoadSaveGivesTheSameBytesAndChecksTheConfigHash) {
  const fs::path dir = fs::temp_directory_path() / ("testbed_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  RunState s;
  s.level = 1;
  s.generation = 4;
  s.counters = Counters{100, 12345, 678.9, 1.5};
  s.learner = Json{{"population", {1.0 / 3.0, 1e-300}}};
  s.arena = Json{{"anything", {1, 2, 3}}};
  s.reports = Json::array({Json{{"phase", 1}, {"mean", 0.1 + 0.2}}});
  save_checkpoint(dir / "a.json", s, "cafe");
  const RunState back = load_checkpoint(dir / "a.json", "cafe");
  save_checkpoint(dir / "b.json", back, "cafe");
  EXPECT_EQ(read_file(dir / "a.json"), read_file(dir / "b.json"));
  try {
    load_checkpoint(dir / "a.json", "beef");
    ADD_FAILURE() << "accepted a checkpoint of another config";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("a.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("config_hash"), std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::run
