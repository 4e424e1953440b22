#pragma once
// The bytes in which an MPI rank sends its share of a batch of games (game_pool.cpp):
// the batch's fingerprint, then the results of jobs first, first + stride, ... in order.
// Doubles travel as their bit patterns, so every rank gets exactly the results the
// player computed. The ranks of a job are one build on one kind of machine.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "evolve/distribution/game_pool.hpp"
#include "evolve/play/contestants.hpp"

namespace testbed::run {

// What identifies a batch: each job's contestant id, start state and stream key.
std::uint64_t batch_fingerprint(const Contestants& who, std::span<const GameJob> jobs);

std::string encode_share(std::uint64_t batch, const std::vector<GameResult>& results,
                         std::size_t first, std::size_t stride);
// Fills the share's slots of `results`; false when the fingerprint differs or the bytes
// do not hold exactly that share.
bool decode_share(const std::string& bytes, std::uint64_t batch, std::vector<GameResult>& results,
                  std::size_t first, std::size_t stride);

}  // namespace testbed::run
