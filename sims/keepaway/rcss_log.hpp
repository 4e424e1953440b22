#pragma once
// Readers for rcssserver's logs of a keepaway run, the reference the keepaway
// cross-validation compares with: the game log (.rcg, version 5: every cycle's positions,
// velocities, body angles and command counters), the command log (.rcl: every command the
// server received) and the keepaway episode log (.kwy). Files may be plain or xz
// compressed (.xz). Units are the server's (m, m/cycle, degrees). A malformed file throws
// FileError naming the file and line.
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace testbed::keepaway::rcss {

// The text of a log file, decompressed when its name ends in .xz. At most `max_bytes`
// of text (FileError beyond), read only from a regular file.
std::string read_log_text(const std::filesystem::path& path,
                          std::uint64_t max_bytes = std::uint64_t{4} << 30);

struct LoggedBall {
  double x = 0, y = 0, vx = 0, vy = 0;
};

struct LoggedPlayer {
  double x = 0, y = 0, vx = 0, vy = 0;
  double body_deg = 0;
  double neck_deg = 0;  // relative to the body
  unsigned state = 0;   // the server's state flags
  bool view_high = true;        // view quality "(v h ...)" (else low)
  double view_width_deg = 90;   // the view cone's width, "(v h WIDTH)"
  long kicks = 0, dashes = 0, turns = 0, turn_necks = 0;  // command counters (executed)
};

// One cycle's show: the ball and the K keepers (left side, unums 1..K), then the T takers
// (right side, unums 1..T); the other 22 - K - T players of the log are ignored.
struct Show {
  long time = 0;
  LoggedBall ball;
  std::vector<LoggedPlayer> players;
};

struct GameLog {
  int keepers = 0, takers = 0;
  std::vector<Show> shows;  // ascending time; the last show of each time (the server logs
                            // time 0 repeatedly before play starts)
  // Positions, velocities and angles printed to a double's full precision (a diagnostic
  // server build, scripts/rcss-patches/rcssserver-full-precision.patch), not rounded to the
  // server's 1e-4 m and 1e-3 degrees.
  bool full_precision = false;
  // The show of cycle t, or nullptr.
  const Show* at(long t) const;
};

// The index in Show::players of the player on `side` ('l' keepers, 'r' takers) with
// number `unum`, or -1 for one outside the K keepers and T takers read.
int player_index(char side, long unum, int keepers, int takers);

// A malformed show line is an error, except the file's last one, which a server stopped
// mid-write leaves cut short: that one is dropped.
GameLog read_rcg(const std::filesystem::path& path, int keepers, int takers);

// A body command as the server received it (dash POWER [DIR], turn MOMENT, kick POWER DIR).
struct BodyCommand {
  enum class Kind { none, dash, turn, kick };
  Kind kind = Kind::none;
  double a = 0;  // dash, kick: power; turn: moment (degrees)
  double b = 0;  // kick: direction relative to the body (degrees); dash: direction
};

// The first body command each player sent in each cycle (the server executes only the
// first), keyed by cycle; players indexed as in Show.
struct CommandLog {
  int keepers = 0, takers = 0;
  std::map<long, std::vector<BodyCommand>> by_time;
  // The cycles whose show follows a drop ball ("(referee drop_ball)", [RS] BallStuckRef):
  // the referee stopped the ball and cleared the players after that cycle's move.
  std::set<long> drop_balls;
  const std::vector<BodyCommand>* at(long t) const;
};

CommandLog read_rcl(const std::filesystem::path& path, int keepers, int takers);

struct EpisodeRecord {
  long index = 0, start = 0, end = 0, duration = 0;
  char cause = '?';  // 'o' out of bounds, 't' taken
};

struct EpisodeLog {
  int keepers = 0, takers = 0;
  double length = 0, width = 0;
  std::vector<EpisodeRecord> episodes;
};

EpisodeLog read_kwy(const std::filesystem::path& path);

// A reference run folder: ka.kwy and ka.rcg (plain or .xz), ka.rcl when present.
struct ReferenceRun {
  std::filesystem::path folder;
  EpisodeLog episodes;
  GameLog game;
  bool has_commands = false;
  CommandLog commands;
};

// FOLDER/STEM or FOLDER/STEM.xz, whichever exists; when neither does, FileError if
// `required`, else an empty path.
std::filesystem::path find_log(const std::filesystem::path& folder, const std::string& stem,
                               bool required);

// `need_commands`: FileError when the folder has no .rcl.
ReferenceRun read_reference_run(const std::filesystem::path& folder, bool need_commands);

}  // namespace testbed::keepaway::rcss
