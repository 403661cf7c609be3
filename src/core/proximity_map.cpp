// Proximity maps of the task and joint planes; the formulas are in proximity_map.hpp.
#include "fivebar/proximity_map.hpp"

#include "fivebar/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar {

namespace {
double sineOf(const Vec2& a, const Vec2& b, double la, double lb) {
  return std::min(1.0, std::fabs(cross(a, b)) / (la * lb));
}
// B on circle(A, l) ∩ circle(P, ld) with elbow sign w (cross(B − A, P − B) has sign w);
// false when P is out of the leg's reach.
bool elbow(const Vec2& a, double l, const Vec2& p, double ld, Sign w, Vec2& b) {
  const Vec2 r = p - a;
  const double D = r.norm();
  if (!(D > 0.0) || D > l + ld || D < std::fabs(l - ld)) return false;
  const Vec2 e = r / D;
  const double x = (l * l - ld * ld + D * D) / (2.0 * D);
  const double h = std::sqrt(std::max(0.0, l * l - x * x));
  const double sigma = w == Sign::Minus ? 1.0 : -1.0;  // cross(B − A, P − B) = −σ h D
  b = a + x * e + (sigma * h) * perp(e);
  return true;
}
void sizeGrid(ProximityGrid& g, const Vec2& lo, const Vec2& hi, int nx, int ny) {
  g.lo = lo;
  g.hi = hi;
  g.nx = std::max(nx, 0);
  g.ny = std::max(ny, 0);
  g.value.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), kUnreachable);
}
}  // namespace

double configurationProximity(const Design& d, const Vec2& p, const Vec2& b1, const Vec2& b2) {
  const Vec2 a1(0.0, 0.0), a2(d.l5, 0.0);
  const double par = sineOf(p - b1, p - b2, d.l2, d.l3);
  const double s1 = sineOf(b1 - a1, p - b1, d.l1, d.l2);
  const double s2 = sineOf(b2 - a2, p - b2, d.l4, d.l3);
  return std::min({par, s1, s2});
}

void computeTaskProximity(const Design& d, Sign w1, Sign w2, const Vec2& lo, const Vec2& hi, int nx, int ny,
                          ProximityGrid& out) {
  sizeGrid(out, lo, hi, nx, ny);
  if (out.nx == 0 || out.ny == 0) return;
  const Vec2 a1(0.0, 0.0), a2(d.l5, 0.0);
  const double cw = (hi.x() - lo.x()) / out.nx, ch = (hi.y() - lo.y()) / out.ny;
  for (int j = 0; j < out.ny; ++j)
    for (int i = 0; i < out.nx; ++i) {
      const Vec2 p(lo.x() + (i + 0.5) * cw, lo.y() + (j + 0.5) * ch);
      Vec2 b1, b2;
      if (!elbow(a1, d.l1, p, d.l2, w1, b1) || !elbow(a2, d.l4, p, d.l3, w2, b2)) continue;
      out.value[static_cast<std::size_t>(j) * out.nx + i] = static_cast<float>(configurationProximity(d, p, b1, b2));
    }
}

void computeJointProximity(const Design& d, Sign assembly, int n, ProximityGrid& out) {
  sizeGrid(out, Vec2(0.0, 0.0), Vec2(kTwoPi, kTwoPi), n, n);
  if (out.nx == 0) return;
  const double c = kTwoPi / out.nx;
  const double far = d.l2 + d.l3, near = std::fabs(d.l2 - d.l3);
  const double sigma = assembly == Sign::Minus ? -1.0 : 1.0;  // cross(B2 − B1, P − B1) = σ h D
  for (int j = 0; j < out.ny; ++j) {
    const Vec2 b2 = jointB2(d, (j + 0.5) * c);
    for (int i = 0; i < out.nx; ++i) {
      const Vec2 b1 = jointB1(d, (i + 0.5) * c);
      const Vec2 r = b2 - b1;
      const double D = r.norm();
      if (!(D > 0.0) || D > far || D < near) continue;
      const Vec2 e = r / D;
      const double x = (d.l2 * d.l2 - d.l3 * d.l3 + D * D) / (2.0 * D);
      const double h = std::sqrt(std::max(0.0, d.l2 * d.l2 - x * x));
      const Vec2 p = b1 + x * e + (sigma * h) * perp(e);
      out.value[static_cast<std::size_t>(j) * out.nx + i] = static_cast<float>(configurationProximity(d, p, b1, b2));
    }
  }
}

}  // namespace fivebar
