// Private to the core: one evaluation of the configuration-dependent terms of the 3-RRR's
// DAE (rrr/dynamics.hpp), in blocks, shared by forward dynamics, control and projection.
//   leg i: (θ_i, β_i) with 2×2 mass block M_i and constraint columns L_i = [a e⊥(θ_i), b e⊥(β_i)]
//   platform: (x, y, φ) with 3×3 mass block M_p and constraint rows P_i = [−I₂ | n_i]
//   S = G M⁻¹ Gᵀ = blockdiag(L_i M_i⁻¹ L_iᵀ) + P M_p⁻¹ Pᵀ   (6×6, symmetric positive definite
//   while G has full rank)
#pragma once

#include "fivebar/rrr/dynamics.hpp"


namespace fivebar::rrr::detail {

// sin/cos of the seven angles θ1..3, β1..3, φ (indices 0..6; φ at 6).
constexpr int kAngles = 7;

struct Terms {
  double s[kAngles] = {0, 0, 0, 0, 0, 0, 0};
  double c[kAngles] = {0, 0, 0, 0, 0, 0, 0};
  Mat2 M[3], Minv[3];  // leg blocks
  Mat2 L[3];           // leg constraint columns (θ_i, β_i) of rows 2i, 2i+1
  Mat2 W[3];           // M_i⁻¹ L_iᵀ
  Vec2 rc[3];          // R(φ) c_i, m
  Vec2 rg;             // R(φ) g, m
  // The platform in closed form: with u = J r_g (J = rotation by +90°), the Schur complement
  // of M_p is I_G, so M_p⁻¹ = [[I/m_p + u uᵀ/I_G, −u/I_G], [−uᵀ/I_G, 1/I_G]], and with the
  // platform rows P_i = [−I₂ | n_i], n_i = −J R c_i, of G:
  //   P_i M_p⁻¹ P_jᵀ = I/m_p + v_i v_jᵀ / I_G,   v_i = u + n_i = J R (g − c_i)
  Vec2 u;
  Vec2 v[3];
  double invMass = 0.0, invInertia = 0.0;
  // S = L D Lᵀ (unit lower L, no pivoting: S is symmetric positive definite while G has
  // full rank); hand-written because Eigen's pivoting LDLT took a third of a step.
  double l[6][6] = {};
  double dd[6] = {};    // the pivots D
  double dinv[6] = {};  // 1 / D
  bool regular = false;  // every pivot of D > kRankTol · max diag S
  Vec6 solveS(const Vec6& b) const;
};

// Inline: the projection (rrr_simulation.cpp) calls it too, and it is a short serial chain.
inline Vec6 Terms::solveS(const Vec6& b) const {
  // fully unrolled, as factorS: the same operations in the same order
  double y[6];
#pragma GCC unroll 6
  for (int i = 0; i < 6; ++i) {
    double acc = b[i];
#pragma GCC unroll 6
    for (int k = 0; k < i; ++k) acc -= l[i][k] * y[k];
    y[i] = acc;
  }
  Vec6 x;
#pragma GCC unroll 6
  for (int i = 5; i >= 0; --i) {
    double acc = y[i] * dinv[i];
#pragma GCC unroll 6
    for (int k = i + 1; k < 6; ++k) acc -= l[k][i] * x[k];
    x[i] = acc;
  }
  return x;
}

// Precomputed per design and parameters (constant over a run).
struct Constants {
  double a[3], b[3];
  double leg11[3], leg12k[3], leg22[3];  // M_i entries: m1a²/3 + m2a², ½ m2 a b, m2 b²/3
  double mp = 0.0, ig = 0.0;             // platform mass, inertia about the centroid
  double invMp = 0.0, invIg = 0.0;       // their reciprocals
  Vec2 g = Vec2::Zero();                 // centroid, platform frame
};
Constants makeConstants(const Design& d, const DynamicsParams& p);

// Positions only: trig (libm), M, G blocks, S and its factorisation.
void evalTerms(const Design& d, const Constants& k, const Vec9& q, Terms& t);
// The same at q = base q + delta, sin/cos by angle addition from `base` when every |delta| ≤
// kMaxOffset (dynamics_detail.hpp), libm otherwise.
void evalTermsOffset(const Design& d, const Constants& k, const Terms& base, const Vec9& q, const Vec9& delta,
                     Terms& t);

// Q − h (generalised forces minus velocity terms) for torques τ and the wrench w = (fx, fy, mz).
Vec9 forcesMinusBias(const Constants& k, const DynamicsParams& p, const Terms& t, const Vec9& qd, const Vec3& tau,
                     const Vec3& wrench);
// Ġ q̇ (6), m/s².
Vec6 gdotQd(const Design& d, const Constants& k, const Terms& t, const Vec9& qd);
// M⁻¹ v and G v, blockwise.
Vec9 applyMinv(const Terms& t, const Vec9& v);
Vec6 applyG(const Terms& t, const Vec9& v);
// M⁻¹ Gᵀ μ.
Vec9 minvGt(const Terms& t, const Vec6& mu);
// q̈ from Q − h; false if S is singular.
bool solveAccelerations(const Terms& t, const Vec9& rhs, const Vec6& gdotqd, Vec9& qdd);
// The loop residuals from the trig of t.
Vec6 closureFromTerms(const Design& d, const Constants& k, const Terms& t, const Vec9& q);

// Rank test of S: the smallest pivot of its L D Lᵀ relative to the largest diagonal entry.
constexpr double kRankTol = 1e-14;

}  // namespace fivebar::rrr::detail
