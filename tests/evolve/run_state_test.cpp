// Checkpoint round trip: what is saved loads back to the same state, byte for byte.
#include "evolve/run/run_state.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "evolve/sbb/variation.hpp"

namespace testbed::run {
namespace {

namespace fs = std::filesystem;

RunState some_state() {
  RunState s;
  sbb::Params params;
  params.hosts = 10;
  params.gap = 5;
  s.archive = sbb::ProfileArchive(8);
  for (int i = 0; i < 8; ++i) s.archive.add(std::vector<double>{0.1 * i, -1.0 / (i + 1), 1e-300, 3.0});
  sbb::Breeder breeder(params, 4, s.ids, s.archive);
  Rng rng(3);
  s.population.num_actions = 3;
  breeder.initialise(s.population, 1, rng);
  s.population.hosts.front().active.insert(s.population.hosts.front().members.front());
  s.generation = 1;
  s.counters = Counters{100, 12345, 678.9, 1.5};
  s.arena = Json{{"anything", {1, 2, 3}}};
  s.reports = Json::array({Json{{"phase", 1}, {"mean", 0.1 + 0.2}}});
  return s;
}

TEST(Checkpoint, SaveLoadSaveGivesTheSameBytes) {
  const fs::path dir = fs::temp_directory_path() / ("testbed_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const RunState s = some_state();
  save_checkpoint(dir / "a.json", s, "cafe");
  const RunState back = load_checkpoint(dir / "a.json", "cafe", 8, 4, 3, 8);
  save_checkpoint(dir / "b.json", back, "cafe");
  EXPECT_EQ(read_file(dir / "a.json"), read_file(dir / "b.json"));
  back.population.check_invariants();
  EXPECT_EQ(back.population.hosts.front().active, s.population.hosts.front().active);
  EXPECT_EQ(back.archive.points(), s.archive.points());
  // Tied to its config: another hash is refused, naming the file.
  try {
    load_checkpoint(dir / "a.json", "beef", 8, 4, 3, 8);
    ADD_FAILURE() << "accepted a checkpoint of another config";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("a.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("config_hash"), std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::run
