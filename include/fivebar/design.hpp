// The geometric design of the five-bar (5R) robot, paper Fig. 1:
//   A1 = (0, 0), A2 = (l5, 0); legs A1–B1–P (bars l1, l2) and A2–B2–P (bars l4, l3).
#pragma once

#include <string>

namespace fivebar {

// Link lengths in m. Defaults are the paper's (Section IV).
struct Design {
  double l1 = 0.2;   // A1B1, actuated at A1 (angle θ1)
  double l2 = 0.2;   // B1P
  double l3 = 0.2;   // B2P
  double l4 = 0.2;   // A2B2, actuated at A2 (angle θ2)
  double l5 = 0.48;  // A1A2, the fixed base along +X
};

// Lengths outside [kMinLength, kMaxLength] are rejected: below it the geometry is
// numerically meaningless at lab scale, above it nothing on screen makes sense.
constexpr double kMinLength = 1e-3;  // m
constexpr double kMaxLength = 10.0;  // m

struct DesignCheck {
  bool ok = true;
  std::string message;  // why not, in plain words naming the length(s); empty when ok
};

// Valid iff every length is finite and in range and the robot can be assembled
// somewhere: the annuli |l1−l2| ≤ |P−A1| ≤ l1+l2 and |l4−l3| ≤ |P−A2| ≤ l4+l3
// intersect.
DesignCheck checkDesign(const Design& d);

bool operator==(const Design& a, const Design& b);
inline bool operator!=(const Design& a, const Design& b) { return !(a == b); }

}  // namespace fivebar
