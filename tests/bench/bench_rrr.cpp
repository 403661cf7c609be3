// 3-RRR benchmarks (issue 15): the singularity slices recomputed per change (the workspace
// slice as φ changes, the joint slice as θ3 changes; target ≤ 4 ms native each), and FK with
// every assembly mode. Times are thread CPU time (best of 5 batches), so a loaded machine's
// waiting does not count; the same-run baseline is the five-bar's loci recomputation, the
// cost the UI already pays per Design change.
#include "bench.hpp"

#include "fivebar/loci.hpp"
#include "fivebar/rrr/simulation.hpp"
#include "fivebar/rrr/slices.hpp"
#include "fivebar/simulation.hpp"

#include <chrono>
#include <ctime>

using fivebar::bench::Figure;

namespace {

constexpr double kSliceTargetMs = 4.0;  // native, per change (issue 15)

double cpuSeconds() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0)  // no thread clock: wall time
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class F>
double cpuSecondsPerCall(F&& f, long n, int repeats = 5) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = cpuSeconds();
    for (long i = 0; i < n; ++i) f(i);
    const double s = (cpuSeconds() - t0) / static_cast<double>(n);
    if (s < best) best = s;
  }
  return best;
}

double fiveBarLociMs() {
  fivebar::LociSet set;
  return 1e3 * cpuSecondsPerCall(
                   [&](long i) {
                     fivebar::Design d;
                     d.l5 = 0.40 + 0.0001 * static_cast<double>(i % 500);
                     fivebar::computeLoci(d, set);
                     fivebar::bench::keep(set.points.size());
                   },
                   50);
}

Figure sliceFigure(const char* name, double ms, double baseline) {
  Figure f;
  f.name = name;
  f.value = ms;
  f.unit = "ms";
  f.target = kSliceTargetMs;
  f.baselineName = "kin.loci_recompute_ms (cpu)";
  f.baseline = baseline;
  return f;
}

}  // namespace

FIVEBAR_BENCH(bench_rrr_slices) {
  const fivebar::rrr::Design d;
  fivebar::rrr::SliceSet set;
  const double base = fiveBarLociMs();
  // A different φ (θ3) every call, as when the platform is rotated (leg 3 turned).
  const double ws = 1e3 * cpuSecondsPerCall(
                              [&](long i) {
                                fivebar::rrr::computeWorkspaceSlice(d, -0.3 + 0.003 * static_cast<double>(i % 200), set);
                                fivebar::bench::keep(set.points.size());
                              },
                              40);
  const double js = 1e3 * cpuSecondsPerCall(
                              [&](long i) {
                                fivebar::rrr::computeJointSlice(d, -2.6 + 0.003 * static_cast<double>(i % 200), set);
                                fivebar::bench::keep(set.points.size());
                              },
                              40);
  return {sliceFigure("rrr.workspace_slice_ms", ws, base), sliceFigure("rrr.joint_slice_ms", js, base)};
}

FIVEBAR_BENCH(bench_rrr_fk) {
  const fivebar::rrr::Design d;
  const fivebar::rrr::InverseSolutions ik = fivebar::rrr::solveInverse(d, fivebar::rrr::Vec3(0.01, 0.02, 0.1));
  const double us = 1e6 * cpuSecondsPerCall(
                              [&](long i) {
                                const auto fk = fivebar::rrr::solveForward(d, ik.pose[static_cast<size_t>(i % ik.count)].q);
                                fivebar::bench::keep(fk.count);
                              },
                              2000);
  Figure f;
  f.name = "rrr.fk_all_modes_us";
  f.value = us;
  f.unit = "us";
  return {f};
}

// Steps per second of the 3-RRR's default (adaptive) integrator under PI-D from rest to a
// setpoint (issue 16: ≥ 5e5 native), thread CPU time; baseline: the five-bar's same-run
// adaptive steps per second on its default PI-D motion.
FIVEBAR_BENCH(bench_rrr_dynamics) {
  namespace r = fivebar::rrr;
  constexpr long kSteps = 20000;
  const r::Model m;
  r::State s0;
  r::initStateFromPose(m, r::Vec3(0.01, -0.005, 0.05), {fivebar::Sign::Plus, fivebar::Sign::Plus, fivebar::Sign::Plus},
                       r::Vec3::Zero(), s0);
  r::setSetpoint(m, s0, s0.setpoint + r::Vec3(0.06, -0.05, 0.04));
  r::State s = s0;
  const double per = cpuSecondsPerCall(
      [&](long i) {
        if (i % kSteps == 0) s = s0;
        r::step(m, s);
        fivebar::bench::keep(s.q);
      },
      kSteps);
  const fivebar::Model fm;
  fivebar::State f0;
  fivebar::initStateFromAngles(fm, fivebar::Vec2(1.2, 2.0), fivebar::Sign::Plus, fivebar::Vec2::Zero(), f0);
  fivebar::setSetpoint(fm, f0, fivebar::Vec2(1.3508, 3.688379128));
  fivebar::State f = f0;
  const double perFive = cpuSecondsPerCall(
      [&](long i) {
        if (i % kSteps == 0) f = f0;
        fivebar::step(fm, f);
        fivebar::bench::keep(f.q);
      },
      kSteps);
  r::Model fixedModel = m;
  fixedModel.integrator = fivebar::Integrator::Fixed;
  s = s0;
  const double perFixed = cpuSecondsPerCall(
      [&](long i) {
        if (i % kSteps == 0) s = s0;
        r::step(fixedModel, s);
        fivebar::bench::keep(s.q);
      },
      kSteps);
  Figure fixedFig;
  fixedFig.name = "rrr.fixed_rk4_steps_per_s";
  fixedFig.value = 1.0 / perFixed;
  fixedFig.unit = "steps/s";
  fixedFig.higherIsBetter = true;
  fixedFig.baselineName = "rrr.steps_per_s (adaptive)";
  fixedFig.baseline = 1.0 / per;
  Figure fig;
  fig.name = "rrr.steps_per_s";
  fig.value = 1.0 / per;
  fig.unit = "steps/s";
  fig.target = 5e5;
  fig.higherIsBetter = true;
  fig.baselineName = "five-bar adaptive steps/s (cpu)";
  fig.baseline = 1.0 / perFive;
  return {fig, fixedFig};
}
