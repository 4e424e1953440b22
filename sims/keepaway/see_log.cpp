#include "sims/keepaway/see_log.hpp"

#include <cstring>
#include <string>

#include "sims/keepaway/rcss_cursor.hpp"
#include "sims/keepaway/rcss_log.hpp"

namespace testbed::keepaway::rcss {

namespace fs = std::filesystem;

namespace {

int team_index(const std::string& name, const fs::path& path, long line) {
  if (name == "keepers") return 0;
  if (name == "takers") return 1;
  fail(path, line, "team '" + name + "': expected \"keepers\" or \"takers\"");
}

// One object "((NAME) NUMBERS... [FLAGS])", the "((" read already; false when it is
// neither the ball nor a player.
bool parse_object(Cursor& c, LoggedSeenObject& o, const fs::path& path, long line) {
  const char* p = c.pos();
  const char* close = c.find(')');
  if (close == nullptr) fail(path, line, "an object's name without its ')'");
  const std::string name(p, close);
  c.set(close + 1);
  o = LoggedSeenObject{};
  bool keep = true;
  if (name == "b" || name == "B") {
    o.ball = true;
    o.close = name == "B";
  } else if (name == "P") {
    o.close = true;
  } else if (!name.empty() && name[0] == 'p') {
    // p ["TEAM" [UNUM [goalie]]]
    const std::size_t q1 = name.find('"');
    if (q1 != std::string::npos) {
      const std::size_t q2 = name.find('"', q1 + 1);
      if (q2 == std::string::npos) fail(path, line, "a team name without its closing quote");
      o.team = team_index(name.substr(q1 + 1, q2 - q1 - 1), path, line);
      const std::string rest = name.substr(q2 + 1);
      if (rest.find_first_not_of(' ') != std::string::npos) o.unum = std::atoi(rest.c_str());
    }
  } else {
    keep = false;  // a flag, goal or line
  }
  // The numbers: [DIST] DIR [DIST_CHNG DIR_CHNG [BODY HEAD [POINT]]], then flag letters.
  double v[8];
  int n = 0;
  for (;;) {
    c.skip_spaces();
    if (c.at(")")) break;
    if (c.done()) fail(path, line, "an object without its closing ')'");
    const char ch = *c.pos();
    if (ch == 't' || ch == 'k') {  // tackling, kicking
      c.set(c.pos() + 1);
      continue;
    }
    const double x = c.number();
    if (n < 8) v[n] = x;
    ++n;
  }
  c.expect(")");
  if (!keep) return false;
  if (n < 1) fail(path, line, "an object without its direction");
  o.has_dist = n >= 2;
  o.dist = o.has_dist ? v[0] : 0.0;
  o.dir_deg = o.has_dist ? v[1] : v[0];
  return true;
}

LoggedSee parse_see(Cursor& c, const fs::path& path, long line) {
  LoggedSee s;
  c.skip_spaces();
  const char* p = c.pos();
  const char* space = c.find(' ');
  if (space == nullptr) fail(path, line, "expected the receiver's team");
  s.keeper = team_index(std::string(p, space), path, line) == 0;
  c.set(space);
  s.unum = static_cast<int>(c.integer());
  c.expect("(see");
  s.time = c.integer();
  for (;;) {
    c.skip_spaces();
    if (c.at(")")) break;
    c.expect("((");
    LoggedSeenObject o;
    if (parse_object(c, o, path, line)) s.objects.push_back(o);
  }
  return s;
}

}  // namespace

std::vector<LoggedSee> read_see_log(const fs::path& path) {
  const std::string text = read_log_text(path);
  std::vector<LoggedSee> out;
  for_each_line(text, [&](long number, const char* b, const char* e) {
    if (e - b < 4 || std::memcmp(b, "SEE ", 4) != 0) return;
    Cursor c(b + 4, e, path, number);
    out.push_back(parse_see(c, path, number));
  });
  return out;
}

}  // namespace testbed::keepaway::rcss
