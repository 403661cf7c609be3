// Closed-form singular value decomposition of a real 2×2 matrix, eq. (5):
//   M = U S Vᵀ,  S = diag(s0, s1),  s0 ≥ s1 ≥ 0,  U, V orthogonal, det V = +1.
// V's first column v0 is the dominant eigenvector of MᵀM = [[p, r], [r, q]], whose angle 2ϑ
// satisfies (cos 2ϑ, sin 2ϑ) ∝ ((p − q)/2, r); the half angle is taken without trigonometry
// (normalise (ρ + (p−q)/2, r), or (r, ρ − (p−q)/2) when p < q, to avoid cancellation).
//   s0 = |M v0|,  s1 = |det M| / s0  (no cancellation near a singularity),
//   u0 = M v0 / s0,  u1 = sign(det M)·perp(u0),  v1 = perp(v0).
// About 10–20 ns; the generic N×N path is Eigen::JacobiSVD (mechanism.hpp).
#pragma once

#include "fivebar/types.hpp"

namespace fivebar {

struct Svd2 {
  Mat2 U = Mat2::Identity();  // columns u0, u1: output-side singular vectors
  Vec2 s = Vec2::Zero();      // (s0, s1), s0 ≥ s1 ≥ 0
  Mat2 V = Mat2::Identity();  // columns v0, v1: input-side singular vectors
};

// Never NaN for finite M; M = 0 gives U = V = I, s = 0.
Svd2 computeSvd2(const Mat2& M);

}  // namespace fivebar
