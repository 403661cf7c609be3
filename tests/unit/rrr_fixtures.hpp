// Shared fixtures for the 3-RRR tests: random valid designs, random assembled poses and an
// independent brute-force forward kinematics (a dense φ scan).
#pragma once

#include "fivebar/rrr/kinematics.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace fivebar::rrr::testing {

// The default design with every point moved by up to 5 cm (base) / 3 cm (platform) and the
// legs in [0.09, 0.19] × [0.07, 0.17] m; deterministic for a seed; passes checkDesign.
inline Design randomDesign(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Design d;
    for (int i = 0; i < 3; ++i) {
      d.base[i] += 0.05 * Vec2(u(rng), u(rng));
      d.platform[i] += 0.03 * Vec2(u(rng), u(rng));
      d.l1[i] = 0.14 + 0.05 * u(rng);
      d.l2[i] = 0.12 + 0.05 * u(rng);
    }
    if (checkDesign(d).ok) return d;
  }
}

// A random assembled pose: IK of a random platform pose near the centre, a random branch.
inline Pose randomPose(const Design& d, std::mt19937& rng, Working* w = nullptr) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const InverseSolutions ik = solveInverse(d, Vec3(0.1 * u(rng), 0.1 * u(rng), 0.6 * u(rng)));
    if (ik.count == 0) continue;
    const int k = static_cast<int>(rng() % static_cast<unsigned>(ik.count));
    if (w) *w = ik.working[k];
    return ik.pose[k];
  }
}

// Brute-force FK: for φ on a grid of n points, p ∈ circle(K1, l2_1) ∩ circle(K2, l2_2) on
// both roots, and the signed distance g = |p + R c3 − B3| − l2_3. Each sign change along a
// root (or across the junction where the two roots meet) is bisected to a solution (φ, p).
inline std::vector<Vec3> bruteForward(const Design& d, const Vec3& q, int n) {
  std::vector<Vec3> out;
  Vec2 b[3];
  for (int i = 0; i < 3; ++i) b[i] = d.base[i] + d.l1[i] * Vec2(std::cos(q(i)), std::sin(q(i)));
  struct S {
    bool ok = false;
    double g[2] = {0, 0};
    Vec2 p[2];
  };
  auto eval = [&](double phi) {
    S s;
    const Mat2 R = rotation(phi);
    const Vec2 k0 = b[0] - R * d.platform[0], k1 = b[1] - R * d.platform[1];
    const Vec2 dv = k1 - k0;
    const double D = dv.norm(), r0 = d.l2[0], r1 = d.l2[1];
    if (D == 0.0) return s;
    const double a = (r0 * r0 - r1 * r1 + D * D) / (2 * D), h2 = r0 * r0 - a * a;
    if (!(h2 >= 0)) return s;
    s.ok = true;
    const Vec2 e = dv / D, nn(-e.y(), e.x());
    const double h = std::sqrt(h2);
    for (int t = 0; t < 2; ++t) {
      s.p[t] = k0 + a * e + (t ? -h : h) * nn;
      s.g[t] = (s.p[t] + R * d.platform[2] - b[2]).norm() - d.l2[2];
    }
    return s;
  };
  auto bisect = [&](double lo, double hi, int t) {
    S slo = eval(lo);
    for (int it = 0; it < 80; ++it) {
      const double m = 0.5 * (lo + hi);
      const S sm = eval(m);
      if (!sm.ok) { hi = m; continue; }
      if ((sm.g[t] > 0) == (slo.g[t] > 0)) { lo = m; slo = sm; } else { hi = m; }
    }
    return Vec3(slo.p[t].x(), slo.p[t].y(), wrapPi(lo));
  };
  std::vector<S> ss(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) ss[static_cast<size_t>(j)] = eval(kTwoPi * j / n);
  for (int j = 0; j < n; ++j) {
    const S& a = ss[static_cast<size_t>(j)];
    const S& c = ss[static_cast<size_t>((j + 1) % n)];
    const double p0 = kTwoPi * j / n, p1 = p0 + kTwoPi / n;
    if (a.ok && c.ok) {
      for (int t = 0; t < 2; ++t)
        if ((a.g[t] > 0) != (c.g[t] > 0)) out.push_back(bisect(p0, p1, t));
    } else if (a.ok != c.ok) {  // the two roots meet at the end of the interval
      double in = a.ok ? p0 : p1, outside = a.ok ? p1 : p0;
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (in + outside);
        if (eval(m).ok) in = m; else outside = m;
      }
      const S& s = a.ok ? a : c;
      const S e = eval(in);
      const double ps = a.ok ? p0 : p1;
      for (int t = 0; t < 2; ++t)
        if ((s.g[t] > 0) != (e.g[t] > 0)) {
          double lo = ps, hi = in;
          S slo = s;
          for (int it = 0; it < 80; ++it) {
            const double m = 0.5 * (lo + hi);
            const S sm = eval(m);
            if ((sm.g[t] > 0) == (slo.g[t] > 0)) { lo = m; slo = sm; } else { hi = m; }
          }
          out.push_back(Vec3(slo.p[t].x(), slo.p[t].y(), wrapPi(lo)));
        }
    }
  }
  return out;
}

// |Δp| + r |Δφ| with Δφ wrapped.
inline double poseGap(const Vec3& a, const Vec3& b, double r) {
  return (a.head<2>() - b.head<2>()).norm() + r * std::fabs(wrapPi(a.z() - b.z()));
}

}  // namespace fivebar::rrr::testing
