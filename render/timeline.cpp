#include "render/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace testbed::render {

double default_fps(double recorded_rate, double speed) {
  return std::min(recorded_rate * speed, kMaxDefaultFps);
}

std::vector<std::size_t> sample_frames(std::size_t recorded, double recorded_rate, double fps,
                                       double speed) {
  std::vector<std::size_t> out;
  if (recorded == 0) return out;
  // Recorded frames advanced per output frame; the small slack keeps k * step from
  // landing just under an integer through rounding (1 frame per frame stays exact).
  const double step = speed * recorded_rate / fps;
  for (std::size_t k = 0;; ++k) {
    const double at = static_cast<double>(k) * step;
    const auto index = static_cast<std::size_t>(std::floor(at + 1e-9));
    if (index >= recorded - 1) break;
    out.push_back(index);
  }
  out.push_back(recorded - 1);
  return out;
}

}  // namespace testbed::render
