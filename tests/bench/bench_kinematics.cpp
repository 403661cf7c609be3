// Kinematics benchmarks: loci + workspace recomputation per design (the Design tab drags it
// live), FK + IK + Jacobians + ellipses per configuration, closed-form 2×2 SVD vs JacobiSVD.
#include "bench.hpp"

#include "fivebar/continuation.hpp"
#include "fivebar/ellipses.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/loci.hpp"
#include "fivebar/statics.hpp"
#include "fivebar/svd2.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <vector>

using namespace fivebar;
using fivebar::bench::Figure;

namespace {
Figure figure(const char* name, double value, const char* unit, double target = 0.0) {
  Figure f;
  f.name = name;
  f.value = value;
  f.unit = unit;
  f.target = target;
  return f;
}

constexpr double kLociTargetMs = 2.0;      // native, issue 3
constexpr double kPerConfigTargetUs = 1.0; // native, issue 3

std::vector<Vec2> sampleInputs(int n) {
  std::vector<Vec2> q(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) q[i] = Vec2(0.3 + 1.5 * std::fmod(i * 0.6180339887, 1.0),
                                          2.2 + 1.4 * std::fmod(i * 0.7548776662, 1.0));
  return q;
}
}  // namespace

FIVEBAR_BENCH(bench_kin_loci) {
  LociSet set;
  const LociSettings settings;  // the UI default resolution
  // Dragging l5 in the Design tab: a different design every call.
  const double s = fivebar::bench::secondsPerCall(
      [&](long i) {
        Design d;
        d.l5 = 0.40 + 0.0001 * static_cast<double>(i % 500);
        computeLoci(d, set, settings);
        fivebar::bench::keep(set.points.size());
      },
      200);
  Figure f = figure("kin.loci_recompute_ms", s * 1e3, "ms", kLociTargetMs);
  Figure n = figure("kin.loci_vertices", static_cast<double>(set.points.size()), "points");
  return {f, n};
}

FIVEBAR_BENCH(bench_kin_per_config) {
  const Design d;
  const std::vector<Vec2> qs = sampleInputs(1024);
  const double s = fivebar::bench::secondsPerCall(
      [&](long i) {
        const ForwardSolutions fk = solveForward(d, qs[static_cast<std::size_t>(i) & 1023]);
        if (fk.count == 0) return;
        const InverseSolutions ik = solveInverse(d, fk.pose[0].p);
        Kinetostatics k;
        computeKinetostatics(d, fk.pose[0], k);
        Ellipses e;
        computeEllipses(k, e);
        fivebar::bench::keep(ik.count);
        fivebar::bench::keep(e.xdot.major.length);
      },
      200000);
  const double sStat = fivebar::bench::secondsPerCall(
      [&](long i) {
        const ForwardSolutions fk = solveForward(d, qs[static_cast<std::size_t>(i) & 1023]);
        if (fk.count == 0) return;
        Kinetostatics k;
        computeKinetostatics(d, fk.pose[0], k);
        StaticsResult st;
        solveStatics(k, Vec2(1.0, -2.0), st);
        fivebar::bench::keep(st.tau);
      },
      200000);
  // A mouse drag: one small step (≈ 0.01 rad, one substep) per frame around a loop.
  Pose cur = solveForward(d, Vec2(1.2, 2.6)).pose[0];
  Branch br = branchOf(d, cur);
  const double sStep = fivebar::bench::secondsPerCall(
      [&](long i) {
        const double t = 0.01 * static_cast<double>(i % 628);
        KinematicStep r;
        continueForward(d, cur, br, Vec2(1.2 + 0.2 * std::cos(t), 2.6 + 0.2 * std::sin(t)), r);
        if (r.status != StepStatus::Unreachable) { cur = r.pose; br = r.branch; }
        fivebar::bench::keep(r.pose);
      },
      20000);
  return {figure("kin.fk_ik_jac_ellipses_us", s * 1e6, "us", kPerConfigTargetUs),
          figure("kin.fk_jac_statics_us", sStat * 1e6, "us", kPerConfigTargetUs),
          figure("kin.continue_forward_us", sStep * 1e6, "us")};
}

FIVEBAR_BENCH(bench_kin_svd) {
  std::vector<Mat2> ms(1024);
  for (int i = 0; i < 1024; ++i)
    ms[i] << std::sin(i * 1.1), std::cos(i * 0.7), std::sin(i * 0.3 + 1.0), std::cos(i * 1.9);
  const double ours = fivebar::bench::secondsPerCall(
      [&](long i) {
        const Svd2 s = computeSvd2(ms[static_cast<std::size_t>(i) & 1023]);
        fivebar::bench::keep(s);
      },
      1000000);
  const double eigen = fivebar::bench::secondsPerCall(
      [&](long i) {
        const Eigen::JacobiSVD<Mat2> s(ms[static_cast<std::size_t>(i) & 1023],
                                       Eigen::ComputeFullU | Eigen::ComputeFullV);
        fivebar::bench::keep(s.singularValues());
      },
      200000);
  Figure f = figure("kin.svd2_closed_form_ns", ours * 1e9, "ns", 100.0);
  f.baselineName = "kin.svd2_jacobi_ns";
  f.baseline = eigen * 1e9;
  return {f};
}
