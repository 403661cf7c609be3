// Time stepping of the controlled 3-RRR (issue 16), as the five-bar's (simulation.hpp):
// a constant Model, a plain State, free functions.
//
//   integrated state x = (q9, q̇9, z) ∈ R²¹: q9 = (θ1..3, β1..3, x, y, φ) (rrr/dynamics.hpp),
//   z = ∫(θd − θ)dt (rad·s);  ẋ = (q̇9, q̈9(q9, q̇9, τ(x), w), θd − θ)
//   one step() = one macro step of dt on the grid t = n·dt where events apply; inside it
//   the same integrators as the five-bar's: Dormand–Prince 5(4) substeps with the same
//   error control (dopri5.hpp) by default, or one classical RK4 step ("fixed"); after every
//   (sub)step the position projection q ← q − M⁻¹Gᵀ S⁻¹ g(q) (Newton) and the velocity
//   projection q̇ ← q̇ − M⁻¹Gᵀ S⁻¹ G q̇ keep the six loop equations at round-off.
//   Setpoint θd and wrench w = (f_x, f_y, m_z) at the platform frame's origin are held over
//   a step.
//
// Control, per actuator (eq. 11 for three joints):
//   PI-D:             τ_i = P_i (θd_i − θ_i) + I_i ∫(θd_i − θ_i) dt − D_i θ̇_i
//   computed torque:  θ̈ = v with v the same law (gains as accelerations), through the DAE:
//                     θ̈(τ) = a0 + K τ, τ = (KᵀK + μ²I)⁻¹Kᵀ(v − a0), damped below
//                     σmin(K) < ε = kComputedTorqueThreshold·σmax(K) and blended there into
//                     PD on each input bar's own inertia (control.hpp explains why)
//   torque limits:    |τ_i| ≤ limit_i (PI-D clips each; computed torque scales the vector)
#pragma once

#include "fivebar/control.hpp"
#include "fivebar/rrr/dynamics.hpp"
#include "fivebar/rrr/kinematics.hpp"
#include "fivebar/simulation.hpp"

#include <array>
#include <cstdint>

namespace fivebar::rrr {

struct ControlParams {
  ControlType type = ControlType::Pid;
  std::array<double, 3> P{{10.0, 10.0, 10.0}};  // N·m/rad      | 1/s²
  std::array<double, 3> I{{1.0, 1.0, 1.0}};     // N·m/(rad·s)  | 1/s³
  std::array<double, 3> D{{2.0, 2.0, 2.0}};     // N·m·s/rad    | 1/s
  std::array<double, 3> torqueLimit{{0.0, 0.0, 0.0}};  // N·m; 0 = unlimited
};
bool operator==(const ControlParams& a, const ControlParams& b);
inline bool operator!=(const ControlParams& a, const ControlParams& b) { return !(a == b); }
Check checkControl(const ControlParams& c);

struct Model {
  Design design;
  DynamicsParams dynamics;
  ControlParams control;
  double dt = kDefaultDt;
  Integrator integrator = Integrator::Adaptive;
  double tolerance = kDefaultTolerance;
};
// Design, dynamics, control, dt and tolerance valid (ranges as the five-bar's).
Check checkModel(const Model& m);

constexpr double kMaxWrench = 1e3;  // N, N·m per component (the five-bar's kMaxForce)

struct State {
  std::int64_t step = 0;
  double t = 0.0;                // s, step · dt
  Vec9 q = Vec9::Zero();         // (θ1..3, β1..3, x, y, φ): rad, m
  Vec9 qd = Vec9::Zero();        // d/dt q
  Vec3 integral = Vec3::Zero();  // ∫(θd − θ)dt, rad·s
  Vec3 setpoint = Vec3::Zero();  // θd, rad
  Vec3 wrench = Vec3::Zero();    // (f_x, f_y, m_z) at the platform origin: N, N, N·m
  Vec3 tau = Vec3::Zero();       // N·m, controller output at this state (after limits)
  double hNext = 0.0;            // s, the adaptive integrator's next proposed substep
};
bool operator==(const State& a, const State& b);  // bitwise for finite values
inline bool operator!=(const State& a, const State& b) { return !(a == b); }

// Start from the inputs θ in the assembly mode nearest the pose guess (FK, all modes), or
// from a pose in the working modes (IK); input rates ω. Setpoint θ, integral and wrench 0.
Check initStateFromAngles(const Model& m, const Vec3& theta, const Vec3& poseGuess, const Vec3& omega, State& out);
Check initStateFromPose(const Model& m, const Vec3& pose, const Working& working, const Vec3& omega, State& out);

constexpr double kStateClosureTol = 1e-9;  // m
Check checkState(const Model& m, const State& s);

StepResult step(const Model& m, State& s);

Check setSetpoint(const Model& m, State& s, const Vec3& setpoint);
Check setWrench(const Model& m, State& s, const Vec3& wrench);

struct Outputs {
  double t = 0.0;
  Vec3 theta = Vec3::Zero(), setpoint = Vec3::Zero(), omega = Vec3::Zero();
  Vec3 pose = Vec3::Zero();  // (x, y, φ)
  Vec3 tau = Vec3::Zero(), wrench = Vec3::Zero();
  double detA = 0.0, detB = 0.0;  // of the constraint form (rrr/kinematics.hpp)
  double energy = 0.0;            // kinetic, J
  double constraintError = 0.0;   // |g(q9)|, m
  ControlStatus control;
};
Outputs observe(const Model& m, const State& s);

// The actuator torques for a state (the controller's law, after limits).
Vec3 computeControlTorque(const Model& m, const Vec9& q, const Vec9& qd, const Vec3& integral, const Vec3& setpoint,
                          ControlStatus* status = nullptr);

}  // namespace fivebar::rrr
