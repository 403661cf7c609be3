// 3-RRR singularity slices (rrr/slices.hpp): every traced vertex is on its curve (det A = 0,
// a leg stretched or folded), and the traced curves pass by every sign change a brute-force
// scan finds (workspace slice: det A_w on a fine grid; joint slice: the FK solution count and
// the working modes along fine columns θ1 = const).
#include "fivebar/rrr/slices.hpp"
#include "rrr_fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

using fivebar::kPi;
using fivebar::LocusKind;
using fivebar::Sign;
using fivebar::Mat2;
using fivebar::Vec2;
using namespace fivebar::rrr;
using namespace fivebar::rrr::testing;

namespace {
constexpr double kOnCurveTol = 1e-9;   // |det A| / (|a1||a2||a3|) at a traced parallel vertex
constexpr double kOnCircleTol = 1e-12; // m, serial vertex on its circle
constexpr int kBruteGrid = 400;        // workspace scan: nodes per side
constexpr int kBruteColumns = 24;      // joint scan: columns θ1 = const
constexpr int kBruteRows = 1500;       // joint scan: samples of θ2 per column
constexpr double kWorkspaceMatch = 0.25;  // distance to the traced polyline (chords cut corners), in tracing cells
constexpr double kJointMatch = 0.08;      // rad

double distanceToPolyline(const SliceSet& s, const SliceCurve& c, const Vec2& p) {
  double best = 1e300;
  for (std::uint32_t k = 0; k + 1 < c.count; ++k) {
    const Vec2 a = s.points[c.begin + k], b = s.points[c.begin + k + 1];
    const Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  if (c.count == 1) best = (s.points[c.begin] - p).norm();
  return best;
}

Working workingOfIndex(int w) {
  return {(w >> 2) & 1 ? Sign::Minus : Sign::Plus, (w >> 1) & 1 ? Sign::Minus : Sign::Plus, w & 1 ? Sign::Minus : Sign::Plus};
}
}  // namespace

TEST_CASE("rrr workspace slice: vertices on their curves / the parallel curves against a brute-force sign-change scan") {
  std::mt19937 rng(31);
  long matched = 0, scanned = 0, nearEdge = 0;
  for (int t = 0; t < 6; ++t) {
    const Design d = t < 2 ? Design{} : randomDesign(rng);
    const double phi = t == 0 ? 0.0 : std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    SliceSet s;
    SliceSettings set;
    computeWorkspaceSlice(d, phi, s, set);
    REQUIRE_FALSE(s.curves.empty());
    int serial = 0, parallel = 0;
    const Mat2 R = rotation(phi);
    for (const SliceCurve& c : s.curves) {
      for (std::uint32_t k = 0; k < c.count; ++k) {
        const Vec2 p = s.points[c.begin + k];
        if (c.kind == LocusKind::Serial) {
          const int i = c.leg - 1;
          const double r = c.alignment == fivebar::Alignment::Extended ? d.l1[i] + d.l2[i] : std::fabs(d.l1[i] - d.l2[i]);
          CHECK(std::fabs((p + R * d.platform[i] - d.base[i]).norm() - r) < kOnCircleTol);
        } else {
          const InverseSolutions ik = solveInverse(d, Vec3(p.x(), p.y(), phi));
          for (int m = 0; m < ik.count; ++m) {
            if (ik.working[m] != c.working) continue;
            const VelocityMatrices vm = computeVelocityMatrices(d, ik.pose[m]);
            CHECK(std::fabs(vm.detA) / (vm.A.row(0).norm() * vm.A.row(1).norm() * vm.A.row(2).norm()) < kOnCurveTol);
          }
        }
      }
      (c.kind == LocusKind::Serial ? serial : parallel)++;
    }
    CHECK(serial >= 3);
    if (t == 0) {  // the default design at φ = 0 shows both kinds, parallel curves in every working mode
      for (int w = 0; w < 8; ++w) {
        int n = 0;
        for (const SliceCurve& c : s.curves) n += c.kind == LocusKind::Parallel && c.working == workingOfIndex(w) ? 1 : 0;
        CHECK(n >= 1);
      }
    }
    // Brute force: sign changes of det A_w between neighbours of a fine grid.
    const Vec2 lo = s.lo, hi = s.hi;
    const double cell = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / set.grid;
    for (int w = 0; w < 8; ++w) {
      const Working wm = workingOfIndex(w);
      std::vector<double> val(static_cast<size_t>(kBruteGrid * kBruteGrid));
      std::vector<char> ok(val.size(), 0);
      auto at = [&](int i, int j) { return Vec2(lo.x() + (hi.x() - lo.x()) * i / (kBruteGrid - 1.0), lo.y() + (hi.y() - lo.y()) * j / (kBruteGrid - 1.0)); };
      for (int j = 0; j < kBruteGrid; ++j)
        for (int i = 0; i < kBruteGrid; ++i) {
          double v = 0;
          ok[static_cast<size_t>(i + kBruteGrid * j)] = workspaceDetA(d, at(i, j), phi, wm, v);
          val[static_cast<size_t>(i + kBruteGrid * j)] = v;
        }
      // distance to the workspace boundary (any annulus circle)
      auto edgeDistance = [&](const Vec2& p) {
        double e = 1e300;
        for (int i = 0; i < 3; ++i) {
          const double r = (p + R * d.platform[i] - d.base[i]).norm();
          e = std::min({e, std::fabs(r - d.l1[i] - d.l2[i]), std::fabs(r - std::fabs(d.l1[i] - d.l2[i]))});
        }
        return e;
      };
      for (int j = 0; j < kBruteGrid; ++j)
        for (int i = 0; i + 1 < kBruteGrid; ++i)
          for (int dir = 0; dir < 2; ++dir) {
            const int i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
            if (j2 >= kBruteGrid) continue;
            const size_t a = static_cast<size_t>(i + kBruteGrid * j), b = static_cast<size_t>(i2 + kBruteGrid * j2);
            if (!ok[a] || !ok[b] || (val[a] > 0) == (val[b] > 0)) continue;
            // bisect the brute-force crossing
            Vec2 pa = at(i, j), pb = at(i2, j2);
            double fa = val[a];
            for (int it = 0; it < 50; ++it) {
              const Vec2 m = 0.5 * (pa + pb);
              double fm = 0;
              if (!workspaceDetA(d, m, phi, wm, fm)) break;
              if ((fm > 0) == (fa > 0)) { pa = m; fa = fm; } else { pb = m; }
            }
            if (edgeDistance(pa) < 1.5 * cell) { ++nearEdge; continue; }  // curves stop one cell short of the edge
            ++scanned;
            double best = 1e300;
            for (const SliceCurve& c : s.curves)
              if (c.kind == LocusKind::Parallel && c.working == wm) best = std::min(best, distanceToPolyline(s, c, pa));
            if (best < kWorkspaceMatch * cell) ++matched;
            else FAIL_CHECK("brute-force crossing at (" << pa.x() << ", " << pa.y() << "), w = " << w << ", is " << best / cell << " cells from the traced curve");
          }
    }
  }
  std::printf("rrr workspace slice: %ld brute-force crossings, %ld matched by a traced curve (%ld within 1.5 cells of the edge not checked)\n",
              scanned, matched, nearEdge);
  CHECK(matched == scanned);
}

TEST_CASE("rrr joint slice: vertices on their curves / parallel curves where the FK count changes / serial curves where a working mode flips") {
  std::mt19937 rng(41);
  long parScanned = 0, parMatched = 0, serScanned = 0, serMatched = 0;
  double worstMiss = 0.0;  // rad, the farthest a brute-force point lies from its traced curve
  for (int t = 0; t < 3; ++t) {
    const Design d = t == 0 ? Design{} : randomDesign(rng);
    Working w;
    const Pose home = randomPose(d, rng, &w);
    const double theta3 = home.q(2);
    SliceSet s;
    computeJointSlice(d, theta3, s);
    REQUIRE_FALSE(s.curves.empty());
    // Every vertex: some FK solution of (θ1, θ2, θ3) is singular of the curve's kind.
    for (const SliceCurve& c : s.curves)
      for (std::uint32_t k = 0; k < c.count; ++k) {
        const Vec2 q = s.points[c.begin + k];
        const ForwardSolutions fk = solveForward(d, Vec3(q.x(), q.y(), theta3));
        double best = 1e300;
        for (int m = 0; m < fk.count; ++m) {
          const VelocityMatrices vm = computeVelocityMatrices(d, fk.pose[m]);
          if (c.kind == LocusKind::Parallel) {
            best = std::min(best, std::fabs(vm.detA) / (vm.A.row(0).norm() * vm.A.row(1).norm() * vm.A.row(2).norm()));
          } else {
            const int i = c.leg - 1;
            best = std::min(best, std::fabs(vm.B(i, i)) / (2.0 * d.l1[i] * d.l2[i]));
          }
        }
        // At a parallel vertex two FK solutions merge: FK may return one (merged) or two
        // within kForwardMergeTol, whose det A are tiny either way.
        CHECK(best < (c.kind == LocusKind::Parallel ? 1e-5 : 1e-7));
      }
    // Brute force along columns θ1 = const.
    for (int col = 0; col < kBruteColumns; ++col) {
      const double t1 = -kPi + kPi * 2.0 * (col + 0.37) / kBruteColumns;
      ForwardSolutions prev = solveForward(d, Vec3(t1, -kPi, theta3));
      for (int r = 1; r <= kBruteRows; ++r) {
        const double t2 = -kPi + 2.0 * kPi * r / kBruteRows;
        const ForwardSolutions cur = solveForward(d, Vec3(t1, t2, theta3));
        const Vec2 mid(t1, t2 - kPi / kBruteRows);
        if (cur.count != prev.count) {
          ++parScanned;
          double best = 1e300;
          for (const SliceCurve& c : s.curves)
            if (c.kind == LocusKind::Parallel) best = std::min(best, distanceToPolyline(s, c, mid));
          if (best < kJointMatch) ++parMatched;
          worstMiss = std::max(worstMiss, best);
        } else {
          // Same count: pair the solutions in order of nearness; a working mode that flips
          // between neighbours is a serial crossing of that leg.
          for (int m = 0; m < cur.count; ++m) {
            int nb = -1;
            double g = 1e300;
            for (int n = 0; n < prev.count; ++n) {
              const double gg = poseGap(prev.pose[n].x, cur.pose[m].x, 0.05);
              if (gg < g) { g = gg; nb = n; }
            }
            if (nb < 0 || g > 0.02) continue;
            for (int i = 0; i < 3; ++i) {
              if (cur.working[m][i] == prev.working[nb][i] || cur.working[m][i] == Sign::Zero || prev.working[nb][i] == Sign::Zero) continue;
              ++serScanned;
              double best = 1e300;
              for (const SliceCurve& c : s.curves)
                if (c.kind == LocusKind::Serial && c.leg == i + 1) best = std::min(best, distanceToPolyline(s, c, mid));
              if (best < kJointMatch) ++serMatched;
              worstMiss = std::max(worstMiss, best);
            }
          }
        }
        prev = cur;
      }
    }
  }
  std::printf("rrr joint slice: parallel: %ld brute-force changes of the FK count, %ld matched; serial: %ld "
              "working-mode flips, %ld matched (within %.2f rad; farthest %.3f rad)\n",
              parScanned, parMatched, serScanned, serMatched, kJointMatch, worstMiss);
  CHECK(worstMiss < 2.5 * kJointMatch);  // no curve is missing: the few misses are near ones
  CHECK(parScanned > 20);
  CHECK(serScanned > 20);
  // Curves stop within one chart cell of a chart's edge (see slices.hpp): allow those few.
  CHECK(parMatched >= parScanned * 97 / 100);
  CHECK(serMatched >= serScanned * 97 / 100);
}
