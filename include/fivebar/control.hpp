// Actuator control of the five-bar.
//   PI-D, paper eq. (11):  τi = Pi (θdi − θi) + Ii ∫(θdi − θi) dt − Di θ̇i
//   computed torque:       θ̈ = v,  v = P (θd − θ) + I ∫(θd − θ) dt − D θ̇   (per actuator)
//     solved through the DAE: θ̈(τ) = a0 + K τ (a0 at τ = 0 without the unknown external
//     force, K = ∂θ̈/∂τ = reduced inverse inertia), τ = (KᵀK + μ²I)⁻¹ Kᵀ (v − a0) with
//     variable damping μ² = max(0, ε² − σmin²), ε = kComputedTorqueThreshold · σmax(K),
//     and below ε a blend τ ← w τ + (1 − w) J∘v into a PD law on the actuated bars' own
//     inertia J = M(θi, θi), w = σmin²/ε² (0 at the singularity, where the demand is
//     unbounded; reported as "regularised" in ControlStatus):
//     the exact inverse K⁻¹ while σmin ≥ ε, damped least squares below. At a parallel
//     singularity K loses rank (the reduced inertia is infinite in one direction): the
//     damping keeps τ finite there (≲ |v − a0| / (2ε)), so the controller regularises
//     instead of commanding unbounded torque, and gives up exactness in that direction
//     only. Away from singularities the error dynamics are e⃛ + D ë + P ė + I e = 0
//     (stable for P·D > I). The gains are then accelerations per rad, not torques: the
//     paper's P=10, I=1, D=2 give a soft response; e.g. P=100, I=50, D=20 track well.
//   torque limits (both controllers):  τi ← clamp(τi, −limit_i, limit_i), no anti-windup.
// The integral ∫(θd − θ)dt is part of the integrated state (simulation.hpp), so RK4
// treats it like the positions.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/dynamics.hpp"
#include "fivebar/types.hpp"

#include <array>
#include <cstdint>

namespace fivebar {

enum class ControlType : std::uint8_t {
  None,            // passive: τ = 0
  Pid,             // decoupled PI-D of eq. (11) (default, as in the paper)
  ComputedTorque,  // model-based, see above
};
// "none", "pid", "computed_torque" (the scenario file's spelling).
const char* controlTypeName(ControlType t);
bool parseControlType(const char* text, ControlType& out);

// Defaults are the paper's (Section IV). Units for PI-D / computed torque.
struct ControlParams {
  ControlType type = ControlType::Pid;
  std::array<double, 2> P{{10.0, 10.0}};  // N·m/rad      | 1/s²
  std::array<double, 2> I{{1.0, 1.0}};    // N·m/(rad·s)  | 1/s³
  std::array<double, 2> D{{2.0, 2.0}};    // N·m·s/rad    | 1/s
  std::array<double, 2> torqueLimit{{0.0, 0.0}};  // N·m, |τi| ≤ limit; 0 = unlimited (default)
};
bool operator==(const ControlParams& a, const ControlParams& b);
inline bool operator!=(const ControlParams& a, const ControlParams& b) { return !(a == b); }

constexpr double kMaxGain = 1e6;
constexpr double kMaxTorqueLimit = 1e6;           // N·m
constexpr double kComputedTorqueThreshold = 1e-2;  // σmin/σmax of K below which damping starts
constexpr double kComputedTorqueMaxRate = 100.0;   // rad/s: faster bars blend computed torque into PD

// Gains and limits finite in [0, kMaxGain] / [0, kMaxTorqueLimit]; messages name the field
// ("P[1] = -3: ...").
Check checkControl(const ControlParams& c);

// Where the controller does not deliver its law exactly (reported in the status line and
// the CSV's control_limited column): a torque limit clipped τ, or computed torque damped
// its inverse near a parallel singularity (σmin(K) < ε, where the demand is unbounded).
struct ControlStatus {
  bool saturated = false;    // some |τi| was clipped to torque_limit[i]
  bool regularised = false;  // computed torque: damped least squares active (μ² > 0)
};

// The actuator torques (N·m) for a state: q4 rad, qd4 rad/s, integral rad·s, setpoint rad.
// `status`, if given, receives the flags above.
Vec2 computeControlTorque(const Design& d, const DynamicsParams& p, const ControlParams& c,
                          const Vec4& q4, const Vec4& qd4, const Vec2& integral,
                          const Vec2& setpoint, ControlStatus* status = nullptr);

}  // namespace fivebar
