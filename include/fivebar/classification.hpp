// The one rule that names a configuration regular / serial / parallel for the student: the
// status line, the proximity meter, the Jacobian tab and the state JSON all read it.
// It uses the scale-free proximities of kinetostatics.hpp (sines of bar angles, in [0, 1]):
//   parallel if  |sin ∠(l2, l3)| ≤ tol,   serial if  min_i |sin ∠(li, distal i)| ≤ tol.
// tol = kSingularProximityTol = 0.01 (≈ 0.57° of bar misalignment). Near a serial singularity
// the sine grows like the square root of the input offset (|Δθ| ≈ 1e-5 rad gives ≈ 6e-3), so a
// robot held at a singular setpoint by the controller reads "serial" while the controller
// still corrects micro-radians. Hysteresis: a label, once on, stays on until its proximity
// exceeds kSingularHysteresis × tol, so round-off and controller ripple never make it flicker.
// (The core's exact test, SingularityTolerances = 1e-9, still decides whether J and J_inv exist.)
#pragma once

#include "fivebar/kinetostatics.hpp"

namespace fivebar {

constexpr double kSingularProximityTol = 1e-2;
constexpr double kSingularHysteresis = 2.0;

// The memory of the rule (whether each label is on); zero-initialised = both off.
struct ClassifierState {
  bool serial = false;
  bool parallel = false;
};

struct Classification {
  SingularityKind kind = SingularityKind::Regular;
  double proximity = 1.0;  // the meter: min of the parallel and serial proximities, [0, 1]
  bool exact = false;      // also singular by the core's exact test (J or J_inv missing)
};

// Updates `state` from the proximities of k and returns the label. A non-finite proximity
// counts as singular (never NaN on screen).
Classification classify(const Kinetostatics& k, ClassifierState& state, double tol = kSingularProximityTol);

}  // namespace fivebar
