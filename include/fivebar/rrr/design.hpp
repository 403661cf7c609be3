// The geometric design of the planar 3-RRR parallel robot (issue 15).
// Leg i (i = 1, 2, 3): actuated revolute joint at the base point A_i (angle θ_i of bar A_iB_i,
// length l1_i), bar B_iC_i of length l2_i, passive revolute joint C_i on the platform,
//   C_i = p + R(φ) c_i,   pose x = (p_x, p_y, φ),   c_i fixed in the platform frame.
// Default: a symmetric robot, equilateral base (circumradius 0.2 m) and platform (0.05 m, its
// vertices pointing the same way as the base's at φ = 0), equal legs l1 = 0.14 m, l2 = 0.12 m.
// At φ = 0 its workspace holds serial curves (the annuli of the legs) and parallel curves
// (the three distal bars concurrent) of every working mode.
#pragma once

#include "fivebar/types.hpp"

#include <array>
#include <cmath>
#include <string>

namespace fivebar::rrr {

using Vec3 = Eigen::Vector3d;  // (x, y, φ) in m, m, rad, or (θ1, θ2, θ3) in rad
using Mat3 = Eigen::Matrix3d;

constexpr double kDefaultBaseRadius = 0.2;       // m, circumradius of A1 A2 A3
constexpr double kDefaultPlatformRadius = 0.05;  // m, circumradius of c1 c2 c3
constexpr double kDefaultL1 = 0.14;              // m
constexpr double kDefaultL2 = 0.12;              // m
constexpr double kFirstVertexAngle = 7.0 * kPi / 6.0;  // A1 at 210°, A2 at 330°, A3 at 90°

// Vertex i of an equilateral triangle of circumradius r centred at the origin.
inline Vec2 equilateralVertex(double r, int i) {
  const double a = kFirstVertexAngle + i * (2.0 * kPi / 3.0);
  return Vec2(r * std::cos(a), r * std::sin(a));
}
inline std::array<Vec2, 3> equilateral(double r) {
  return {equilateralVertex(r, 0), equilateralVertex(r, 1), equilateralVertex(r, 2)};
}

struct Design {
  std::array<Vec2, 3> base = equilateral(kDefaultBaseRadius);          // A_i, base frame, m
  std::array<Vec2, 3> platform = equilateral(kDefaultPlatformRadius);  // c_i, platform frame, m
  std::array<double, 3> l1{kDefaultL1, kDefaultL1, kDefaultL1};       // |A_iB_i|, m
  std::array<double, 3> l2{kDefaultL2, kDefaultL2, kDefaultL2};       // |B_iC_i|, m
};
bool operator==(const Design& a, const Design& b);  // exact
inline bool operator!=(const Design& a, const Design& b) { return !(a == b); }

// Coordinates of A_i and c_i must lie in [−kMaxCoordinate, kMaxCoordinate] m; lengths in
// [kMinLength, kMaxLength] (design.hpp's, 1 mm … 10 m); two platform points closer than
// kMinLength make the platform a bar (its orientation undefined by the legs).
constexpr double kMaxCoordinate = 10.0;  // m
// The assembly search tries the orientations φ_k = 2πk / kAssemblyOrientations.
constexpr int kAssemblyOrientations = 1440;

struct DesignCheck {
  bool ok = true;
  std::string message;  // why not, naming the value(s); empty when ok
};
// Valid iff every number is finite and in range, the platform points are distinct and the
// robot assembles somewhere: for some φ the three annuli of the platform point p,
//   |l1_i − l2_i| ≤ |p + R(φ)c_i − A_i| ≤ l1_i + l2_i,
// have a common point (tested exactly at kAssemblyOrientations orientations).
DesignCheck checkDesign(const Design& d);

// The platform's circumradius (radius of the circle through c1, c2, c3; for collinear points
// the largest |c_i − centroid|): the default characteristic length L, m.
double platformCircumradius(const Design& d);

}  // namespace fivebar::rrr
