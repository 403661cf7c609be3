// Closed-form 2×2 SVD, eq. (5); the derivation is in svd2.hpp.
#include "fivebar/svd2.hpp"

#include <cmath>

namespace fivebar {

Svd2 computeSvd2(const Mat2& M) {
  Svd2 out;
  const double p = M.col(0).squaredNorm();
  const double q = M.col(1).squaredNorm();
  const double r = M.col(0).dot(M.col(1));
  const double h = 0.5 * (p - q);
  const double rho = std::sqrt(h * h + r * r);
  Vec2 v0(1.0, 0.0);
  if (rho > 0.0) {
    v0 = h >= 0.0 ? Vec2(rho + h, r) : Vec2(r, rho - h);
    v0 /= v0.norm();
  }
  const Vec2 mv = M * v0;
  const double s0 = mv.norm();
  if (!(s0 > 0.0)) return out;  // M = 0 (or not finite): identity frames, zero values
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  const Vec2 u0 = mv / s0;
  const double s1 = std::fabs(det) / s0;
  out.s = Vec2(s0, s1 < s0 ? s1 : s0);  // rounding can put s1 one ulp above s0
  out.V.col(0) = v0;
  out.V.col(1) = perp(v0);
  out.U.col(0) = u0;
  out.U.col(1) = det < 0.0 ? Vec2(-perp(u0)) : perp(u0);
  return out;
}

}  // namespace fivebar
