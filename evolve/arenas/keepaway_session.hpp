#pragma once
// Keepaway episodes played as one rcssserver run plays them: back to back on one episode
// whose drop-ball rule keeps counting across resets (KeepawayEpisode::set_server_session),
// episode i on the stream (seed, i) with make_policy(i), in order on one thread. What the
// server's logged runs are compared with (crossval, calibration, `keepaway eval
// --session`); training plays independent episodes (evaluate.hpp).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "evolve/distribution/evaluate.hpp"
#include "sims/keepaway/episode.hpp"

namespace testbed {

// Called before episode i resets, to attach its recorders (record_to, server_log_to; they
// stay attached until changed).
using SessionHook = std::function<void(std::size_t episode, keepaway::KeepawayEpisode&)>;

std::vector<Outcome> play_keepaway_session(const keepaway::Params& params,
                                           const PolicyFactory& make_policy, std::uint64_t seed,
                                           std::size_t episodes,
                                           const SessionHook& before = {});

}  // namespace testbed
