// Small shared vocabulary of the core: 2-vectors, 2x2 matrices, branch signs.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace fivebar {

using Vec2 = Eigen::Vector2d;  // (x, y) in m, or (θ1, θ2) in rad
using Mat2 = Eigen::Matrix2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// A branch label as a student reads it: "+", "−", or "0" exactly on the boundary
// between two branches (a singularity, where both solutions coincide).
enum class Sign : std::int8_t { Minus = -1, Zero = 0, Plus = 1 };

// '+', '-' or '0' (ASCII, for files and the command line).
char signChar(Sign s);
// "+", "−" (U+2212) or "0": the label as a student reads it (UI, messages, lesson checks).
const char* signSymbol(Sign s);
// Parses "+" / "-" (also the Unicode minus "−"); returns false on anything else.
bool parseSign(const char* text, Sign& out);

// z-component of the 2D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// a rotated by +90°.
inline Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }
// Unit vector at angle t.
inline Vec2 unit(double t);
// adj(a), so that a⁻¹ = adj(a) / det a for a regular 2×2 matrix.
inline Mat2 adjugate(const Mat2& a) {
  Mat2 r;
  r << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
  return r;
}
// a⁻¹ from its determinant (the caller has checked det ≠ 0); one division, not four (the
// mass blocks are inverted at every integrator stage).
inline Mat2 inverse2(const Mat2& a, double det) { return adjugate(a) * (1.0 / det); }

}  // namespace fivebar

#include <cmath>

namespace fivebar {
inline Vec2 unit(double t) { return Vec2(std::cos(t), std::sin(t)); }
}  // namespace fivebar
