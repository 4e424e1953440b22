// Our skills against the keepaway framework's own decisions, one decision at a time: the
// framework's takers, run on rcssserver with scripts/rcss-patches/keepaway-taker-log.patch,
// logged their beliefs and their command every cycle (tests/data/keepaway-rcss-decisions,
// its README says how); each intercept decision is replayed through Skills::intercept on
// those beliefs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "sims/keepaway/params.hpp"
#include "sims/keepaway/perception.hpp"
#include "sims/keepaway/rcss_log.hpp"
#include "sims/keepaway/skills.hpp"

namespace testbed::keepaway {
namespace {

namespace fs = std::filesystem;

struct Agreement {
  long decisions = 0, same_kind = 0;
  long dashes = 0, dashes_close = 0;  // power within 1
  long turns = 0, turns_close = 0;    // moment within 1 degree
};

Agreement replay_taker_intercepts(const fs::path& log) {
  const Params p;
  const Skills skills(p);
  std::map<int, InterceptMemory> memory;  // per taker (unum)
  Agreement a;
  std::istringstream lines(rcss::read_log_text(log));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("TB ", 0) != 0) continue;
    std::istringstream s(line.substr(3));
    long cycle = 0;
    int unum = 0, type = 0;
    char branch = 0;
    double power, angle, x, y, vx, vy, body, bx, by, bvx, bvy, confidence;
    s >> cycle >> unum >> branch >> type >> power >> angle >> x >> y >> vx >> vy >> body >> bx >>
        by >> bvx >> bvy >> confidence;
    if (!s || cycle <= 0 || branch != 'I') continue;
    View v;
    v.self = p.keepers + unum - 1;
    v.now = cycle;
    v.pos = {x, y};
    v.vel = {vx, vy};
    v.body_deg = body;
    v.ball.pos = {bx, by};
    v.ball.vel = {bvx, bvy};
    v.ball.time = cycle;
    const Command c = skills.intercept(v, memory[unum]);
    ++a.decisions;
    // The framework's SoccerCommand types: 1 dash, 2 turn.
    if (type == 1 && c.kind == Command::Kind::dash) {
      ++a.same_kind;
      ++a.dashes;
      a.dashes_close += std::abs(c.power - power) < 1.0;
    } else if (type == 2 && c.kind == Command::Kind::turn) {
      ++a.same_kind;
      ++a.turns;
      a.turns_close += std::abs(c.moment - angle) < 1.0;
    }
  }
  return a;
}

TEST(KeepawayDecisions, TakersInterceptAsTheFrameworksDo) {
  const Agreement a = replay_taker_intercepts(fs::path(TESTBED_SOURCE_DIR) /
                                              "tests/data/keepaway-rcss-decisions/takers.tb.xz");
  ASSERT_GT(a.decisions, 4000);
  // On the whole 150-episode run the replay gives the framework's command in 99.79 % of
  // 36 290 intercepts, dash powers within 1 in 99.96 % and turn moments within 1 degree
  // in 99.88 % (this slice: 99.77, 99.97 and 99.92 %); what is left is not yet traced.
  // The bounds leave the slice's sampling room. The rules before issue 36 (the search
  // cut at the region's edge + 5 m, 30 cycles where nothing is reachable) fail them: on
  // this slice they give the same kind in 99.5 % and turns within 1 degree in 93 %.
  EXPECT_GT(static_cast<double>(a.same_kind) / a.decisions, 0.99);
  EXPECT_GT(static_cast<double>(a.dashes_close) / a.dashes, 0.995);
  EXPECT_GT(static_cast<double>(a.turns_close) / a.turns, 0.99);
}

}  // namespace
}  // namespace testbed::keepaway
