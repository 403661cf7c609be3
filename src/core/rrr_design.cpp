// Validity of a 3-RRR design (rrr/design.hpp): ranges, a real platform, and assembly somewhere.
// Assembly at orientation φ: the platform point p must lie in the three annuli
//   |l1_i − l2_i| ≤ |p − K_i| ≤ l1_i + l2_i,   K_i = A_i − R(φ) c_i.
// A non-empty intersection of closed annuli contains a point of one of its boundary circles
// that is either an intersection of two boundary circles or the point of a circle nearest
// to / farthest from another centre; those candidates (plus the centres) are tested exactly.
#include "fivebar/rrr/design.hpp"

#include "fivebar/design.hpp"
#include "fivebar/rrr/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::rrr {

bool operator==(const Design& a, const Design& b) {
  for (int i = 0; i < 3; ++i)
    if (a.base[i] != b.base[i] || a.platform[i] != b.platform[i] || a.l1[i] != b.l1[i] || a.l2[i] != b.l2[i])
      return false;
  return true;
}

namespace {

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

bool inAnnulus(const Vec2& p, const Vec2& k, double lo, double hi, double tol) {
  const double r = (p - k).norm();
  return r >= lo - tol && r <= hi + tol;
}

// Does some p lie in all three annuli at orientation phi?
bool assemblesAt(const Design& d, double phi, double tol) {
  const Mat2 R = rotation(phi);
  std::array<Vec2, 3> k;
  std::array<double, 3> lo, hi;
  for (int i = 0; i < 3; ++i) {
    k[i] = d.base[i] - R * d.platform[i];
    lo[i] = std::fabs(d.l1[i] - d.l2[i]);
    hi[i] = d.l1[i] + d.l2[i];
  }
  auto inAll = [&](const Vec2& p) {
    for (int i = 0; i < 3; ++i)
      if (!inAnnulus(p, k[i], lo[i], hi[i], tol)) return false;
    return true;
  };
  for (int i = 0; i < 3; ++i) {
    if (inAll(k[i])) return true;
    const double radii[2] = {lo[i], hi[i]};
    for (double ri : radii) {
      for (int j = 0; j < 3; ++j) {
        if (j == i) continue;
        const Vec2 dv = k[j] - k[i];
        const double D = dv.norm();
        const Vec2 u = D > 0.0 ? Vec2(dv / D) : Vec2(1.0, 0.0);
        if (inAll(k[i] + ri * u) || inAll(k[i] - ri * u)) return true;
        if (D == 0.0) continue;
        const double rjs[2] = {lo[j], hi[j]};
        for (double rj : rjs) {
          const double a = (ri * ri - rj * rj + D * D) / (2.0 * D);
          const double h2 = ri * ri - a * a;
          if (h2 < 0.0) continue;
          const double h = std::sqrt(h2);
          if (inAll(k[i] + a * u + h * perp(u)) || inAll(k[i] + a * u - h * perp(u))) return true;
        }
      }
    }
  }
  return false;
}

}  // namespace

double platformCircumradius(const Design& d) {
  const Vec2 a = d.platform[0], b = d.platform[1], c = d.platform[2];
  const double D = 2.0 * cross(b - a, c - a);
  const Vec2 g = (a + b + c) / 3.0;
  double far = 0.0;
  for (const Vec2& v : d.platform) far = std::max(far, (v - g).norm());
  if (std::fabs(D) <= 1e-12 * std::max(1e-300, (b - a).squaredNorm() + (c - a).squaredNorm())) return far;
  const Vec2 ab = b - a, ac = c - a;
  const Vec2 centre = a + Vec2(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                               ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / D;
  return (a - centre).norm();
}

DesignCheck checkDesign(const Design& d) {
  DesignCheck out;
  auto fail = [&](const std::string& m) {
    out.ok = false;
    out.message = m;
    return out;
  };
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    for (int c = 0; c < 2; ++c) {
      const double va = d.base[i](c), vc = d.platform[i](c);
      if (!std::isfinite(va) || std::fabs(va) > kMaxCoordinate)
        return fail("base point A" + n + ": coordinates must be finite and within ±10 m");
      if (!std::isfinite(vc) || std::fabs(vc) > kMaxCoordinate)
        return fail("platform point c" + n + ": coordinates must be finite and within ±10 m");
    }
    if (!std::isfinite(d.l1[i]) || d.l1[i] < kMinLength || d.l1[i] > kMaxLength)
      return fail("l1 of leg " + n + fmt(" = %g m: must be in [0.001, 10] m", d.l1[i]));
    if (!std::isfinite(d.l2[i]) || d.l2[i] < kMinLength || d.l2[i] > kMaxLength)
      return fail("l2 of leg " + n + fmt(" = %g m: must be in [0.001, 10] m", d.l2[i]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if ((d.platform[i] - d.platform[j]).norm() < kMinLength)
        return fail("platform points c" + std::to_string(i + 1) + " and c" + std::to_string(j + 1) +
                    fmt(" are %.3g m apart (< 1 mm): the platform would be a point", (d.platform[i] - d.platform[j]).norm()));
  const double tol = 1e-12 * designSize(d);
  for (int k = 0; k < kAssemblyOrientations; ++k)
    if (assemblesAt(d, kTwoPi * k / kAssemblyOrientations, tol)) return out;
  return fail("nothing assembles: at no platform orientation can the three legs reach a common "
              "platform position (|l1_i - l2_i| <= |C_i - A_i| <= l1_i + l2_i for all i)");
}

}  // namespace fivebar::rrr
