#include "sims/keepaway/rcss_log.hpp"

#include <lzma.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "sims/keepaway/rcss_cursor.hpp"

namespace testbed::keepaway::rcss {

namespace fs = std::filesystem;

namespace {

// rcssserver writes its logs as ASCII text: any other byte is damage (a binary file, a
// flipped bit), reported where it is rather than read as part of a number or name. Checked
// as the text grows, so a binary xz stream fails at its first chunk, not after gigabytes.
class AsciiCheck {
 public:
  explicit AsciiCheck(const fs::path& path) : path_(path) {}
  void check(const std::string& text, std::size_t from) {
    for (std::size_t i = from; i < text.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c == '\n') {
        ++line_;
        line_start_ = i + 1;
      } else if ((c < 0x20 && c != '\t' && c != '\r') || c > 0x7e) {
        char what[96];
        std::snprintf(what, sizeof what, "byte 0x%02x in column %zu: not ASCII text", c,
                      i - line_start_ + 1);
        fail(path_, line_, what);
      }
    }
  }

 private:
  const fs::path& path_;
  long line_ = 1;
  std::size_t line_start_ = 0;
};

std::string decompress_xz(const std::string& packed, const fs::path& path,
                          std::uint64_t max_bytes) {
  lzma_stream z = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&z, UINT64_MAX, LZMA_CONCATENATED) != LZMA_OK)
    fail(path, 0, "cannot start the xz decoder");
  std::string out;
  char buf[1 << 16];
  z.next_in = reinterpret_cast<const std::uint8_t*>(packed.data());
  z.avail_in = packed.size();
  lzma_ret r = LZMA_OK;
  AsciiCheck ascii(path);
  while (r == LZMA_OK) {
    z.next_out = reinterpret_cast<std::uint8_t*>(buf);
    z.avail_out = sizeof buf;
    r = lzma_code(&z, LZMA_FINISH);
    const std::size_t before = out.size();
    out.append(buf, sizeof buf - z.avail_out);
    try {
      ascii.check(out, before);
    } catch (...) {
      lzma_end(&z);
      throw;
    }
    if (out.size() > max_bytes) {
      lzma_end(&z);
      fail(path, 0, "more than " + std::to_string(max_bytes) + " bytes once decompressed");
    }
  }
  lzma_end(&z);
  if (r != LZMA_STREAM_END)
    fail(path, 0, "not a complete xz stream (lzma error " + std::to_string(r) + ")");
  return out;
}

// One player of a show with every field checked, in rcssserver 19's v5 order: ((SIDE UNUM)
// TYPE STATE X Y VX VY BODY NECK [POINT_DIST POINT_DIR] (v h|l WIDTH) (s STAMINA EFFORT
// RECOVERY CAPACITY) [(f SIDE UNUM)] (c KICK DASH TURN CATCH MOVE TURN_NECK CHANGE_VIEW SAY
// TACKLE POINTTO ATTENTIONTO)). The "((" is read already.
LoggedPlayer parse_player(Cursor& c, char* side, long* unum, const fs::path& path, long line) {
  const auto read_side = [&] {
    c.skip_spaces();
    if (c.done() || (*c.pos() != 'l' && *c.pos() != 'r'))
      fail(path, line, "expected a side 'l' or 'r'");
    const char s = *c.pos();
    c.set(c.pos() + 1);
    return s;
  };
  *side = read_side();
  *unum = c.integer();
  c.expect(")");
  LoggedPlayer p;
  c.integer();      // player type
  c.skip_spaces();  // the state flags: "0x..." in hexadecimal, or "0"
  p.state = static_cast<unsigned>(c.at("0x") ? c.integer(16) : c.integer(10));
  p.x = c.quantity();
  p.y = c.quantity();
  p.vx = c.quantity();
  p.vy = c.quantity();
  p.body_deg = c.quantity();
  p.neck_deg = c.quantity();
  c.skip_spaces();
  if (!c.at("(")) {  // pointing: distance and direction
    c.number();
    c.number();
  }
  c.expect("(v");
  c.skip_spaces();
  if (!c.at("h") && !c.at("l")) fail(path, line, "expected view quality 'h' or 'l'");
  p.view_high = c.at("h");
  c.set(c.pos() + 1);
  p.view_width_deg = c.number();
  c.expect(")");
  c.expect("(s");
  for (int i = 0; i < 4; ++i) c.number();
  c.expect(")");
  c.skip_spaces();
  if (c.at("(f")) {
    c.expect("(f");
    read_side();
    c.integer();
    c.expect(")");
  }
  c.expect("(c");
  long counts[11];
  for (long& n : counts) n = c.integer();
  c.expect(")");
  c.expect(")");
  p.kicks = counts[0];
  p.dashes = counts[1];
  p.turns = counts[2];
  p.turn_necks = counts[5];
  return p;
}

