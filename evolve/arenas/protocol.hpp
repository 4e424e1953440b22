#pragma once
// The seeds' champion protocols, which the arenas' champion() and measure_final() run. Keepaway
// (seed 000): at each reporting generation every surviving host plays host_games games, the best of
// them (highest mean, then smaller id) plays test_games test games; at the end the final champion
// also plays test_games on other field sizes without retraining. All hosts play the same game
// streams, and every test uses the same test streams, so comparisons share their noise. Acrobot
// (seed 001): at the last generation of a level the champion is the host that solved
// the largest share of the training points (then higher fitness, then smaller id); it
// reports decisions from hanging and the share of the 100 generalisation starts solved.
#include <cstdint>
#include <span>
#include <vector>

#include "core/json_file.hpp"
#include "evolve/arenas/acrobot_arena.hpp"
#include "evolve/arenas/keepaway_settings.hpp"
#include "evolve/distribution/game_pool.hpp"
#include "evolve/play/contestants.hpp"

namespace testbed::run {

Champion keepaway_champion(const Contestants& who, int level, int generation, std::uint64_t seed,
                           const Protocol& protocol, GamePool& pool);

// The final champion (contestant `index`) on each of protocol.other_fields (square
// regions, in metres).
Json keepaway_other_fields(const Contestants& who, std::size_t index, std::uint64_t seed,
                           const keepaway::Params& trained_on, const Protocol& protocol,
                           int threads, Cluster* cluster);

Champion acrobot_champion(const Contestants& who, const AcrobotArena& arena,
                          const std::map<std::uint64_t, double>& score);

}  // namespace testbed::run
