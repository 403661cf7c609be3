// Private to the core: one evaluation of the configuration-dependent terms of the DAE
// (dynamics.hpp) in 2×2 blocks, shared by forward dynamics, control and projection.
//   block 1 = (θ1, α1), block 2 = (θ2, α2)   [note: θ first in both blocks]
//   G = [G1 | G2] (columns reordered accordingly), M = diag(M1, M2)
//   W_k = M_k⁻¹ G_kᵀ,  S = G1 W1 + G2 W2 = G M⁻¹ Gᵀ
#pragma once

#include "fivebar/dynamics.hpp"
#include "trig_offset.hpp"

namespace fivebar::detail {

struct Terms {
  // sin/cos of θ1, α1, α2, θ2 (q4 order)
  double s[4] = {0, 0, 0, 0};
  double c[4] = {0, 0, 0, 0};
  Mat2 M1, M2;        // kg·m²
  Mat2 M1inv, M2inv;  // 1/(kg·m²)
  Mat2 G1, G2;        // m/rad; columns (θ1, α1) and (θ2, α2)
  Mat2 W1, W2;        // M_k⁻¹ G_kᵀ
  Mat2 S;             // G M⁻¹ Gᵀ
  double detS = 0.0;
  double scaleS = 0.0;  // (trace S)²: rank test det S > kRankTol·scaleS
};

// Positions only: trig, M, G, W, S.
void evalTerms(const Design& d, const DynamicsParams& p, const Vec4& q4, Terms& t);
// The same at q4 = base q + delta, with sin/cos by the angle-addition formulas from `base`
// and short Taylor series of the increments (|delta_i| ≤ kMaxOffset; larger ones use libm).
// The RK4 stages and the projection lie within a step of the stage-1 point, so this saves
// most trigonometric calls of a step (they dominate its cost).
void evalTermsOffset(const Design& d, const DynamicsParams& p, const Terms& base, const Vec4& q4,
                     const Vec4& delta, Terms& t);
// M, G, W, S from t.s, t.c.
void finishTerms(const Design& d, const DynamicsParams& p, Terms& t);

// Generalised forces Q − h with τ, f (q4 order).
Vec4 forcesMinusBias(const Design& d, const DynamicsParams& p, const Terms& t, const Vec4& qd4,
                     const Vec2& tau, const Vec2& force);

// Ġ q̇, m/s².
Vec2 gdotQd(const Design& d, const Terms& t, const Vec4& qd4);

// q̈ and λ from Q − h (q4 order); false if S is singular.
bool solveAccelerations(const Terms& t, const Vec4& rhs, const Vec2& gdotqd, Vec4& qdd,
                        Vec2& lambda);

// Relative threshold on det S below which G is treated as rank deficient.
constexpr double kRankTol = 1e-14;

}  // namespace fivebar::detail