Show parse_show(Cursor& c, int keepers, int takers, const fs::path& path, long line) {
  Show s;
  s.time = c.integer();
  c.expect("((b)");
  s.ball = {c.quantity(), c.quantity(), c.quantity(), c.quantity()};
  c.expect(")");
  s.players.assign(static_cast<std::size_t>(keepers + takers), LoggedPlayer{});
  std::vector<char> seen(s.players.size(), 0);
  for (;;) {
    c.skip_spaces();
    if (c.at(")")) break;
    c.expect("((");
    char side = 0;
    long unum = 0;
    const LoggedPlayer p = parse_player(c, &side, &unum, path, line);
    const int index = player_index(side, unum, keepers, takers);
    if (index < 0) continue;  // a player of the log's 22 that the task does not have
    if (seen[static_cast<std::size_t>(index)])
      fail(path, line, std::string("player (") + side + " " + std::to_string(unum) + ") twice");
    s.players[static_cast<std::size_t>(index)] = p;
    seen[static_cast<std::size_t>(index)] = 1;
  }
  c.expect(")");
  c.skip_spaces();
  if (!c.done()) fail(path, line, "text after the show's closing ')'");
  if (std::find(seen.begin(), seen.end(), 0) != seen.end())
    fail(path, line,
         "a show without every one of the " + std::to_string(keepers) + " keepers and " +
             std::to_string(takers) + " takers");
  return s;
}

BodyCommand parse_body_command(const std::string& name, Cursor& c) {
  BodyCommand b;
  if (name == "dash") {
    b.kind = BodyCommand::Kind::dash;
    b.a = c.number();
    c.skip_spaces();
    if (!c.at(")")) b.b = c.number();
  } else if (name == "turn") {
    b.kind = BodyCommand::Kind::turn;
    b.a = c.number();
  } else if (name == "kick") {
    b.kind = BodyCommand::Kind::kick;
    b.a = c.number();
    b.b = c.number();
  }
  return b;
}

}  // namespace

int player_index(char side, long unum, int keepers, int takers) {
  if (side == 'l' && unum >= 1 && unum <= keepers) return static_cast<int>(unum - 1);
  if (side == 'r' && unum >= 1 && unum <= takers) return keepers + static_cast<int>(unum - 1);
  return -1;
}

std::string read_log_text(const fs::path& path, std::uint64_t max_bytes) {
  std::string text = read_file(path, max_bytes);  // regular files only, at most max_bytes
  if (path.extension() == ".xz") return decompress_xz(text, path, max_bytes);
  AsciiCheck(path).check(text, 0);
  return text;
}

const Show* GameLog::at(long t) const {
  auto it = std::lower_bound(shows.begin(), shows.end(), t,
                             [](const Show& s, long time) { return s.time < time; });
  return it != shows.end() && it->time == t ? &*it : nullptr;
}

GameLog read_rcg(const fs::path& path, int keepers, int takers) {
  const std::string text = read_log_text(path);
  GameLog log;
  log.keepers = keepers;
  log.takers = takers;
  bool header = false;
  std::string pending_error;  // a malformed show, an error unless no show follows it
  for_each_line(text, [&](long number, const char* b, const char* e) {
    if (!header) {
      if (e - b < 4 || std::memcmp(b, "ULG5", 4) != 0)
        fail(path, number, "not a version 5 game log (its first line must be 'ULG5')");
      header = true;
      return;
    }
    Cursor c(b, e, path, number);
    if (!c.at("(show ")) return;  // server_param, player_type, playmode, team, msg lines
    if (!pending_error.empty()) throw FileError(pending_error);
    c.set(b + 6);
    Show s;
    try {
      s = parse_show(c, keepers, takers, path, number);
    } catch (const FileError& err) {
      // A server stopped mid-write leaves its last show cut short: tolerated only there.
      pending_error = err.what();
      return;
    }
    // The server's own output (SerializerMonitorStdv3: 1e-4 m, 1e-3 degrees, at most 6
    // significant digits) never has more than 4 digits after the point.
    if (c.max_quantity_digits() > 6) log.full_precision = true;
    if (!log.shows.empty() && s.time < log.shows.back().time)
      fail(path, number,
           "show time " + std::to_string(s.time) + " after " +
               std::to_string(log.shows.back().time));
    if (!log.shows.empty() && s.time == log.shows.back().time)
      log.shows.back() = std::move(s);
    else
      log.shows.push_back(std::move(s));
  });
  if (!header) fail(path, 0, "empty file");
  if (log.shows.empty()) fail(path, 0, "no (show ...) line");
  return log;
}

const std::vector<BodyCommand>* CommandLog::at(long t) const {
  const auto it = by_time.find(t);
  return it == by_time.end() ? nullptr : &it->second;
}

