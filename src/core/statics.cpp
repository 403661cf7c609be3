// Statics from virtual work, eqs. (4), (8), (15), (16); derivation in statics.hpp.
#include "fivebar/statics.hpp"

#include "fivebar/svd2.hpp"

#include <cmath>

namespace fivebar {

namespace {
// d is "vertical" when its τ1 component is below this fraction of |d|: the slope form
// τ2 = k τ1 + c would need |k| > 1e12.
constexpr double kVerticalTol = 1e-12;
}  // namespace

static void solveStaticsUnchecked(const Kinetostatics& k, const Vec2& f, StaticsResult& out, double resistTol) {
  out = StaticsResult{};
  out.kind = k.kind;
  const Mat2& A = k.m.A;
  const Mat2& B = k.m.B;
  if (!f.allFinite() || !A.allFinite() || !B.allFinite()) {
    out.result = StaticsCase::NotResistible;
    return;
  }
  const bool parallel = k.kind == SingularityKind::Parallel || k.kind == SingularityKind::Both;
  const bool serial = k.kind == SingularityKind::Serial || k.kind == SingularityKind::Both;
  if (serial && !parallel) {
    // ker(Jᵀ): Jᵀ = −Bᵀ A⁻ᵀ, so f = Aᵀ e with e ∈ ker(Bᵀ) (B diagonal: e = unit of the zero row).
    const Vec2 e = k.serialProximity[0] <= k.serialProximity[1] ? Vec2(1, 0) : Vec2(0, 1);
    const Vec2 fz = A.transpose() * e;
    const double n = fz.norm();
    if (n > 0.0) out.zeroTorqueForceDir = fz / n;
  }
  if (!parallel) {
    out.result = StaticsCase::Unique;
    // λ = A⁻ᵀ f by the adjugate (A regular here).
    out.lambda = (adjugate(A).transpose() * f) / k.m.detA;
    out.tau = B.transpose() * out.lambda;
    return;
  }
  // A = U S Vᵀ with s1 = 0: range(Aᵀ) = span(v0), ker(Aᵀ) = span(u1).
  const Svd2 sv = computeSvd2(A);
  const Vec2 v0 = sv.V.col(0), u0 = sv.U.col(0), u1 = sv.U.col(1);
  out.rangeDir = v0;
  const double fn = f.norm();
  const double along = v0.dot(f);
  out.residual = fn > 0.0 ? std::fabs(cross(v0, f)) / fn : 0.0;
  if (out.residual > resistTol || !(sv.s[0] > 0.0)) {
    out.result = StaticsCase::NotResistible;
    return;
  }
  // Minimum-norm λ0 for the projected force: Aᵀ λ0 = along·v0 → λ0 = (along / s0) u0.
  const Vec2 lambda0 = (along / sv.s[0]) * u0;
  const Vec2 t0 = B.transpose() * lambda0;
  const Vec2 dt = B.transpose() * u1;
  const double dn = dt.norm();
  const double scale = B.norm();
  if (!(dn > kVerticalTol * scale)) {  // Bᵀ k = 0 ("both" with aligned kernels): unique τ
    out.result = StaticsCase::Unique;
    out.lambda = lambda0;
    out.tau = t0;
    return;
  }
  out.result = StaticsCase::Line;
  out.lineDir = dt / dn;
  if (out.lineDir.x() < 0.0) out.lineDir = -out.lineDir;  // canonical: τ1 increasing
  out.tau = t0 - out.lineDir.dot(t0) * out.lineDir;      // nearest the origin
  out.lambda = lambda0;
  if (std::fabs(out.lineDir.x()) > kVerticalTol) {
    out.hasSlope = true;
    out.slope = out.lineDir.y() / out.lineDir.x();
    out.intercept = out.tau.y() - out.slope * out.tau.x();
  }
}

namespace {
bool finiteResult(const StaticsResult& r) {
  return r.tau.allFinite() && r.lineDir.allFinite() && std::isfinite(r.slope) && std::isfinite(r.intercept) &&
         r.lambda.allFinite() && std::isfinite(r.residual) && r.rangeDir.allFinite() &&
         r.zeroTorqueForceDir.allFinite();
}
}  // namespace

// A force so large that its torques overflow a double (finite f near 1e308 over a tiny det A)
// cannot be balanced by any representable torque: NotResistible with zeros, never inf/NaN
// (found by fuzz_kinematics).
void solveStatics(const Kinetostatics& k, const Vec2& f, StaticsResult& out, double resistTol) {
  solveStaticsUnchecked(k, f, out, resistTol);
  if (!finiteResult(out)) {
    const SingularityKind kind = out.kind;
    out = StaticsResult{};
    out.kind = kind;
    out.result = StaticsCase::NotResistible;
  }
}

}  // namespace fivebar
