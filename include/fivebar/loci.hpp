// Singularity loci of the five-bar as traced polylines, paper Section II-C, eqs. (9), (10).
// Each locus is the intersection of a fixed circle with a circle whose centre turns with one
// input angle t, so it is parametrised analytically by t:
//   serial, leg 1 (det B = 0, B11 = 0): t = θ1, P = (l1 ± l2) u(θ1) (extended / folded),
//       B2 ∈ circle(A2, l4) ∩ circle(P, l3)               → θ2 (two roots)
//   serial, leg 2 (B22 = 0):            t = θ2, P = A2 + (l4 ± l3) u(θ2),
//       B1 ∈ circle(A1, l1) ∩ circle(P, l2)               → θ1 (two roots)
//   parallel (det A = 0, bars l2, l3 aligned): t = θ1,
//       B2 ∈ circle(A2, l4) ∩ circle(B1, l2 + l3 | |l2 − l3|) → θ2 (two roots), P on the line B1B2.
// The centre distance obeys D²(t) = α + β cos(t − ω), so the t-intervals where roots exist
// and their ends (the turning points, where the discriminant vanishes and the two roots
// meet) are found in closed form; samples cluster at the ends (cosine spacing), and the
// two roots are joined there into one closed loop.
//
// Joint plane (θ1, θ2): loops are cut where they cross the domain border, so every polyline is
// closed or ends on the border. Serial curves are also cut where the assembly mode changes
// (only at points that are also parallel-singular), so each carries one assembly label.
// Workspace plane (x, y): the reachable set of P is annulus(A1; |l1−l2|, l1+l2) ∩
// annulus(A2; |l4−l3|, l4+l3), the same for all four working modes; its boundary is
// exactly the serial locus (a leg at full extension or fold), emitted as Serial curves with
// boundary = true (one arc per circle piece, both working modes of the other leg).
// The parallel loci in the workspace plane differ per working mode (w1, w2): they are
// cut where a working label changes and tagged with it.
//
// Every vertex is evaluated on the locus (det = 0 to rounding), never interpolated.
// Degenerate designs: l1 = l2 makes the folded serial locus of leg 1 the single point A1
// (isolated in the workspace, θ2 = const lines in the joint plane); l2 = l3 makes the folded
// parallel locus isolated points of the joint plane (B1 = B2, where P is indeterminate);
// isolated points are polylines with count 1 and isolated = true (not drawn in the workspace).
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace fivebar {

enum class LocusKind : std::uint8_t { Serial, Parallel };
enum class Alignment : std::uint8_t { Extended, Folded };  // serial: leg straight / folded;
                                                           // parallel: |B1B2| = l2+l3 / |l2−l3|
enum class LociPlane : std::uint8_t { Joint, Workspace };
enum class JointDomain : std::uint8_t { ZeroToTwoPi, MinusPiToPi };  // [0,2π)² or [−π,π)²

struct LocusCurve {
  LociPlane plane = LociPlane::Joint;
  LocusKind kind = LocusKind::Serial;
  int leg = 0;                 // serial: 1 or 2; parallel: 0
  Alignment alignment = Alignment::Extended;
  Sign assembly = Sign::Zero;  // joint serial: assembly mode of all its points; else Zero
  Sign working1 = Sign::Zero;  // workspace parallel: working modes of all its points;
  Sign working2 = Sign::Zero;  //   Zero = not constant along the curve / not applicable
  bool closed = false;         // last vertex repeats the first
  bool isolated = false;       // a single point (count == 1)
  bool boundary = false;       // workspace serial: part of the workspace boundary
  std::uint32_t begin = 0;     // first vertex in LociSet::points
  std::uint32_t count = 0;
};

struct LociSettings {
  int samplesPerTurn = 360;  // vertices per 2π of the parameter (≥ 8 per interval); the UI default
  JointDomain domain = JointDomain::ZeroToTwoPi;
};

// Output buffers, reused between calls (clear() keeps capacity: no allocation churn while
// the Design tab is dragged).
struct LociSet {
  std::vector<Vec2> points;        // joint: (θ1, θ2) rad; workspace: (x, y) m
  std::vector<LocusCurve> curves;  // index ranges into points
  // scratch, reused (not part of the result)
  std::vector<Vec2> scratchPoints;
  std::vector<LocusCurve> scratchCurves;
  std::vector<double> scratchT;
  std::vector<std::int8_t> scratchRoot;
  std::vector<Vec2> scratchQ, scratchP;
  std::vector<Branch> scratchLabels;
};

// Both planes, both kinds, all branches for one design. `d` must pass checkDesign
// (otherwise the set is left empty).
void computeLoci(const Design& d, LociSet& out, const LociSettings& settings = {});

// Exact singular setpoints on the vertical line θ1 = const of the joint plane.
struct SingularSetpoint {
  double theta2 = 0.0;  // rad, in [0, 2π)
  LocusKind kind = LocusKind::Serial;
  int leg = 0;          // serial: 1 or 2
  Alignment alignment = Alignment::Extended;
  int root = 0;         // +1 / −1: which of the two circle intersections; +1 = left of the
                        // directed line A2→P (serial leg 1), A2→B1 (serial leg 2, parallel)
  Pose pose;            // the singular configuration, q = (θ1, θ2)
  Branch labels;        // branchOf(pose): the singular label is Zero
};
struct SingularSetpoints {
  int count = 0;
  std::array<SingularSetpoint, 12> item{};  // 3 loci kinds × 2 alignments × 2 roots
};
// All θ2 with (θ1, θ2) singular, closed form (no iteration); sorted by θ2.
void findSingularTheta2(const Design& d, double theta1, SingularSetpoints& out);

// Convenience: the θ2 of one locus nearest to `near` (rad); false when this locus does not
// cross θ1. Serial: leg 1 or 2; parallel: leg 0.
bool singularTheta2(const Design& d, double theta1, LocusKind kind, int leg, Alignment alignment,
                    double near, double& theta2);

}  // namespace fivebar
