// Classification and Jacobians, eqs. (2), (3), (7), (12); formulas in kinetostatics.hpp.
#include "fivebar/kinetostatics.hpp"

#include <cmath>

namespace fivebar {

const char* singularityName(SingularityKind k) {
  switch (k) {
    case SingularityKind::Regular: return "regular";
    case SingularityKind::Serial: return "serial";
    case SingularityKind::Parallel: return "parallel";
    case SingularityKind::Both: return "both";
  }
  return "?";
}

namespace {
// |num| / den clamped to [0, 1]; 0 when anything is not finite or den vanishes.
double ratio01(double num, double den) {
  if (!std::isfinite(num) || !std::isfinite(den) || !(den > 0.0)) return 0.0;
  const double r = std::fabs(num) / den;
  return r < 1.0 ? r : 1.0;
}
}  // namespace

void computeKinetostatics(const Design& d, const Pose& pose, Kinetostatics& out,
                          const SingularityTolerances& tol) {
  out.m = computeVelocityMatrices(d, pose);
  const Mat2& A = out.m.A;
  const Mat2& B = out.m.B;
  out.parallelProximity = ratio01(out.m.detA, A.row(0).norm() * A.row(1).norm());
  out.serialProximity[0] = ratio01(B(0, 0), 2.0 * d.l1 * d.l2);
  out.serialProximity[1] = ratio01(B(1, 1), 2.0 * d.l4 * d.l3);
  out.serialProximityMin = std::fmin(out.serialProximity[0], out.serialProximity[1]);
  const bool par = out.parallelProximity <= tol.parallel;
  const bool s1 = out.serialProximity[0] <= tol.serial;
  const bool s2 = out.serialProximity[1] <= tol.serial;
  out.serialLeg = (s1 ? 1 : 0) + (s2 ? 2 : 0);
  const bool ser = s1 || s2;
  out.kind = par ? (ser ? SingularityKind::Both : SingularityKind::Parallel)
                 : (ser ? SingularityKind::Serial : SingularityKind::Regular);
  out.J.reset();
  out.Jinv.reset();
  const bool finitePose = pose.q.allFinite() && pose.p.allFinite() && pose.b1.allFinite() && pose.b2.allFinite();
  if (!finitePose) {  // e.g. only θ NaN: A is finite, B is not; nothing may be derived from it
    out.parallelProximity = out.serialProximity[0] = out.serialProximity[1] = out.serialProximityMin = 0.0;
    out.serialLeg = 3;
    out.kind = SingularityKind::Both;
    return;
  }
  if (!par) {
    // −A⁻¹B by the adjugate: A⁻¹ = adj(A)/det A.
    out.J = Mat2(-(adjugate(A) * B) / out.m.detA);
  }
  if (!ser) {
    Mat2 Binv = Mat2::Zero();
    Binv(0, 0) = 1.0 / B(0, 0);
    Binv(1, 1) = 1.0 / B(1, 1);
    out.Jinv = Mat2(-(Binv * A));
  }
}

double barAngle(const Design& d, const Vec2& q) {
  // eq. (12): atan2(l1 sθ1 − l4 sθ2, l1 cθ1 − l5 − l4 cθ2)
  return std::atan2(d.l1 * std::sin(q.x()) - d.l4 * std::sin(q.y()),
                    d.l1 * std::cos(q.x()) - d.l5 - d.l4 * std::cos(q.y()));
}

}  // namespace fivebar
