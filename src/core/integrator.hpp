// Private to the core: the integrators behind step() (simulation.hpp) and what they share.
//
//   integrated state x = (q4, q̇4, z) ∈ R¹⁰,  ẋ = f(x) = (q̇4, q̈4(q4, q̇4, τ(x), f), θd − θ)
//   (θd and f are held constant over a macro step; q̈4 from the DAE in dynamics.hpp)
//
//   fixed:    one classical RK4 step of h = dt                           (integrateFixed)
//   adaptive: Dormand–Prince 5(4) substeps (Dormand & Prince 1980; Hairer, Nørsett, Wanner,
//             Solving ODEs I, II.4 and II.5), error-controlled, covering exactly one macro
//             step [t, t + dt]: the last substep is cut to land on t + dt     (integrateAdaptive)
//
//   after every accepted (sub)step the position and velocity projections
//     q ← q − M⁻¹Gᵀ S⁻¹ g(q)  (Newton),   q̇ ← q̇ − M⁻¹Gᵀ S⁻¹ G q̇,   S = G M⁻¹ Gᵀ
//   keep the loop closed at round-off.
#pragma once

#include "dynamics_detail.hpp"
#include "fivebar/simulation.hpp"

namespace fivebar::detail {

// The integrated part of a State.
struct Vars {
  Vec4 q, qd;
  Vec2 z;
};

enum class Outcome { Ok, Locked, LeftLoop, Diverged, StepTooSmall, TooManySubsteps };

// One RK4 step of h = m.dt from v (setpoint/force from s). On Ok, v holds the projected result.
Outcome integrateFixed(const Model& m, const State& s, Vars& v);

// Substeps of Dormand–Prince 5(4) from v over exactly m.dt. hNext: in, the first substep
// to try (≤ 0: dt); out, the step the controller proposes next (≤ dt). On Ok, v holds the
// projected result at t + dt; `substeps` counts the accepted ones, `rejected` the others.
struct AdaptiveStats {
  int substeps = 0;
  int rejected = 0;
};
Outcome integrateAdaptive(const Model& m, const State& s, Vars& v, double& hNext, AdaptiveStats& stats);

}  // namespace fivebar::detail
