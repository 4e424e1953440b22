#pragma once
// Colours of the scenes, in one place, so tests can ask which colour a thing is drawn in.
#include <cstdint>

namespace testbed::render {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

namespace palette {
inline constexpr Color kBackground{24, 27, 32};
inline constexpr Color kField{46, 112, 58};
inline constexpr Color kFieldLine{235, 240, 235};
inline constexpr Color kKeeper{40, 120, 230};
inline constexpr Color kTaker{225, 52, 48};
inline constexpr Color kBall{255, 214, 40};
inline constexpr Color kHolderRing{255, 255, 255};
inline constexpr Color kBodyTick{14, 20, 30};
inline constexpr Color kPass{255, 255, 255, 150};
// View cones (restricted vision): a veil of the team's colour, the close range's outline.
inline constexpr Color kKeeperCone{110, 170, 255, 46};
inline constexpr Color kTakerCone{255, 120, 110, 46};
inline constexpr Color kCloseRange{235, 240, 235, 70};
inline constexpr Color kText{236, 238, 240};
inline constexpr Color kTextDim{150, 156, 164};
inline constexpr Color kLink1{80, 160, 240};
inline constexpr Color kLink2{240, 150, 60};
inline constexpr Color kJoint{236, 238, 240};
inline constexpr Color kGoalLine{120, 220, 120};
inline constexpr Color kTorquePositive{255, 214, 40};
inline constexpr Color kTorqueNegative{200, 110, 255};
}  // namespace palette

}  // namespace testbed::render
