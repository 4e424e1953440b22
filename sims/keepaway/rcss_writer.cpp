#include "sims/keepaway/rcss_writer.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace testbed::keepaway {

namespace {

constexpr int kCounters = 4;  // per player: kicks, dashes, turns, turn_necks

// rcssserver's monitor serialiser rounds positions and velocities to 1e-4 and angles to
// 1e-3 degrees (SerializerMonitorStdv3::PREC, DPREC).
void append_show(std::string& out, long time, const Params& p, const ServerFrame& f,
                 const std::vector<long>& offsets) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "(show %ld ((b) %.4f %.4f %.4f %.4f)", time, f.ball_pos.x,
                f.ball_pos.y, f.ball_vel.x, f.ball_vel.y);
  out += buf;
  for (int i = 0; i < p.num_players(); ++i) {
    const ServerFrame::Body& b = f.players[static_cast<std::size_t>(i)];
    const bool keeper = i < p.keepers;
    const long* o = &offsets[static_cast<std::size_t>(kCounters * i)];
    // [RS] the view mode as the server logs it: quality, then Rad2IDegRound(visible angle).
    std::snprintf(buf, sizeof buf,
                  " ((%c %d) 0 0x%x %.4f %.4f %.4f %.4f %.3f %.6g (v %c %d) (s 8000 1 1 130600) "
                  "(c %ld %ld %ld 0 0 %ld 0 0 0 0 0))",
                  keeper ? 'l' : 'r', keeper ? i + 1 : i - p.keepers + 1, b.flags, b.pos.x, b.pos.y,
                  b.vel.x, b.vel.y, b.body_deg, b.neck_deg,
                  p.vision.quality == ViewQuality::high ? 'h' : 'l',
                  static_cast<int>(std::lround(p.vision.cone_deg())), o[0] + b.kicks,
                  o[1] + b.dashes, o[2] + b.turns, o[3] + b.turn_necks);
    out += buf;
  }
  out += ")\n";
}

}  // namespace

void write_rcssserver_logs(const std::filesystem::path& dir, const Params& p,
                           const std::vector<ServerEpisode>& episodes) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir.string() + ": cannot create the folder (" + ec.message() + ")");
  std::string rcg = "ULG5\n(playmode 0 play_on)\n(team 0 keepers takers 0 0)\n";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "# Keepers: %d\n# Takers:  %d\n# Region:  %g x %g\n#\n"
                "# Description of Fields:\n# 1) Episode number\n# 2) Start time in simulator "
                "steps (100ms)\n# 3) End time in simulator steps (100ms)\n# 4) Duration in "
                "simulator steps (100ms)\n# 5) (o)ut of bounds/(t)aken away\n#\n",
                p.keepers, p.takers, p.length, p.width);
  std::string kwy = buf;
  std::vector<long> offsets(static_cast<std::size_t>(kCounters * p.num_players()), 0);
  long time = 0;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const std::vector<ServerFrame>& frames = episodes[e].frames;
    if (frames.size() < 2)
      throw std::logic_error("an rcssserver log needs episodes of at least one cycle");
    const long d = static_cast<long>(frames.size()) - 1;
    for (long c = 0; c < d; ++c) {
      if (c == 0 && e > 0) {
        // The show of the cycle the last episode ended in is this one's reset, with that
        // cycle's state flags: the server resets the field after the move, and the flags
        // (a kick that missed, a collision) only after its show ([RS] Stadium::step).
        ServerFrame reset = frames.front();
        const ServerFrame& ended = episodes[e - 1].frames.back();
        for (std::size_t i = 0; i < reset.players.size(); ++i)
          reset.players[i].flags = ended.players[i].flags;
        append_show(rcg, time, p, reset, offsets);
        continue;
      }
      append_show(rcg, time + c, p, frames[static_cast<std::size_t>(c)], offsets);
    }
    std::snprintf(buf, sizeof buf, "%zu\t%ld\t%ld\t%ld\t%c\n", e + 1, time, time + d, d,
                  episodes[e].out ? 'o' : 't');
    kwy += buf;
    const ServerFrame& last = frames.back();
    if (e + 1 == episodes.size()) append_show(rcg, time + d, p, last, offsets);
    for (int i = 0; i < p.num_players(); ++i) {
      const ServerFrame::Body& b = last.players[static_cast<std::size_t>(i)];
      long* o = &offsets[static_cast<std::size_t>(kCounters * i)];
      o[0] += b.kicks;
      o[1] += b.dashes;
      o[2] += b.turns;
      o[3] += b.turn_necks;
    }
    time += d;
  }
  write_file_atomic(dir / "ka.rcg", rcg);
  write_file_atomic(dir / "ka.kwy", kwy);
}

}  // namespace testbed::keepaway
