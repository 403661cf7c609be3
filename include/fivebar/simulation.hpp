// Time stepping of the controlled five-bar (paper Section III-B), MuJoCo-style:
// a constant Model, a mutable plain State, free functions.
//
//   integrated state x = (q4, q̇4, z), 10 doubles:
//     q4 = (θ1, α1, α2, θ2) rad, q̇4 rad/s, z = ∫(θd − θ)dt rad·s (controller integral)
//   ẋ = (q̇4, q̈4(q4, q̇4, τ(x), f), θd − θ)        q̈4 from the DAE in dynamics.hpp
//   one step() = one macro step of dt (default 1 ms): the run stays on the grid t = n·dt,
//   where events apply. Inside it (integrator.hpp):
//     adaptive (default): error-controlled Dormand–Prince 5(4) substeps, dt the largest;
//       each substep's local error ≤ tolerance (mixed absolute/relative, see Model)
//     fixed (for teaching what too large a step does): one classical RK4 step of dt
//   and after every (sub)step
//     position projection:  q ← q − M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹ g(q)   (Newton, mass-weighted min-norm)
//     velocity projection:  q̇ ← q̇ − M⁻¹Gᵀ(GM⁻¹Gᵀ)⁻¹ G q̇   (removes only constraint-violating
//                           motion; in the M-metric it can only lower the kinetic energy)
//   so the loop-closure residual stays at round-off (≤ 1e-10 m is tested) at every step,
//   also through serial and parallel singularities (G keeps rank 2 there).
//   Setpoint θd and force f are held constant over a step; they change only between
//   steps (events at t = n·dt), so results do not depend on frame rate or wall time.
//
// Why the adaptive default: near a serial singularity at speed, or next to a parallel one
// where the passive joints turn fast, the fixed 1 ms RK4 loses up to 5e-4 of the energy in
// 10 s (its O(dt⁵) local error, not the model, is the limit); the error control shrinks the
// substeps there and keeps the measured drift ≤ 1e-10 (tests/unit/test_integrator.cpp).
// Why RK4 at 1 ms is fine for regular motion: the stiffest closed-loop mode of the default robot under PI-D is
// bounded by D/J + √(P/J) ≈ 340 1/s (J = m l²/3 = 0.0067 kg·m² of bar l1 alone), i.e.
// |λ|·dt ≤ 0.34, well inside RK4's stability region (≈ 2.8; checkModel rejects gains that
// leave it). The local error is O(dt⁵): the measured relative energy drift of passive
// frictionless motion over 10 s is ~5e-12 (required ≤ 1e-8) and halving dt changes θ(2 s)
// by ~1e-10 rad. A step costs 4 dynamics evaluations (a few hundred flops each, the
// sin/cos of the stages by angle addition from the first) plus one projection.
//
// Determinism: no allocation, no randomness, no wall clock; the same Model and State give
// bit-identical results on a given build (-ffp-contract=off; native and wasm use different
// libm sin/cos, so they agree to round-off, not bit for bit). Saving a State (it is a plain
// copyable struct) and restoring it re-steps identically.
//
// Time scales worth knowing (paper defaults): the PI-D loop has a slow real pole near
// −I/P = −0.1 1/s, so after a large setpoint step the last millirad takes tens of seconds;
// the paper's experiments settle within ~60 s (serial) / ~100 s (parallel setpoint).
#pragma once

#include "fivebar/control.hpp"
#include "fivebar/design.hpp"
#include "fivebar/dynamics.hpp"
#include "fivebar/jacobian.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/types.hpp"

#include <cstdint>

