#pragma once
// Which recorded frame each output frame shows. Output frame k is at video time k / fps,
// which is simulated time k * speed / fps, which is recorded frame
// floor(k * speed * rate / fps); the last recorded frame is always shown. With the
// default fps (rate * speed, at most kMaxDefaultFps) every recorded frame is shown once.
#include <cstddef>
#include <vector>

namespace testbed::render {

inline constexpr double kMaxDefaultFps = 60.0;

double default_fps(double recorded_rate, double speed);
// How many frames sample_frames returns, computed without building them (as a double, so
// that an absurd fps or speed shows as a huge count rather than overflowing).
double output_frame_count(std::size_t recorded, double recorded_rate, double fps, double speed);
std::vector<std::size_t> sample_frames(std::size_t recorded, double recorded_rate, double fps,
                                       double speed);

}  // namespace testbed::render
