#include "trajectory/keepaway.hpp"

#include <cmath>

#include "core/error.hpp"
#include "trajectory/fields.hpp"

namespace testbed::keepaway {

namespace {
using T = KeepawayTrajectory;

// Regions of 5 to 100 m; body radii positive and small against the smallest region.
const trajectory::Field<T> kFields[] = {
    {"length", &T::length, 5, 100},
    {"width", &T::width, 5, 100},
    {"keepers", &T::keepers, 2, 11},
    {"takers", &T::takers, 1, 11},
    {"player_radius", &T::player_radius, 1e-3, 2.5},
    {"ball_radius", &T::ball_radius, 1e-3, 2.5},
    {"profile", &T::profile},
    {"policy", &T::policy},
    {"end_cause", &T::end_cause},
    {"duration_s", &T::duration_s, 0.0, 1e9},
};

// A finite number of at most 1 km: the recorded pitch is at most 100 m, and the painter maps
// metres to pixels in int (a coordinate of 1e300 would overflow it).
double number(const Json& v, std::string_view source, const std::string& what) {
  return json_number(v, source, what, -1000.0, 1000.0);
}

int integer(const Json& v, std::string_view source, const std::string& what, long lo, long hi) {
  return static_cast<int>(json_integer(v, source, what, lo, hi));
}
}  // namespace

Json to_json(const KeepawayTrajectory& t) {
  Json frames = Json::array();
  for (const KeepawayFrame& f : t.frames) {
    Json players = Json::array();
    for (const PlayerPose& p : f.players) {
      if (t.restricted())
        players.push_back({p.x, p.y, p.angle, p.neck});
      else
        players.push_back({p.x, p.y, p.angle});
    }
    frames.push_back({{"cycle", f.cycle},
                      {"ball", {f.ball_x, f.ball_y}},
                      {"players", players},
                      {"holder", f.holder},
                      {"counter", f.counter},
                      {"kickers", f.kickers},
                      {"pass", {f.pass_from, f.pass_to}}});
  }
  Json doc = trajectory::file_header("keepaway");
  doc.update(trajectory::fields_json(t, kFields));
  if (t.restricted()) {
    doc["view_cone_deg"] = t.view_cone_deg;
    doc["visible_distance"] = t.visible_distance;
  }
  doc["frames"] = std::move(frames);
  return doc;
}

KeepawayTrajectory keepaway_trajectory_from_json(const Json& doc, std::string_view source) {
  trajectory::check_file_header(doc, "keepaway", source);
  KeepawayTrajectory t;
  trajectory::read_fields(doc, source, kFields, t);
  // Restricted vision: the cone, the close range and every pose's neck, or none of them.
  if (doc.contains("view_cone_deg") || doc.contains("visible_distance")) {
    t.view_cone_deg = trajectory::finite_field(doc, "view_cone_deg", source, 1.0, 359.999);
    t.visible_distance = trajectory::finite_field(doc, "visible_distance", source, 0.0, 100.0);
  }
  const std::size_t pose_size = t.restricted() ? 4 : 3;
  const char* pose_form = t.restricted() ? "each player must be [x, y, angle, neck] (the file "
                                           "has a view cone)"
                                         : "each player must be [x, y, angle]";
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
      if (!p.is_array() || p.size() != pose_size) json_error(source, where + pose_form);
      fr.players.push_back({number(p[0], source, where + "player x"),
                            number(p[1], source, where + "player y"),
                            number(p[2], source, where + "player angle"),
                            pose_size == 4 ? number(p[3], source, where + "player neck") : 0.0});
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

}  // namespace testbed::keepaway
