// Forward and inverse position kinematics of the five-bar (eq. 10) by circle
// intersection, with the branch labels defined in kinematics.hpp.
//
// Circle–circle: centres c0, c1 at distance D, radii r0, r1. Along u = (c1−c0)/D,
//   a = (r0² − r1² + D²) / (2D),  h² = r0² − a²,  X± = c0 + a·u ± h·perp(u),
// and cross(c1−c0, X±−c0) = ±h·D, so X+ lies left of c0→c1.
#include "fivebar/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar {

char signChar(Sign s) { return s == Sign::Plus ? '+' : (s == Sign::Minus ? '-' : '0'); }
const char* signSymbol(Sign s) { return s == Sign::Plus ? "+" : (s == Sign::Minus ? "−" : "0"); }

bool parseSign(const char* t, Sign& out) {
  if (!t) return false;
  const std::string s(t);
  if (s == "+") { out = Sign::Plus; return true; }
  if (s == "-" || s == "\xE2\x88\x92") { out = Sign::Minus; return true; }  // '-' or U+2212
  return false;
}

bool operator==(const Branch& a, const Branch& b) {
  return a.assembly == b.assembly && a.working1 == b.working1 && a.working2 == b.working2;
}

Vec2 jointB1(const Design& d, double t1) { return d.l1 * unit(t1); }
Vec2 jointB2(const Design& d, double t2) { return Vec2(d.l5, 0.0) + d.l4 * unit(t2); }

namespace {

struct Intersection {
  int count = 0;  // 0, 1 (tangent) or 2
  Vec2 left, right;
  Reach why = Reach::Ok;
  double value = 0.0, limit = 0.0;
};

Intersection intersectCircles(const Vec2& c0, double r0, const Vec2& c1, double r1) {
  Intersection out;
  const Vec2 d = c1 - c0;
  const double D = d.norm();
  const double far = r0 + r1, near = std::fabs(r0 - r1);
  const double tol = kBoundaryTol * far;
  out.value = D;
  if (D > far + tol) { out.why = Reach::TooFar; out.limit = far; return out; }
  if (D <= tol && near <= tol) {
    // Concentric circles of equal radius: every point is a solution, none is "the" one.
    out.why = Reach::Indeterminate;
    out.limit = near;
    return out;
  }
  if (D < near - tol || D == 0.0) { out.why = Reach::TooClose; out.limit = near; return out; }
  const Vec2 u = d / D;
  const double a = (r0 * r0 - r1 * r1 + D * D) / (2.0 * D);
  const double h2 = r0 * r0 - a * a;
  const Vec2 m = c0 + a * u;
  if (h2 <= (tol * r0)) {  // tangent within rounding: one merged solution
    // On circle 0 exactly: inside a tiny inner circle (|r0 − r1| ≪ r0) a is very sensitive to
    // D (da/dD ≈ (r1² − r0²)/2D²), so |a| may exceed r0 by far more than tol (found by fuzzing:
    // 2.9e-7 m for D within 1.6e-12 m of the boundary). Clamped, both residuals stay ≤ tol.
    out.count = 1;
    out.left = out.right = c0 + std::max(-r0, std::min(r0, a)) * u;
    return out;
  }
  const double h = std::sqrt(h2);
  out.count = 2;
  out.left = m + h * perp(u);
  out.right = m - h * perp(u);
  return out;
}

Sign signWithTol(double c, double scale) {
  if (c > kLabelTol * scale) return Sign::Plus;
  if (c < -kLabelTol * scale) return Sign::Minus;
  return Sign::Zero;
}


double angleOf(const Vec2& v) { return wrapTwoPi(std::atan2(v.y(), v.x())); }

}  // namespace

ForwardSolutions solveForward(const Design& d, const Vec2& q) {
  ForwardSolutions out;
  if (!q.allFinite()) { out.reach.why = Reach::NotFinite; return out; }
  const Vec2 b1 = jointB1(d, q.x()), b2 = jointB2(d, q.y());
  const Intersection in = intersectCircles(b1, d.l2, b2, d.l3);
  out.reach = {in.why, 0, in.value, in.limit};
  out.count = in.count;
  if (in.count == 0) return out;
  const Vec2 ps[2] = {in.left, in.right};
  for (int k = 0; k < in.count; ++k) {
    out.pose[k] = Pose{q, ps[k], b1, b2};
    out.assembly[k] = in.count == 1 ? Sign::Zero : (k == 0 ? Sign::Plus : Sign::Minus);
  }
  return out;
}