CommandLog read_rcl(const fs::path& path, int keepers, int takers) {
  const std::string text = read_log_text(path);
  // The server logs every client's (init ...) first: no line at all is not a command log.
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) fail(path, 0, "empty file");
  CommandLog log;
  log.keepers = keepers;
  log.takers = takers;
  const std::size_t n = static_cast<std::size_t>(keepers + takers);
  for_each_line(text, [&](long number, const char* b, const char* e) {
    if (b == e) return;
    Cursor c(b, e, path, number);
    const long time = c.integer();
    c.expect(",");
    const long sub = c.integer();
    c.skip_spaces();
    if (c.at("(")) {  // the server's own lines (referee messages)
      if (c.at("(referee drop_ball)") && sub == 0) log.drop_balls.insert(time);
      return;
    }
    if (!c.at("Recv ")) fail(path, number, "expected 'Recv TEAM_UNUM: (...)' or '(referee ...)'");
    c.expect("Recv");
    c.skip_spaces();
    const char* name = c.pos();
    if (!c.seek(": ")) fail(path, number, "expected 'Recv TEAM_UNUM: (...)'");
    const std::string who(name, c.pos() - 2);
    const std::size_t us = who.rfind('_');
    if (us == std::string::npos) fail(path, number, "expected TEAM_UNUM, got '" + who + "'");
    const std::string team = who.substr(0, us);
    char* stop = nullptr;
    const long unum = std::strtol(who.c_str() + us + 1, &stop, 10);
    const int index = player_index(team == "keepers"  ? 'l'
                                   : team == "takers" ? 'r'
                                                      : '?',
                                   unum, keepers, takers);
    if (index < 0 || sub != 0) return;  // another team, or before play started
    std::vector<BodyCommand>& cycle = log.by_time[time];
    if (cycle.empty()) cycle.assign(n, BodyCommand{});
    BodyCommand& slot = cycle[static_cast<std::size_t>(index)];
    // Top-level commands "(name args...)", skipping quoted say messages.
    while (c.seek("(")) {
      const char* start = c.pos();
      const char* q = start;
      while (q < e && *q != ' ' && *q != ')') ++q;
      const std::string cmd(start, q);
      c.set(q);
      if (slot.kind == BodyCommand::Kind::none && (cmd == "dash" || cmd == "turn" || cmd == "kick"))
        slot = parse_body_command(cmd, c);
      // Skip to this command's closing parenthesis.
      bool quoted = false;
      const char* r = c.pos();
      while (r < e && (quoted || *r != ')')) {
        if (*r == '"') quoted = !quoted;
        ++r;
      }
      c.set(r < e ? r + 1 : e);
    }
  });
  return log;
}

EpisodeLog read_kwy(const fs::path& path) {
  const std::string text = read_log_text(path);
  EpisodeLog log;
  for_each_line(text, [&](long number, const char* b, const char* e) {
    const std::string line(b, e);
    if (line.empty()) return;
    if (line[0] == '#') {
      int v = 0;
      double l = 0, w = 0;
      if (std::sscanf(line.c_str(), "# Keepers: %d", &v) == 1) log.keepers = v;
      if (std::sscanf(line.c_str(), "# Takers: %d", &v) == 1) log.takers = v;
      if (std::sscanf(line.c_str(), "# Region: %lf x %lf", &l, &w) == 2) {
        log.length = l;
        log.width = w;
      }
      return;
    }
    std::istringstream in(line);
    EpisodeRecord r;
    std::string cause;
    std::string rest;
    if (!(in >> r.index >> r.start >> r.end >> r.duration >> cause) || (in >> rest) ||
        cause.size() != 1 || (cause[0] != 'o' && cause[0] != 't') ||
        r.end - r.start != r.duration || r.duration <= 0)
      fail(path, number,
           "expected 'EPISODE START END DURATION o|t' with END - START = DURATION > 0");
    if (!log.episodes.empty() && r.start < log.episodes.back().end)
      fail(path, number, "episode starts before the previous one ended");
    r.cause = cause[0];
    log.episodes.push_back(r);
  });
  if (log.keepers < 1 || log.takers < 1 || log.keepers + log.takers > 22)
    fail(path, 0, "no '# Keepers: K' and '# Takers: T' header lines");
  if (log.length <= 0 || log.width <= 0) fail(path, 0, "no '# Region: L x W' header line");
  if (log.episodes.empty()) fail(path, 0, "no episode lines");
  return log;
}

fs::path find_log(const fs::path& folder, const std::string& stem, bool required) {
  for (const char* ext : {"", ".xz"}) {
    const fs::path p = folder / (stem + ext);
    std::error_code ec;
    if (fs::exists(p, ec)) return p;
  }
  if (required) fail(folder / stem, 0, "missing (looked for " + stem + " and " + stem + ".xz)");
  return {};
}

ReferenceRun read_reference_run(const fs::path& folder, bool need_commands) {
  ReferenceRun run;
  run.folder = folder;
  run.episodes = read_kwy(find_log(folder, "ka.kwy", true));
  const int k = run.episodes.keepers, t = run.episodes.takers;
  run.game = read_rcg(find_log(folder, "ka.rcg", true), k, t);
  const fs::path rcl = find_log(folder, "ka.rcl", need_commands);
  if (!rcl.empty()) {
    run.commands = read_rcl(rcl, k, t);
    run.has_commands = true;
  }
  return run;
}

}  // namespace testbed::keepaway::rcss
