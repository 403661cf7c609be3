// Exact points of one singularity locus branch, and where a setpoint lies relative to the loci.
// A branch of the joint-plane loci (loci.hpp) is fixed by (kind, leg, alignment, root): on the
// vertical θ1 = const it has at most one point, the root σ of a circle–circle intersection
// (findSingularTheta2, closed form):
//   serial leg 1:  P = (l1 ± l2) u(θ1), B2 ∈ circle(A2, l4) ∩ circle(P, l3)       (det B = 0, B11 = 0)
//   serial leg 2:  P ∈ circle(A2, |l4 ± l3|) ∩ circle(B1, l2)                      (B22 = 0)
//   parallel:      B2 ∈ circle(A2, l4) ∩ circle(B1, l2 + l3 | |l2 − l3|)           (det A = 0)
// so θ2 is exact to round-off for any θ1. A setpoint is "on" a locus when its θ2d is that θ2
// to kOnLocusTol (rad); otherwise it is free.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/loci.hpp"

namespace fivebar {

struct LocusBranch {
  LocusKind kind = LocusKind::Serial;
  int leg = 1;  // serial: 1 or 2; parallel: 0
  Alignment alignment = Alignment::Extended;
  int root = 1;  // +1 / −1, as SingularSetpoint::root
};
bool operator==(const LocusBranch& a, const LocusBranch& b);

// θ2 ∈ [0, 2π) of branch b at θ1; false when the branch does not cross this vertical.
bool locusPointAt(const Design& d, double theta1, const LocusBranch& b, double& theta2);

// The branch of `kind` (and, for serial, `leg`; leg 0 = either; and `alignment` unless null)
// whose point on the vertical θ1 = q.x() is nearest to q.y() (angles compared modulo 2π).
// theta2 is unwrapped next to q.y().
bool nearestLocusBranch(const Design& d, const Vec2& q, LocusKind kind, int leg, LocusBranch& out,
                        double& theta2, const Alignment* alignment = nullptr);

// A setpoint this close (rad, in θ2 at its θ1) to a locus point counts as on the locus: far
// below what a click or a typed number with 6 decimals gives, far above round-off (1e-15).
constexpr double kOnLocusTol = 1e-9;

enum class SetpointSource : std::uint8_t { Free, Serial, Parallel };
const char* setpointSourceName(SetpointSource s);  // "free", "serial", "parallel"

struct SetpointPlace {
  SetpointSource source = SetpointSource::Free;
  LocusBranch branch;      // valid unless Free
  double offset = 0.0;     // rad: θ2d minus the nearest locus point's θ2 (any branch)
  bool assemblable = false;  // forward kinematics has a solution at θd
  double detA = 0.0, detB = 0.0;  // at θd in `assembly` (0 when not assemblable)
  double proximity = 1.0;  // min of the scale-free proximities at θd (kinetostatics.hpp)
};
// Where θd lies: on which locus (serial takes precedence when both), and the residual
// determinants of the configuration θd in assembly mode `assembly` (or the other when only one).
SetpointPlace locateSetpoint(const Design& d, const Vec2& thetaD, Sign assembly);

}  // namespace fivebar
