// Dynamics of the planar 3-RRR (issue 16), in every joint angle plus the platform pose:
//   q9 = (θ1, θ2, θ3, β1, β2, β3, x, y, φ)
//   θ_i   absolute angle of the input bar A_iB_i (length a = l1_i, mass m1_i)
//   β_i   absolute angle of the distal bar B_iC_i (length b = l2_i, mass m2_i)
//   x,y,φ the platform frame (origin O = (x, y), rotation φ), a uniform triangular plate
//         with vertices c_i (mass m_p, centroid g = (c1 + c2 + c3)/3 in the platform frame)
// Six loop constraints, two per leg (the legs close on the platform):
//   g_i(q9) = A_i + a u(θ_i) + b u(β_i) − O − R(φ) c_i = 0 ∈ R²                    (G = ∂g/∂q9)
// Kinetic energy T = ½ q̇ᵀ M(q9) q̇ with M block diagonal:
//   leg i (θ_i, β_i):  [ m1 a²/3 + m2 a²      ½ m2 a b cos(θ_i − β_i) ]
//                      [ ½ m2 a b cos(θ_i − β_i)      m2 b²/3          ]   (rods, as the five-bar)
//   platform (x, y, φ), r = R(φ) g:
//                      [ m_p    0      −m_p r_y        ]
//                      [ 0      m_p     m_p r_x        ]
//                      [ −m_p r_y  m_p r_x  I_G + m_p |r|² ]
//   I_G = m_p (|c1c2|² + |c2c3|² + |c3c1|²) / 36 (uniform triangle about its centroid), unless
//   given (platform_inertia).
// Equations of motion (index-3 DAE, solved at the acceleration level):
//   M q̈ = Q − h + Gᵀλ,   G q̈ = −Ġq̇
//   h: leg i  h_θ = ½ m2 a b sin(θ−β) β̇²,  h_β = −½ m2 a b sin(θ−β) θ̇²;  platform h_xy = −m_p φ̇² r
//   Q: actuator torques τ_i on θ_i; viscous friction at A_i (−c_A θ̇_i), B_i (relative rate
//      β̇_i − θ̇_i) and C_i (relative rate φ̇ − β̇_i), each as an equal and opposite pair;
//      the wrench (f_x, f_y, m_z) at O on (x, y, φ).
// G keeps rank 6 through serial singularities (a leg stretched: θ_i, β_i columns parallel)
// and parallel ones (the three distal bars concurrent): the x, y columns of every leg's rows
// are −I. So S = G M⁻¹ Gᵀ stays regular and the simulation goes on where the kinematics are
// singular.
#pragma once

#include "fivebar/dynamics.hpp"
#include "fivebar/rrr/design.hpp"
#include "fivebar/rrr/kinematics.hpp"
#include "fivebar/types.hpp"

#include <array>
#include <optional>

namespace fivebar::rrr {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat69 = Eigen::Matrix<double, 6, 9>;

// Indices into q9.
constexpr int kTheta0 = 0;  // θ_i at kTheta0 + i
constexpr int kBeta0 = 3;   // β_i at kBeta0 + i
constexpr int kX = 6, kY = 7, kPhi = 8;

struct Friction {
  std::array<double, 3> A{{0.0, 0.0, 0.0}};           // N·m·s/rad, bar l1_i vs ground
  std::array<double, 3> B{{0.0005, 0.0005, 0.0005}};  // bars l1_i – l2_i
  std::array<double, 3> C{{0.0005, 0.0005, 0.0005}};  // bar l2_i – platform
};

struct DynamicsParams {
  std::array<double, 3> l1Mass{{0.3, 0.3, 0.3}};  // kg
  std::array<double, 3> l2Mass{{0.2, 0.2, 0.2}};  // kg
  double platformMass = 0.4;                      // kg
  std::optional<double> platformInertia;          // kg·m² about the centroid; none: computed
  Friction friction;
};
bool operator==(const DynamicsParams& a, const DynamicsParams& b);
inline bool operator!=(const DynamicsParams& a, const DynamicsParams& b) { return !(a == b); }

// The five-bar's bounds (dynamics.hpp): masses in [1e-4, 1e3] kg, friction in [0, 100];
// the inertia, when given, in (0, 1e3] kg·m². Messages name the field ("l2_mass[1] = ...").
constexpr double kMaxInertia = 1e3;
Check checkDynamics(const DynamicsParams& p);

// I_G: the given one, or the uniform triangle's, kg·m².
double platformInertia(const Design& d, const DynamicsParams& p);
// The centroid g of the platform points, platform frame, m.
Vec2 platformCentroid(const Design& d);

// q9 of a kinematic pose (θ, x as given; β_i the angle of B_i → C_i).
Vec9 jointAnglesOf(const Design& d, const Pose& pose);
// g(q9), m: the six loop residuals, leg by leg.
Vec6 loopClosure(const Design& d, const Vec9& q9);
// G = ∂g/∂q9 (6×9).
Mat69 constraintJacobian(const Design& d, const Vec9& q9);
// M(q9), kg·m² (and kg, kg·m for the platform's rows).
Mat9 massMatrix(const Design& d, const DynamicsParams& p, const Vec9& q9);
double kineticEnergy(const Design& d, const DynamicsParams& p, const Vec9& q9, const Vec9& qd9);

// Joint rates from the input rates ω = θ̇ (q̇9 with G q̇9 = 0): solves the six velocity
// equations for (β̇, ẋ, ẏ, φ̇). Fails at a parallel singularity unless ω is admissible there.
Check jointRatesOf(const Design& d, const Vec9& q9, const Vec3& omega, Vec9& qd9);

// The dissipated power Σ c·(relative rate)² of the friction, W.
double frictionPower(const DynamicsParams& p, const Vec9& qd9);

}  // namespace fivebar::rrr
