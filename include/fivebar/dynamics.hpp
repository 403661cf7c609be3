// Rigid-body dynamics of the five-bar in the four bar angles, an index-1 DAE that stays
// valid at serial AND parallel singularities (paper Section III-B: uniform rods, no
// gravity, viscous friction at the passive joints, torques τ1, τ2, force f at P).
//
//   q4 = (θ1, α1, α2, θ2): absolute angles of bars l1 (A1B1), l2 (B1P), l3 (B2P), l4 (A2B2)
//   loop closure  g(q4) = l1 e(θ1) + l2 e(α1) − l5 ex − l4 e(θ2) − l3 e(α2) = 0   (2 eqs)
//   G = ∂g/∂q4 = [ l1 e⊥(θ1)  l2 e⊥(α1)  −l3 e⊥(α2)  −l4 e⊥(θ2) ]            (2×4)
//   M q̈ + h(q, q̇) = Q(q, q̇, τ, f) + Gᵀλ,     G q̈ = −Ġ q̇
//   q̈ = M⁻¹(Q − h + Gᵀλ),   (G M⁻¹ Gᵀ) λ = −Ġ q̇ − G M⁻¹ (Q − h)            (Schur complement)
//
// G has full rank 2 unless all four bars are parallel (then the loop has a second
// instantaneous mobility); it does NOT drop rank at det A = 0 or det B = 0, so the DAE
// is regular through both kinds of singularity. The reduced model in (θ1, θ2) alone is
// singular at det A = 0 (its mass matrix becomes infinite) and is not used.
//
// Mass matrix (uniform rods, bar 2 pinned to bar 1 at B1, bar 3 to bar 4 at B2):
//   block (θ1, α1): [ (m1/3 + m2) l1²          m2 l1 l2/2 · cos(θ1−α1) ]
//                   [ m2 l1 l2/2 · cos(θ1−α1)  m2 l2²/3                ]
//   block (θ2, α2): the same with (m4, l4, m3, l3); no coupling between the blocks.
//   h (from Ṁ): h_θ1 = c1 sin(θ1−α1) α̇1²,  h_α1 = −c1 sin(θ1−α1) θ̇1²,  c1 = m2 l1 l2/2 (leg 2 alike)
// Generalised forces Q: τ1 on θ1, τ2 on θ2; viscous friction c·(relative rate) at
// B1 (α̇1−θ̇1), P (α̇1−α̇2), B2 (α̇2−θ̇2), A1 (θ̇1), A2 (θ̇2); external f at P through
// P = l1 e(θ1) + l2 e(α1):  Q_θ1 += f·l1 e⊥(θ1),  Q_α1 += f·l2 e⊥(α1).
// In static equilibrium this gives τ = −Jᵀ f, eq. (4) (checked by a test).
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/types.hpp"

#include <array>
#include <string>

namespace fivebar {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;
using Mat24 = Eigen::Matrix<double, 2, 4>;

// Indices into q4.
enum BarAngle : int { kTheta1 = 0, kAlpha1 = 1, kAlpha2 = 2, kTheta2 = 3 };

// A plain yes/no with the reason in plain words (empty when ok).
struct Check {
  bool ok = true;
  std::string message;
};

// Viscous joint friction, N·m·s/rad, torque = coefficient × relative angular velocity.
struct Friction {
  double A1 = 0.0;     // bar l1 vs ground (actuator bearing)
  double A2 = 0.0;     // bar l4 vs ground
  double B1 = 0.0005;  // bars l1–l2
  double B2 = 0.0005;  // bars l4–l3
  double P = 0.0005;   // bars l2–l3 (end effector)
};

// Defaults are the paper's (Section IV).
struct DynamicsParams {
  std::array<double, 4> mass{{0.5, 0.5, 0.5, 0.5}};  // kg, bars l1, l2, l3, l4 (uniform rods)
  Friction friction;
};

constexpr double kMinMass = 1e-4;      // kg
constexpr double kMaxMass = 1e3;       // kg
constexpr double kMaxFriction = 1e2;   // N·m·s/rad
constexpr double kMaxForce = 1e3;      // N, |fx|, |fy|

// Masses finite in [kMinMass, kMaxMass], friction finite in [0, kMaxFriction].
// Messages name the field: "mass[2] = -1 kg: must be ...".
Check checkDynamics(const DynamicsParams& p);

// q4 for a pose (θ1, θ2 copied as given; α1 = angle of B1→P, α2 = angle of B2→P).
Vec4 barAnglesOf(const Pose& pose);
// The pose of q4: B1, B2 from θ1, θ2 and P through leg 1 (B1 + l2 e(α1)).
Pose poseOf(const Design& d, const Vec4& q4);
// g(q4), m: P through leg 1 minus P through leg 2.
Vec2 loopClosure(const Design& d, const Vec4& q4);
// G = ∂g/∂q4, m/rad (2×4).
Mat24 constraintJacobian(const Design& d, const Vec4& q4);
// M(q4), kg·m² (4×4, block diagonal as above).
Mat4 massMatrix(const Design& d, const DynamicsParams& p, const Vec4& q4);
// ½ q̇ᵀ M q̇, J.
double kineticEnergy(const Design& d, const DynamicsParams& p, const Vec4& q4, const Vec4& qd4);

// Input velocities ω = (θ̇1, θ̇2) → q̇4 with G q̇4 = 0. Solves the 2×2 system for (α̇1, α̇2);
// at a parallel singularity (α1 ∥ α2) only ω tangent to the locus is admissible: then the
// minimum-norm (α̇1, α̇2) is used, and ok = false with a message if ω is not admissible.
Check barRatesOf(const Design& d, const Vec4& q4, const Vec2& omega, Vec4& qd4);

// Forward dynamics: q̈4 and λ for given state, actuator torques τ (N·m) and force f (N).
struct Accelerations {
  Vec4 qdd = Vec4::Zero();     // rad/s²
  Vec2 lambda = Vec2::Zero();  // constraint multipliers, N (force on leg 1 at P, in x/y)
  bool ok = false;             // false only if G M⁻¹ Gᵀ is singular (all bars parallel)
};
Accelerations computeAccelerations(const Design& d, const DynamicsParams& p, const Vec4& q4,
                                   const Vec4& qd4, const Vec2& tau, const Vec2& force);

// Inverse dynamics: the torques that produce a given (consistent) q̈4, i.e. the solution
// (τ, λ) of M q̈ + h − Q(τ=0) = E τ + Gᵀλ, E = [e_θ1 e_θ2]. A 4×4 solve; ok = false if singular.
struct InverseDynamics {
  Vec2 tau = Vec2::Zero();     // N·m
  Vec2 lambda = Vec2::Zero();  // N
  bool ok = false;
};
InverseDynamics computeInverseDynamics(const Design& d, const DynamicsParams& p, const Vec4& q4,
                                       const Vec4& qd4, const Vec4& qdd4, const Vec2& force);

}  // namespace fivebar
