// Singularity curves of the 3-RRR as slices of its 3-D spaces (issue 15; the constant-
// orientation workspaces of Bonev and Gosselin's 3-RRR studies), traced as polylines.
//
// Workspace slice at φ: p = (x, y) with the orientation fixed. Leg i reaches iff
//   |l1_i − l2_i| ≤ |p − K_i| ≤ l1_i + l2_i,  K_i = A_i − R(φ) c_i,
// so the workspace is the intersection of three annuli (the same for all 8 working modes)
// and the serial curves (det B = 0, leg i stretched or folded) are exactly the arcs of the
// annuli's circles that lie inside the other two annuli: traced in closed form, every vertex
// on its circle. The parallel curves (det A = 0) differ per working mode (w1, w2, w3): the
// zero set of det A_w(p) (IK in closed form per leg) traced by marching squares on a grid
// over the workspace's bounding box, every vertex refined onto det A = 0 along its grid edge
// (Illinois regula falsi), segments joined into polylines.
//
// Joint slice at θ3: (θ1, θ2). FK is many-valued, so the configuration surface {θ3 fixed} is
// charted by (θ1, ψ) in two families: family 0 with ψ the angle of bar B1C1 (C1 = B1 +
// l2_1 u(ψ), C3 ∈ circle(C1, |c3 − c1|) ∩ circle(B3, l2_3), root σ = ±), family 1 with ψ the
// angle of bar B3C3 (C3 known, C1 ∈ circle(C3, |c3 − c1|) ∩ circle(B1, l2_1)). The root fixes
// φ; then C2 and leg 2's two roots τ = ± give θ2. A family's chart degenerates where its
// circles are tangent (the platform side C1C3 aligned with the other leg's distal bar, not a
// singularity of the robot); each point is traced by the family whose chart is farther from
// that (a larger |sin| of the angle), so no curve stops at a chart edge. On each chart
// (σ, τ), periodic in θ1 and ψ, marching squares traces
//   parallel:  det A = 0
//   serial leg 1: cross(B1 − A1, C1 − B1) = 0,  leg 3: cross(B3 − A3, C3 − B3) = 0,
//   serial leg 2: the discriminant of leg 2's circle intersection = 0 (τ = + meets τ = −),
// each vertex refined onto its zero and mapped to (θ1, θ2) ∈ (−π, π]²; polylines are cut
// where they cross the border of that square. Where the two families hand over, their
// polylines overlap by up to one grid cell. A curve crossing leg 2's serial curve passes from
// chart τ = + to τ = −; the two open ends are bridged through the exact crossing point.
// Known limit: near a cusp of a parallel curve in the (θ1, θ2) plane a traced curve can stop
// short of the tip (by up to ≈ 0.2 rad at the default grid).
#pragma once

#include "fivebar/loci.hpp"
#include "fivebar/rrr/kinematics.hpp"

#include <cstdint>
#include <vector>

namespace fivebar::rrr {

struct SliceCurve {
  LocusKind kind = LocusKind::Serial;
  int leg = 0;                                // serial: 1, 2, 3; parallel: 0
  Alignment alignment = Alignment::Extended;  // workspace serial: leg stretched / folded
  Working working{};                          // workspace parallel: the working modes; else Zero
  bool closed = false;                        // the last vertex repeats the first
  std::uint32_t begin = 0;                    // first vertex in SliceSet::points
  std::uint32_t count = 0;
};

struct SliceSettings {
  int grid = 96;         // cells per side of the marching grid (8 … 2048)
  int arcSamples = 360;  // vertices per full turn of a serial circle (workspace slice)
};

// Output buffers, reused between calls (clear() keeps capacity).
struct SliceSet {
  std::vector<Vec2> points;        // workspace: (x, y) m; joint: (θ1, θ2) rad
  std::vector<SliceCurve> curves;  // index ranges into points
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // workspace: bounding box of the workspace
  // scratch (not part of the result)
  std::vector<double> values;
  std::vector<std::uint8_t> defined;
  std::vector<std::int8_t> signs;
  std::vector<int> edgeCross;
  std::vector<Vec2> crossMapped;
  std::vector<int> adjacency;
  std::vector<std::uint8_t> visited;
  std::vector<Vec2> chain, chartChain, crossChart;
  struct OpenEnd {
    Vec2 chart, mapped;
    int tau = 0;
  };
  std::vector<OpenEnd> ends;
};

// `d` should pass checkDesign (not re-checked here: it costs more than the slice).
void computeWorkspaceSlice(const Design& d, double phi, SliceSet& out, const SliceSettings& s = {});
void computeJointSlice(const Design& d, double theta3, SliceSet& out, const SliceSettings& s = {});

// det A of working mode w at (p, φ), and whether every leg reaches (the workspace slice's
// function, for tests and drawing).
bool workspaceDetA(const Design& d, const Vec2& p, double phi, const Working& w, double& detA);
// The joint-slice chart of family 0: the configuration at (θ1, ψ) on chart (σ, τ), θ3 given.
bool jointChartPose(const Design& d, double theta3, double theta1, double psi, int sigma, int tau, Pose& pose);

}  // namespace fivebar::rrr
