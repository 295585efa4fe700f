// Planar poses and the small amount of 2-D/3-D arithmetic the simulator shares between its
// world model, planner and renderer. Kept free of Simbody and FCL so every file can include it.
#pragma once

#include <cmath>

namespace arplan::sim {

// The simulator's Simbody file is compiled as C++17 (Simbody 3.7's headers are ambiguous under
// C++20's rewritten comparisons), so this header avoids <numbers>.
inline constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0, y = 0;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// A pose on the floor: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0, y = 0, theta = 0;
};

inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

inline bool finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

inline double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// `world` expressed in the frame of `frame` (x forward, y left).
inline Vec2 to_local(const Pose2& frame, Vec2 world) {
  const double dx = world.x - frame.x, dy = world.y - frame.y;
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  return {c * dx + s * dy, -s * dx + c * dy};
}

inline Vec2 to_world(const Pose2& frame, Vec2 local) {
  const double c = std::cos(frame.theta), s = std::sin(frame.theta);
  return {frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y};
}

}  // namespace arplan::sim
