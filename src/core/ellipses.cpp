// The four ellipses of Section II from one 2×2 SVD, eqs. (3)-(8); see ellipses.hpp.
#include "fivebar/ellipses.hpp"

namespace fivebar {

namespace {
// Ellipse with semi-axes len[k] along dir[k]; inf[k] marks an unbounded one.
Ellipse makeEllipse(const Vec2& d0, double len0, bool inf0, const Vec2& d1, double len1, bool inf1) {
  SemiAxis a{inf0 ? 0.0 : len0, d0, inf0};
  SemiAxis b{inf1 ? 0.0 : len1, d1, inf1};
  const bool aFirst = inf0 || (!inf1 && len0 >= len1);
  return aFirst ? Ellipse{a, b} : Ellipse{b, a};
}
}  // namespace

void computeEllipses(const Kinetostatics& k, Ellipses& out) {
  out = Ellipses{};
  const bool haveJ = k.J.has_value(), haveJinv = k.Jinv.has_value();
  if (!haveJ && !haveJinv) return;
  // Form the one whose inverted matrix (A for J, B for J_inv) is farther from singular.
  const bool useJ = haveJ && (!haveJinv || k.parallelProximity >= k.serialProximityMin);
  // sJ[i]: singular values of J along (U col i, V col i); zeroJ/infJ: exact 0 / +∞.
  Vec2 sJ;
  bool zeroJ[2] = {false, false}, infJ[2] = {false, false};
  Mat2 U, V;
  if (useJ) {
    const Svd2 sv = computeSvd2(*k.J);
    U = sv.U;
    V = sv.V;
    sJ = sv.s;
    zeroJ[1] = !haveJinv;  // serial singularity: rank 1 exactly
    if (zeroJ[1]) sJ[1] = 0.0;
    // J = U S Vᵀ: the zero value is the last one, as in the paper's (5).
  } else {
    // J_inv = W Σ Zᵀ with σ0 ≥ σ1, so J = Z Σ⁻¹ Wᵀ: J's values in decreasing order are
    // 1/σ1 (along W col 1, Z col 1) then 1/σ0 (along W col 0, Z col 0).
    const Svd2 sv = computeSvd2(*k.Jinv);
    // J_inv's input side Z = sv.V lives in the x-plane (U of J), its output side W = sv.U
    // in the joint plane (V of J).
    U.col(0) = sv.V.col(1);
    U.col(1) = sv.V.col(0);
    V.col(0) = sv.U.col(1);
    V.col(1) = sv.U.col(0);
    const bool rank1 = !haveJ;  // parallel singularity: σ1 = 0 exactly
    infJ[0] = rank1;
    sJ[0] = rank1 ? 0.0 : 1.0 / sv.s[1];
    sJ[1] = sv.s[0] > 0.0 ? 1.0 / sv.s[0] : 0.0;
    if (!(sv.s[0] > 0.0)) infJ[1] = true;  // J_inv = 0: cannot happen for a valid pose
  }
  out.defined = true;
  out.svdJ.U = U;
  out.svdJ.V = V;
  out.svdJ.s = Vec2(infJ[0] ? 0.0 : sJ[0], infJ[1] ? 0.0 : sJ[1]);
  out.jUnbounded = (infJ[0] ? 1 : 0) + (infJ[1] ? 1 : 0);
  // Reciprocal lengths: 1/0 is unbounded, 1/∞ is 0.
  double rJ[2];
  bool infR[2];
  for (int i = 0; i < 2; ++i) {
    infR[i] = zeroJ[i] || (!infJ[i] && !(sJ[i] > 0.0));
    rJ[i] = infJ[i] ? 0.0 : (infR[i] ? 0.0 : 1.0 / sJ[i]);
  }
  const Vec2 u0 = U.col(0), u1 = U.col(1), v0 = V.col(0), v1 = V.col(1);
  out.xdot = makeEllipse(u0, sJ[0], infJ[0], u1, sJ[1], infJ[1]);
  out.tau = makeEllipse(v0, sJ[0], infJ[0], v1, sJ[1], infJ[1]);
  out.f = makeEllipse(u0, rJ[0], infR[0], u1, rJ[1], infR[1]);
  out.qdot = makeEllipse(v0, rJ[0], infR[0], v1, rJ[1], infR[1]);
}

}  // namespace fivebar
