// Design validation: every length finite and in range, and an assemblable robot.
// Assemblable iff the annuli a1 ≤ |P−A1| ≤ b1 and a2 ≤ |P−A2| ≤ b2 (centres l5 apart)
// intersect, i.e. some r1 ∈ [a1,b1], r2 ∈ [a2,b2] satisfy |r1−r2| ≤ l5 ≤ r1+r2, which
// holds iff b1+b2 ≥ l5, a1−b2 ≤ l5 and a2−b1 ≤ l5.
#include "fivebar/design.hpp"

#include <cmath>
#include <cstdio>

namespace fivebar {

namespace {
std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

DesignCheck checkDesign(const Design& d) {
  const double len[5] = {d.l1, d.l2, d.l3, d.l4, d.l5};
  for (int i = 0; i < 5; ++i) {
    const std::string name = "l" + std::to_string(i + 1);
    if (!std::isfinite(len[i])) return {false, name + " is not a finite number"};
    if (len[i] <= 0.0) return {false, name + fmt(" = %g m: a length must be positive", len[i])};
    if (len[i] < kMinLength)
      return {false, name + fmt(" = %g m is shorter than the minimum %g m", len[i], kMinLength)};
    if (len[i] > kMaxLength)
      return {false, name + fmt(" = %g m is longer than the maximum %g m", len[i], kMaxLength)};
  }
  const double a1 = std::fabs(d.l1 - d.l2), b1 = d.l1 + d.l2;
  const double a2 = std::fabs(d.l4 - d.l3), b2 = d.l4 + d.l3;
  if (b1 + b2 < d.l5)
    return {false, fmt("cannot assemble: the legs reach at most l1+l2+l3+l4 = %.4g m, "
                       "less than the base l5 = %.4g m",
                       b1 + b2, d.l5)};
  if (a1 - b2 > d.l5)
    return {false, fmt("cannot assemble: leg 1 never comes closer to A1 than |l1−l2| = %.4g m, "
                       "but leg 2 reaches at most l5+l3+l4 = %.4g m from A1",
                       a1, d.l5 + b2)};
  if (a2 - b1 > d.l5)
    return {false, fmt("cannot assemble: leg 2 never comes closer to A2 than |l4−l3| = %.4g m, "
                       "but leg 1 reaches at most l5+l1+l2 = %.4g m from A2",
                       a2, d.l5 + b1)};
  return {};
}

bool operator==(const Design& a, const Design& b) {
  return a.l1 == b.l1 && a.l2 == b.l2 && a.l3 == b.l3 && a.l4 == b.l4 && a.l5 == b.l5;
}

}  // namespace fivebar
