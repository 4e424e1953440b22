#include "render/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::render {

double default_fps(double recorded_rate, double speed) {
  return std::min(recorded_rate * speed, kMaxDefaultFps);
}

double output_frame_count(std::size_t recorded, double recorded_rate, double fps, double speed) {
  if (recorded == 0) return 0.0;
  const double step = speed * recorded_rate / fps;
  // Frames k with floor(k step + slack) < recorded - 1, plus the last recorded frame.
  return std::ceil((static_cast<double>(recorded - 1) - 1e-9) / step) + 1.0;
}

std::vector<std::size_t> sample_frames(std::size_t recorded, double recorded_rate, double fps,
                                       double speed) {
  std::vector<std::size_t> out;
  if (recorded == 0) return out;
  // Recorded frames advanced per output frame; the small slack keeps k * step from
  // landing just under an integer through rounding (1 frame per frame stays exact).
  const double step = speed * recorded_rate / fps;
  const double last = static_cast<double>(recorded - 1);
  for (std::size_t k = 0;; ++k) {
    // Compared as doubles: a huge step must end the loop, not overflow the cast.
    const double at = std::floor(static_cast<double>(k) * step + 1e-9);
    if (!(at < last)) break;
    out.push_back(static_cast<std::size_t>(at));
  }
  out.push_back(recorded - 1);
  return out;
}

}  // namespace testbed::render
