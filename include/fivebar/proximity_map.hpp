// The proximity map: the distance to the nearest singularity (the meter's measure, the min of
// the scale-free proximities of kinetostatics.hpp) sampled on a grid of cell centres,
//   parallel   |sin ∠(P − B1, P − B2)|        = |det A| / (|a1| |a2|)
//   serial i   |sin ∠(Bi − Ai, P − Bi)|        = |Bii| / (2 li l_distal)
// in the task plane (x, y) for the working modes (w1, w2) — through the inverse kinematics of
// eq. (10) in closed form, B_i = Ai + a e + σ h e⊥ with σ = −wi — and in the joint plane
// (θ1, θ2) for one assembly mode, through the forward kinematics. One cell costs a few square
// roots: no allocation once the grid has its size, no iteration.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/types.hpp"

#include <vector>

namespace fivebar {

struct ProximityGrid {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // world box (m or rad) covered by the cells
  int nx = 0, ny = 0;
  std::vector<float> value;  // row-major, row j from lo.y; in [0, 1], or < 0 where unreachable
  float at(int i, int j) const { return value[static_cast<std::size_t>(j) * nx + i]; }
};
constexpr float kUnreachable = -1.0f;

// Task plane over [lo, hi] with nx × ny cells, for the working modes (w1, w2) (Zero counts as +).
void computeTaskProximity(const Design& d, Sign w1, Sign w2, const Vec2& lo, const Vec2& hi, int nx, int ny,
                          ProximityGrid& out);
// Joint plane over [0, 2π)² with n × n cells, for the assembly mode (Zero counts as +).
void computeJointProximity(const Design& d, Sign assembly, int n, ProximityGrid& out);

// The proximity of one configuration (P, B1, B2) as above.
double configurationProximity(const Design& d, const Vec2& p, const Vec2& b1, const Vec2& b2);

}  // namespace fivebar
