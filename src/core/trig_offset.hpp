// Private to the core: sin and cos of a + x from sin a, cos a and a small increment x, by the
// angle-addition formulas and short Taylor series of sin x, cos x. The stages of a step and
// the projection lie within a step of its first point, so the integrators of both robots
// evaluate trigonometry this way instead of calling libm (it dominated a step's cost).
#pragma once

namespace fivebar::detail {

// The largest |x| the series are used for, rad (larger or NaN increments: libm).
constexpr double kMaxOffset = 0.1;

// Taylor to x⁹ / x⁸: truncation < 3e-17 for |x| ≤ kMaxOffset (well below one ulp of 1).
inline void sinCosOffset(double s0, double c0, double x, double& s, double& c) {
  const double x2 = x * x;
  const double sx = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0))));
  const double cx = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
  s = s0 * cx + c0 * sx;
  c = c0 * cx - s0 * sx;
}

}  // namespace fivebar::detail
