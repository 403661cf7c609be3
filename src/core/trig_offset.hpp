// Private to the core: sin and cos of a + x from sin a, cos a and a small increment x, by the
// angle-addition formulas and short Taylor series of sin x, cos x. The stages of a step and
// the projection lie within a step of its first point, so the integrators of both robots
// evaluate trigonometry this way instead of calling libm (it dominated a step's cost).
#pragma once

namespace fivebar::detail {

// The largest |x| the series are used for, rad (larger or NaN increments: libm).
constexpr double kMaxOffset = 0.1;

// Taylor to x⁹ / x⁸: truncation < 3e-17 for |x| ≤ kMaxOffset (well below one ulp of 1).
// Horner in x² with the reciprocal factorials as constants: no division (eight divisions
// per angle were a fifth of a 3-RRR stage; -ffp-contract=off keeps every target's rounding).
inline void sinCosOffset(double s0, double c0, double x, double& s, double& c) {
  constexpr double kS3 = -1.0 / 6.0, kS5 = 1.0 / 120.0, kS7 = -1.0 / 5040.0, kS9 = 1.0 / 362880.0;
  constexpr double kC2 = -1.0 / 2.0, kC4 = 1.0 / 24.0, kC6 = -1.0 / 720.0, kC8 = 1.0 / 40320.0;
  const double x2 = x * x;
  const double sx = x + x * x2 * (kS3 + x2 * (kS5 + x2 * (kS7 + x2 * kS9)));
  const double cx = 1.0 + x2 * (kC2 + x2 * (kC4 + x2 * (kC6 + x2 * kC8)));
  s = s0 * cx + c0 * sx;
  c = c0 * cx - s0 * sx;
}

}  // namespace fivebar::detail
