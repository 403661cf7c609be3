// Proximity maps (proximity_map.hpp) against computeKinetostatics at the same configurations,
// the unreachable cells, and the cost per design change (the loci budget: ≤ 2 ms natively).
#include "fivebar/proximity_map.hpp"

#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace fivebar;

namespace {
constexpr double kAgreeTol = 1e-9;  // the map's sines vs the kinetostatics' (float storage: 1e-7 rel)
constexpr double kFloatTol = 1e-6;
constexpr int kCells = 128;
constexpr double kBudgetMs = 2.0;   // issue 13: within the loci budget per design change
constexpr int kRepeats = 20;
}  // namespace

TEST_CASE("proximity map — joint plane: every cell agrees with the kinetostatics of its FK pose") {
  const Design d;
  for (Sign asm_ : {Sign::Plus, Sign::Minus}) {
    ProximityGrid g;
    computeJointProximity(d, asm_, 48, g);
    REQUIRE(g.nx == 48);
    int reachable = 0, unreachable = 0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec2 q((i + 0.5) * kTwoPi / 48, (j + 0.5) * kTwoPi / 48);
        const ForwardSolutions fk = solveForward(d, q);
        if (fk.count == 0) { CHECK(g.at(i, j) < 0.0f); ++unreachable; continue; }
        const int k = fk.count == 2 && asm_ == Sign::Minus ? 1 : 0;
        Kinetostatics kin;
        computeKinetostatics(d, fk.pose[k], kin);
        const double expect = std::fmin(kin.parallelProximity, kin.serialProximityMin);
        CHECK(std::fabs(g.at(i, j) - expect) < kFloatTol + kAgreeTol);
        ++reachable;
      }
    CHECK(reachable > 100);
    CHECK(unreachable > 100);
  }
}

TEST_CASE("proximity map — task plane: every cell agrees with the kinetostatics of its IK pose") {
  const Design d;
  const Sign modes[2] = {Sign::Plus, Sign::Minus};
  for (Sign w1 : modes)
    for (Sign w2 : modes) {
      ProximityGrid g;
      computeTaskProximity(d, w1, w2, Vec2(-0.2, -0.4), Vec2(0.6, 0.4), 40, 40, g);
      int reachable = 0;
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const Vec2 p(-0.2 + (i + 0.5) * 0.02, -0.4 + (j + 0.5) * 0.02);
          const InverseSolutions ik = solveInverse(d, p);
          int k = -1;
          for (int s = 0; s < ik.count; ++s)
            if (ik.working1[s] == w1 && ik.working2[s] == w2) k = s;
          if (ik.count == 0) { CHECK(g.at(i, j) < 0.0f); continue; }
          if (k < 0) continue;  // on a serial singularity: labels Zero, skip
          Kinetostatics kin;
          computeKinetostatics(d, ik.pose[k], kin);
          CHECK(std::fabs(g.at(i, j) - std::fmin(kin.parallelProximity, kin.serialProximityMin)) < kFloatTol);
          ++reachable;
        }
      CHECK(reachable > 200);
    }
}

TEST_CASE("proximity map: both planes at 128 x 128 cost at most 2 ms per design change") {
  const Design d;
  ProximityGrid task, joint;
  computeTaskProximity(d, Sign::Plus, Sign::Plus, Vec2(-0.4, -0.4), Vec2(0.4, 0.4), kCells, kCells, task);
  computeJointProximity(d, Sign::Plus, kCells, joint);  // warm: the grids have their size
  double best = 1e9;
  for (int r = 0; r < kRepeats; ++r) {
    Design dr = d;
    dr.l5 = 0.48 + 1e-4 * r;
    const auto t0 = std::chrono::steady_clock::now();
    computeTaskProximity(dr, Sign::Plus, Sign::Plus, Vec2(-0.4, -0.4), Vec2(0.4, 0.4), kCells, kCells, task);
    computeJointProximity(dr, Sign::Plus, kCells, joint);
    best = std::fmin(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("proximity map, both planes %dx%d: best of %d = %.3f ms\n", kCells, kCells, kRepeats, best);
#ifdef NDEBUG
  CHECK(best <= kBudgetMs);
#endif
}
