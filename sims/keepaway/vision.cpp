#include "sims/keepaway/vision.hpp"

#include <cmath>

namespace testbed::keepaway {

double VisionParams::cone_deg() const {
  switch (width) {
    case ViewWidth::narrow:
      return visible_angle * 0.5;
    case ViewWidth::wide:
      return visible_angle * 2.0;
    default:
      return visible_angle;
  }
}

int VisionParams::see_interval_ticks() const {
  const int ticks = width == ViewWidth::narrow ? 2 : width == ViewWidth::wide ? 8 : 4;
  return quality == ViewQuality::low ? ticks / 2 : ticks;
}

Sight sight(const VisionParams& v, double dir_deg, double dist) {
  // [RS] sendHighBall / sendHighPlayer: std::fabs(ang) < visibleAngle() * 0.5, then
  // actual_dist <= VISIBLE_DISTANCE. The max observation lengths are the pitch's diagonal,
  // beyond any keepaway region.
  if (std::abs(dir_deg) < v.cone_deg() * 0.5) return Sight::full;
  return dist <= v.visible_distance ? Sight::close : Sight::unseen;
}

}  // namespace testbed::keepaway