namespace fivebar {

constexpr double kDefaultDt = 1e-3;  // s
constexpr double kMinDt = 1e-5;      // s
constexpr double kMaxDt = 1e-2;      // s
constexpr double kMaxOmega = 1e3;    // rad/s, initial input velocity bound
constexpr double kMaxSetpoint = 1e3; // rad, |θdi|
constexpr double kDefaultTolerance = 1e-12;  // local error bound of a substep (adaptive)
constexpr double kMinTolerance = 1e-15;
constexpr double kMaxTolerance = 1e-3;

enum class Integrator : std::uint8_t {
  Adaptive,  // error-controlled Dormand–Prince 5(4) substeps, dt the largest (default)
  Fixed,     // one classical RK4 step of dt (the method of the first versions; for teaching)
};
// "adaptive", "fixed" (the scenario file's spelling).
const char* integratorName(Integrator i);
bool parseIntegrator(const char* text, Integrator& out);

// Everything constant during a run. Defaults are the paper's.
struct Model {
  Design design;
  DynamicsParams dynamics;
  ControlParams control;
  double dt = kDefaultDt;  // s, the macro step (events and outputs lie on t = n·dt); the
                           // fixed step, or the largest substep of the adaptive integrator
  Integrator integrator = Integrator::Adaptive;
  // Adaptive only: each substep's estimated local error εᵢ of every integrated component xᵢ
  // (angles rad, rates rad/s, integrals rad·s) satisfies |εᵢ| ≤ tolerance · max(1, |xᵢ|).
  double tolerance = kDefaultTolerance;
};

// Design, dynamics, control and dt valid, and not too stiff for the fixed step: the
// closed-loop rate D/J + √(P/J) (J = m l²/3 of the actuated bar, a lower bound of the
// reduced inertia; computed torque: D + √P) and the friction rate Σc/(m l²/12) must stay
// below kMaxStiffness/dt. The message names the part ("dynamics.mass[2] ...").
constexpr double kMaxStiffness = 2.5;  // h·|λ|, RK4's stability boundary is ≈ 2.8
Check checkModel(const Model& m);

// The mutable simulation state. Plain data: copy it to save, assign it to restore.
struct State {
  std::int64_t step = 0;         // steps taken since the start
  double t = 0.0;                // s, always step · dt
  Vec4 q = Vec4::Zero();         // (θ1, α1, α2, θ2), rad, absolute bar angles (not wrapped)
  Vec4 qd = Vec4::Zero();        // d/dt q, rad/s
  Vec2 integral = Vec2::Zero();  // ∫(θd − θ) dt, rad·s
  Vec2 setpoint = Vec2::Zero();  // θd = (θ1d, θ2d), rad
  Vec2 force = Vec2::Zero();     // external force f at P, N
  Vec2 tau = Vec2::Zero();       // N·m, actuator torque at this state (controller output
                                 // after limits); kept current by step, init and setters
  double hNext = 0.0;            // s, adaptive integrator: the substep size its controller
                                 // proposes for the next macro step (≤ dt; 0 = none yet,
                                 // start with dt). Part of the state so that save/restore
                                 // re-steps bit for bit; untouched by the fixed integrator.
};
// Exact (bitwise for finite values) equality of every field.
bool operator==(const State& a, const State& b);
inline bool operator!=(const State& a, const State& b) { return !(a == b); }

// Start at rest-or-moving from the inputs θ = (θ1, θ2) in the given assembly mode
// ("+"/"−" as in kinematics.hpp; at a parallel singularity either is accepted) with input
// velocity ω = (θ̇1, θ̇2). The setpoint is θ (hold position), integral 0, force 0.
// On failure (`ok` false, message says why) `out` is untouched.
Check initStateFromAngles(const Model& m, const Vec2& theta, Sign assembly, const Vec2& omega,
                          State& out);
// Same from the end-effector P (m) in the working modes (w1, w2); θ from IK in [0, 2π).
Check initStateFromPoint(const Model& m, const Vec2& p, Sign working1, Sign working2,
                         const Vec2& omega, State& out);

// Every field finite, loop closed within kStateClosureTol, velocities consistent with it.
constexpr double kStateClosureTol = 1e-9;  // m
Check checkState(const Model& m, const State& s);

// One macro step of m.dt (t → t + dt, step → step + 1), by the model's integrator. On
// failure (the loop locked with all four bars parallel, a non-finite result, or the
// adaptive step size collapsed) returns ok = false with a static reason and leaves `s`
// unchanged.
struct StepResult {
  bool ok = true;
  const char* reason = "";  // static string, empty when ok
  int substeps = 1;         // accepted substeps (fixed: 1)
  int rejected = 0;         // rejected trial substeps (adaptive)
};
StepResult step(const Model& m, State& s);

// Derived outputs of a state (not used by step; costs about one dynamics evaluation).
struct Outputs {
  double t = 0.0;                // s
  Pose pose;                     // θ, P (through leg 1), B1, B2
  Vec2 theta = Vec2::Zero();     // (θ1, θ2), rad
  Vec2 omega = Vec2::Zero();     // (θ̇1, θ̇2), rad/s
  Vec2 pVelocity = Vec2::Zero(); // dP/dt, m/s
  Vec2 setpoint = Vec2::Zero();  // rad
  Vec2 tau = Vec2::Zero();       // N·m
  Vec2 force = Vec2::Zero();     // N
  double energy = 0.0;           // kinetic energy, J
  double constraintError = 0.0;  // |g(q4)|, m: distance between P via leg 1 and via leg 2
  double detA = 0.0;             // eq. (2)/(10), m²;   0 at a parallel singularity
  double detB = 0.0;             // m⁴/rad²;            0 at a serial singularity
  Branch branch;                 // labels of `pose` (kinematics.hpp)
  ControlStatus control;         // the controller's limits active at this state (control.hpp)
};
Outputs observe(const Model& m, const State& s);

// Event setters, applied between steps. Each validates first; on failure the state (and
// model) are unchanged and the message says why. They keep s.tau current.
Check setSetpoint(const Model& m, State& s, const Vec2& setpoint);  // finite, |θd| ≤ kMaxSetpoint, FK-reachable
Check setForce(const Model& m, State& s, const Vec2& force);        // finite, |fi| ≤ kMaxForce
Check setControl(Model& m, State& s, const ControlParams& c);       // checkControl + checkModel
Check setDynamics(Model& m, State& s, const DynamicsParams& p);     // checkDynamics + checkModel

}  // namespace fivebar
