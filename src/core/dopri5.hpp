// Private to the core: the Dormand–Prince 5(4) pair and its step-size control, shared by the
// integrators of both robots (integrator.cpp for the five-bar, rrr_integrator.cpp for the
// 3-RRR), so each fact — the tableau, the error norm, the controller — has one owner.
//
//   stages k1…k7 with k7 = f(x₁) (Hairer–Nørsett–Wanner, Solving ODEs I, table 5.2); the
//   5th-order x₁ = x₀ + h Σ bᵢkᵢ is kept (local extrapolation); ε = h Σ eᵢkᵢ, eᵢ = bᵢ − b̂ᵢ;
//     err = maxᵢ |εᵢ| / (tol · max(1, |x₀ᵢ|, |x₁ᵢ|))          (mixed abs./rel., max norm)
//   accepted when err ≤ 1; next h ← h · min(5, max(0.2, 0.9 · err^(−1/5))), h ≤ dt.
// A macro step [t, t + dt] is covered exactly: the last substep is cut (or stretched by at
// most 1 %), so runs stay on the grid t = n·dt where events apply.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fivebar::detail::dopri5 {

constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.2;
constexpr double kStretch = 1.01;              // a substep within 1 % of the end takes it all
constexpr int kMaxSubsteps = 200000;           // per macro step (accepted + rejected)
constexpr double kMinSubstepFraction = 1e-10;  // of dt: below this the step fails

constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5.0, 0, 0, 0, 0, 0},
    {3.0 / 40.0, 9.0 / 40.0, 0, 0, 0, 0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0, 0, 0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0, 0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
// e = b − b̂ (b is the last row of kA, b̂ the 4th-order weights).
constexpr double kE[7] = {71.0 / 57600.0,    0.0,         -71.0 / 16695.0, 71.0 / 1920.0,
                          -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

// std::fmax's result (a NaN argument is ignored), inlined: g++ calls libm's fmax for it
// without -ffinite-math-only, 60 calls per substep in the error norm.
inline double fmaxInline(double a, double b) { return (a != a || b > a) ? b : a; }

// One component of the error norm.
inline double scaled(double e, double a, double b, double tol) {
  return std::fabs(e) / (tol * fmaxInline(1.0, fmaxInline(std::fabs(a), std::fabs(b))));
}

// The controller's factor for the next size: 0.9 · err^(−1/5), bounded; err = 0 grows most.
inline double growth(double err) {
  return err > 0.0 ? std::fmin(kMaxGrowth, std::fmax(kMaxShrink, kSafety * std::pow(err, -0.2))) : kMaxGrowth;
}

enum class Result { Ok, Failed, StepTooSmall, TooManySubsteps };

struct Stats {
  int substeps = 0;
  int rejected = 0;
};

// A macro step of exactly dt from x by DOPRI5 substeps, for a system with
//   bool begin(const X& x0, X& k0)        fresh evaluation at a substep's start (false: failed)
//   bool stage(const X& x, X& k)          a later stage, within the substep (false: failed)
//   int  project(X& x1)                   0 ok; 1 too far for the projection (shrink and
//                                         retry); 2 failed for good
// hNext: in, the first size to try (≤ 0: dt); out, the size proposed next (≤ dt).
template <int N, class System>
Result macroStep(System& sys, Eigen::Matrix<double, N, 1>& x, double dt, double tol, double& hNext,
                 Stats& stats) {
  using X = Eigen::Matrix<double, N, 1>;
  const double hMin = kMinSubstepFraction * dt;
  double h = hNext > 0.0 ? std::fmin(hNext, dt) : dt;
  double done = 0.0;
  X k[7];
  bool fresh = false;
  bool rejectedLast = false;
  while (true) {
    if (stats.substeps + stats.rejected >= kMaxSubsteps) return Result::TooManySubsteps;
    if (!fresh) {
      if (!sys.begin(x, k[0])) return Result::Failed;
      fresh = true;
    }
    const double left = dt - done;
    const bool last = h * kStretch >= left;
    const double hs = last ? left : h;
    X x1;
    for (int i = 1; i < 7; ++i) {
      X xi = x;
      for (int j = 0; j < i; ++j)
        if (kA[i][j] != 0.0) xi += (hs * kA[i][j]) * k[j];
      if (!sys.stage(xi, k[i])) return Result::Failed;
      if (i == 6) x1 = xi;
    }
    X e = X::Zero();
    for (int j = 0; j < 7; ++j)
      if (kE[j] != 0.0) e += (hs * kE[j]) * k[j];
    double err = 0.0;
    for (int i = 0; i < N; ++i) err = fmaxInline(err, scaled(e[i], x[i], x1[i], tol));
    if (!(err == err)) err = std::numeric_limits<double>::infinity();  // NaN: reject, shrink
    const double fac = growth(err);
    if (err <= 1.0) {
      const int pr = sys.project(x1);
      if (pr == 1) {
        ++stats.rejected;
        h = kMaxShrink * hs;
        rejectedLast = true;
        if (h < hMin) return Result::Failed;
        continue;
      }
      if (pr != 0) return Result::Failed;
      ++stats.substeps;
      x = x1;
      fresh = false;
      const double grown = (rejectedLast ? std::fmin(1.0, fac) : fac) * hs;
      rejectedLast = false;
      if (last) {
        hNext = std::fmin(dt, hs < h ? std::fmax(grown, h) : grown);
        return Result::Ok;
      }
      done += hs;
      h = std::fmin(dt, grown);
    } else {
      ++stats.rejected;
      rejectedLast = true;
      h = fac * hs;
      if (h < hMin) return Result::StepTooSmall;
    }
  }
}

}  // namespace fivebar::detail::dopri5
