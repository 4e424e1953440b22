#include "trajectory/keepaway.hpp"

#include <cmath>

#include "core/error.hpp"
#include "trajectory/file.hpp"

namespace testbed::keepaway {

namespace {
// A finite number of at most 1 km: the recorded pitch is at most 100 m, and the painter maps
// metres to pixels in int (a coordinate of 1e300 would overflow it).
double number(const Json& v, std::string_view source, const std::string& what) {
  return json_number(v, source, what, -1000.0, 1000.0);
}

// Body radii: positive, and small against the 5 m smallest region.
double radius(const Json& doc, const char* key, std::string_view source) {
  return json_number(json_field(doc, key, source), source, std::string("key '") + key + "'", 1e-3,
                     2.5);
}

int integer(const Json& v, std::string_view source, const std::string& what, long lo, long hi) {
  return static_cast<int>(json_integer(v, source, what, lo, hi));
}
}  // namespace

Json to_json(const KeepawayTrajectory& t) {
  Json frames = Json::array();
  for (const KeepawayFrame& f : t.frames) {
    Json players = Json::array();
    for (const PlayerPose& p : f.players) players.push_back({p.x, p.y, p.angle});
    frames.push_back({{"cycle", f.cycle},
                      {"ball", {f.ball_x, f.ball_y}},
                      {"players", players},
                      {"holder", f.holder},
                      {"counter", f.counter},
                      {"kickers", f.kickers},
                      {"pass", {f.pass_from, f.pass_to}}});
  }
  Json doc = trajectory::file_header("keepaway");
  doc.update(Json{{"length", t.length},
                  {"width", t.width},
                  {"keepers", t.keepers},
                  {"takers", t.takers},
                  {"player_radius", t.player_radius},
                  {"ball_radius", t.ball_radius},
                  {"profile", t.profile},
                  {"policy", t.policy},
                  {"end_cause", t.end_cause},
                  {"duration_s", t.duration_s},
                  {"frames", std::move(frames)}});
  return doc;
}

KeepawayTrajectory keepaway_trajectory_from_json(const Json& doc, std::string_view source) {
  trajectory::check_file_header(doc, "keepaway", source);
  KeepawayTrajectory t;
  t.length = number(json_field(doc, "length", source), source, "key 'length'");
  t.width = number(json_field(doc, "width", source), source, "key 'width'");
  if (t.length < 5 || t.length > 100 || t.width < 5 || t.width > 100)
    json_error(source, "region sizes must be 5 to 100 m");
  t.keepers = integer(json_field(doc, "keepers", source), source, "key 'keepers'", 2, 11);
  t.takers = integer(json_field(doc, "takers", source), source, "key 'takers'", 1, 11);
  t.player_radius = radius(doc, "player_radius", source);
  t.ball_radius = radius(doc, "ball_radius", source);
  for (auto [key, dest] : {std::pair{"profile", &t.profile}, std::pair{"policy", &t.policy},
                           std::pair{"end_cause", &t.end_cause}}) {
    const Json& v = json_field(doc, key, source);
    if (!v.is_string()) json_error(source, std::string("key '") + key + "' must be a string");
    *dest = v.get<std::string>();
  }
  t.duration_s =
      json_number(json_field(doc, "duration_s", source), source, "key 'duration_s'", 0.0, 1e9);
  const Json& frames = json_field(doc, "frames", source);
  if (!frames.is_array() || frames.empty())
    json_error(source, "key 'frames' must be a non-empty array");
  const int n = t.keepers + t.takers;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Json& f = frames[i];
    const std::string where = "frame " + std::to_string(i) + ": ";
    if (!f.is_object()) json_error(source, where + "must be an object");
    KeepawayFrame fr;
    fr.cycle =
        integer(json_field(f, "cycle", source, where), source, where + "'cycle'", 0, 1000000000);
    if (!t.frames.empty() && fr.cycle != t.frames.back().cycle + 1)
      json_error(source, where + "cycles must count up by 1");
    const Json& ball = json_field(f, "ball", source, where);
    if (!ball.is_array() || ball.size() != 2) json_error(source, where + "'ball' must be [x, y]");
    fr.ball_x = number(ball[0], source, where + "'ball' x");
    fr.ball_y = number(ball[1], source, where + "'ball' y");
    const Json& players = json_field(f, "players", source, where);
    if (!players.is_array() || players.size() != static_cast<std::size_t>(n)) {
      json_error(source,
                 where + "'players' must hold keepers + takers = " + std::to_string(n) + " poses");
    }
    for (const Json& p : players) {
      if (!p.is_array() || p.size() != 3)
        json_error(source, where + "each player must be [x, y, angle]");
      fr.players.push_back({number(p[0], source, where + "player x"),
                            number(p[1], source, where + "player y"),
                            number(p[2], source, where + "player angle")});
    }
    fr.holder = integer(json_field(f, "holder", source, where), source, where + "'holder'", -1,
                        t.keepers - 1);
    fr.counter =
        integer(json_field(f, "counter", source, where), source, where + "'counter'", 0, 1000);
    const Json& kickers = json_field(f, "kickers", source, where);
    if (!kickers.is_array()) json_error(source, where + "'kickers' must be an array");
    for (const Json& k : kickers)
      fr.kickers.push_back(integer(k, source, where + "kicker", 0, n - 1));
    const Json& pass = json_field(f, "pass", source, where);
    if (!pass.is_array() || pass.size() != 2)
      json_error(source, where + "'pass' must be [from, to]");
    fr.pass_from = integer(pass[0], source, where + "pass from", -1, t.keepers - 1);
    fr.pass_to = integer(pass[1], source, where + "pass to", -1, t.keepers - 1);
    t.frames.push_back(std::move(fr));
  }
  return t;
}

void save_trajectory(const std::filesystem::path& path, const KeepawayTrajectory& t) {
  write_json_file(path, to_json(t));
}

KeepawayTrajectory load_keepaway_trajectory(const std::filesystem::path& path) {
  return keepaway_trajectory_from_json(read_json_file(path), path.string());
}

}  // namespace testbed::keepaway