InverseSolutions solveInverse(const Design& d, const Vec2& p) {
  InverseSolutions out;
  if (!p.allFinite()) { out.reach.why = Reach::NotFinite; return out; }
  const Vec2 a1(0.0, 0.0), a2(d.l5, 0.0);
  // Leg i: Bi on circle(Ai, li) ∩ circle(P, l_distal). cross(Bi−Ai, P−Bi) = cross(Bi−Ai, P−Ai),
  // positive when Bi lies right of Ai→P: the "right" intersection has working mode "+".
  const Intersection leg1 = intersectCircles(a1, d.l1, p, d.l2);
  if (leg1.count == 0) { out.reach = {leg1.why, 1, leg1.value, leg1.limit}; return out; }
  const Intersection leg2 = intersectCircles(a2, d.l4, p, d.l3);
  if (leg2.count == 0) { out.reach = {leg2.why, 2, leg2.value, leg2.limit}; return out; }
  const Vec2 b1s[2] = {leg1.right, leg1.left}, b2s[2] = {leg2.right, leg2.left};
  for (int i = 0; i < leg1.count; ++i) {
    for (int j = 0; j < leg2.count; ++j) {
      const int k = out.count++;
      out.pose[k] = Pose{Vec2(angleOf(b1s[i] - a1), angleOf(b2s[j] - a2)), p, b1s[i], b2s[j]};
      out.working1[k] = leg1.count == 1 ? Sign::Zero : (i == 0 ? Sign::Plus : Sign::Minus);
      out.working2[k] = leg2.count == 1 ? Sign::Zero : (j == 0 ? Sign::Plus : Sign::Minus);
    }
  }
  return out;
}

Branch branchOf(const Design& d, const Pose& s) {
  const Vec2 a1(0.0, 0.0), a2(d.l5, 0.0);
  Branch b;
  b.assembly = signWithTol(cross(s.b2 - s.b1, s.p - s.b1), (d.l2 + d.l3) * (d.l2 + d.l3));
  b.working1 = signWithTol(cross(s.b1 - a1, s.p - s.b1), d.l1 * d.l2);
  b.working2 = signWithTol(cross(s.b2 - a2, s.p - s.b2), d.l4 * d.l3);
  return b;
}

double closureError(const Design& d, const Pose& s) {
  const double e1 = std::fabs((s.p - s.b1).norm() - d.l2);
  const double e2 = std::fabs((s.p - s.b2).norm() - d.l3);
  return e1 > e2 ? e1 : e2;
}

double wrapTwoPi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r = 0.0;
  return r;
}

double unwrapNear(double a, double near) {
  return a + kTwoPi * std::round((near - a) / kTwoPi);
}

std::string describe(const ReachInfo& r, bool forward) {
  char buf[200];
  if (r.why == Reach::Ok) return "reachable";
  if (r.why == Reach::NotFinite) return "unreachable: an input is not a finite number";
  if (r.why == Reach::Indeterminate) {
    if (forward) return "indeterminate: B1 = B2 and l2 = l3, so P may be anywhere on the circle of "
                        "radius l2 around B1";
    std::snprintf(buf, sizeof buf,
                  "indeterminate: P coincides with A%d and the bars of leg %d are equal, so leg %d "
                  "is folded onto A%d and θ%d can take any value",
                  r.leg, r.leg, r.leg, r.leg, r.leg);
    return buf;
  }
  const bool far = r.why == Reach::TooFar;
  const char* lim = forward ? (far ? "l2 + l3" : "|l2 − l3|")
                  : r.leg == 1 ? (far ? "l1 + l2" : "|l1 − l2|") : (far ? "l4 + l3" : "|l4 − l3|");
  char what[16];
  if (forward) std::snprintf(what, sizeof what, "|B1B2|");
  else std::snprintf(what, sizeof what, "|P − A%d|", r.leg);
  char v4[32], l4[32];
  std::snprintf(v4, sizeof v4, "%.4f", r.value);
  std::snprintf(l4, sizeof l4, "%.4f", r.limit);
  if (std::string(v4) != l4) {
    std::snprintf(buf, sizeof buf, "unreachable: %s = %s m %s %s = %s m", what, v4, far ? ">" : "<", lim, l4);
  } else {
    // At the edge: four decimals would print two equal numbers, so give the excess itself.
    std::snprintf(buf, sizeof buf, "unreachable: %s %s %s = %s m by %.2g m", what,
                  far ? "exceeds" : "is below", lim, l4, std::fabs(r.value - r.limit));
  }
  return buf;
}

}  // namespace fivebar
