#pragma once
// The see messages a diagnostic build of the keepaway framework's player received
// (scripts/rcss-patches/keepaway-see-log.patch): one "SEE TEAM UNUM (see TIME ...)" line per
// message in the player's output, plain or xz. Only the ball and the players are read; the
// flags, goals and lines, which the framework localises itself by, are skipped (our players
// know their own place at a see: perception.hpp). A malformed SEE line throws FileError
// naming the file and line; other lines are the player's own output and are skipped.
#include <filesystem>
#include <vector>

namespace testbed::keepaway::rcss {

struct LoggedSeenObject {
  bool ball = false;   // else a player
  bool close = false;  // "(B)" / "(P)": outside the cone, within visible_distance
  int team = -1;       // 0 keepers, 1 takers, -1 not given (a far player)
  int unum = 0;        // 0 not given
  bool has_dist = false;
  double dist = 0;     // m, as sent (0.1 m steps)
  double dir_deg = 0;  // from the head, whole degrees
};

struct LoggedSee {
  bool keeper = true;  // the receiver's team
  int unum = 0;        // the receiver's number
  long time = 0;       // the cycle the message shows
  std::vector<LoggedSeenObject> objects;
};

// Every SEE line of `path`, in file order.
std::vector<LoggedSee> read_see_log(const std::filesystem::path& path);

}  // namespace testbed::keepaway::rcss
