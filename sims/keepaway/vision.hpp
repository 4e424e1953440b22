#pragma once
// The server's vision model: which objects a see reports, in how much detail, and how
// often sees come ([RS] player.cpp Player::change_view, visualsenderplayer.cpp
// VisualSenderPlayerV1::sendHigh*/sendLow*), for protocol-12 players without synch_see.
//  - The view cone is `visible_angle` wide at normal width, half that at narrow, twice at
//    wide, centred on the head (body + neck). An object is in it when its unrounded
//    direction from the head is strictly inside half the cone.
//  - Outside the cone, an object within `visible_distance` is still sensed, under its
//    "close" name: its distance and direction only (no velocity, team, number or body).
//  - At high quality a see gives distances; at low quality directions alone.
//  - Sees come every 4 visual ticks (150 ms) at normal width, 2 at narrow, 8 at wide;
//    low quality halves the interval.
// The benchmark's players see 360 degrees (the framework's visible_angle 360); the server's
// own default, 90, is the restricted vision of seed 000's "limited field of view".
#include "core/named_enum.hpp"
#include "sims/keepaway/vec2.hpp"

namespace testbed::keepaway {

enum class ViewWidth { narrow, normal, wide };
enum class ViewQuality { high, low };
inline constexpr NamedEnum<ViewWidth, 3> kViewWidths({"narrow", "normal", "wide"});
inline constexpr NamedEnum<ViewQuality, 2> kViewQualities({"high", "low"});

struct VisionParams {
  double visible_angle = 360.0;  // degrees, server::visible_angle (normal width)
  double visible_distance = 3.0;  // m, server::visible_distance
  ViewWidth width = ViewWidth::normal;
  ViewQuality quality = ViewQuality::high;

  // The cone's full width at this view width (Player::change_view).
  double cone_deg() const;
  // Visual ticks (37.5 ms each, sent on the 10 ms timer) between two sees.
  int see_interval_ticks() const;
  // Whether some directions are outside the cone: only then do the players' necks matter.
  bool restricted() const { return cone_deg() < 360.0; }
};

// What a see reports of one object.
enum class Sight {
  unseen,  // outside the cone and beyond visible_distance
  close,   // outside the cone, within visible_distance: distance and direction only
  full,    // in the cone: everything the quality allows
};

// An object's direction (degrees, in [-180, 180]) from a head facing `head` (a unit
// vector), the object at `rel` from the player: unrounded; sees report it to the degree.
inline double direction_from_head(Vec2 head, Vec2 rel) {
  return std::atan2(head.cross(rel), head.dot(rel)) * kRadToDeg;
}

// `dir_deg`: the object's direction from the head, unrounded, in (-180, 180];
// `dist`: its true distance.
Sight sight(const VisionParams& v, double dir_deg, double dist);

}  // namespace testbed::keepaway
