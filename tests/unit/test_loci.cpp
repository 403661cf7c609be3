// Singularity loci (loci.hpp) against a dense brute-force sign-change scan, at the paper's
// design and at 20 random valid designs, in both joint domains; exact singular setpoints.
#include "fivebar/loci.hpp"

#include "fivebar/kinetostatics.hpp"
#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kOnCurveTol = 1e-9;   // proximity (a sine: det relative to its scale) at vertices
constexpr int kScanJoint = 240;        // brute-force grid per axis, joint plane
constexpr int kScanWork = 240;         // brute-force grid per axis, workspace plane
constexpr double kNearFactor = 1.5;    // a sign change must lie within this many grid steps of a curve
constexpr double kJoinTol = 1e-9;      // endpoints that must coincide (rad or m)
// Where a parallel curve meets a serial one (a label split point), rebuilding the pose from
// P alone goes through a near-tangent circle intersection that keeps only half the digits:
// there the check uses this looser bound (the vertex itself is exact).
constexpr double kJunctionTol = 1e-6;
constexpr double kJunctionProximity = 1e-4;
constexpr double kIndeterminateRadius = 1e-9;  // m: P this close to Ai with li = l_distal  // serial proximity below which a vertex is a junction
constexpr int kRandomDesigns = 20;

double distToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0.0 ? std::fmin(1.0, std::fmax(0.0, (p - a).dot(ab) / L2)) : 0.0;
  return (a + t * ab - p).norm();
}

template <class Pred>
double distToCurves(const LociSet& L, const Vec2& p, Pred match) {
  double best = std::numeric_limits<double>::infinity();
  for (const LocusCurve& c : L.curves) {
    if (!match(c)) continue;
    for (std::uint32_t i = c.begin; i + 1 < c.begin + c.count; ++i)
      best = std::fmin(best, distToSegment(p, L.points[i], L.points[i + 1]));
    if (c.count == 1) best = std::fmin(best, (L.points[c.begin] - p).norm());
  }
  return best;
}

// Every vertex is singular of its kind (reconstructing the configuration by FK / IK).
void checkVerticesOnLoci(const Design& d, const LociSet& L) {
  for (const LocusCurve& c : L.curves) {
    if (c.isolated) continue;
    for (std::uint32_t i = c.begin; i < c.begin + c.count; ++i) {
      const Vec2 v = L.points[i];
      double best = 1.0;
      if (c.plane == LociPlane::Joint) {
        // Exact criterion on q alone: the straight leg / aligned bars close the loop.
        const Vec2 b1 = jointB1(d, v.x()), b2 = jointB2(d, v.y());
        const bool ext = c.alignment == Alignment::Extended;
        double gap = 0.0;
        if (c.kind == LocusKind::Parallel) {
          const double want = ext ? d.l2 + d.l3 : std::fabs(d.l2 - d.l3);
          gap = std::fabs((b1 - b2).norm() - want) / (d.l2 + d.l3);
        } else if (c.leg == 1) {
          const Vec2 p = (ext ? d.l1 + d.l2 : d.l1 - d.l2) * unit(v.x());
          gap = std::fabs((p - b2).norm() - d.l3) / d.l3;
        } else {
          const Vec2 p = Vec2(d.l5, 0.0) + (ext ? d.l4 + d.l3 : d.l4 - d.l3) * unit(v.y());
          gap = std::fabs((p - b1).norm() - d.l2) / d.l2;
        }
        CHECK(gap <= kOnCurveTol);
        // det = 0 at the configuration rebuilt by FK (not at junctions, where FK is a fold).
        const ForwardSolutions fk = solveForward(d, v);
        for (int k = 0; k < fk.count; ++k) {
          Kinetostatics ks;
          computeKinetostatics(d, fk.pose[k], ks);
          double prox = c.kind == LocusKind::Parallel ? ks.parallelProximity : ks.serialProximity[c.leg - 1];
          if (c.kind == LocusKind::Serial && (fk.count == 1 || ks.parallelProximity < kJunctionProximity))
            prox = 0.0;
          best = std::fmin(best, prox);
        }
      } else {
        const InverseSolutions ik = solveInverse(d, v);
        // P at Ai with equal bars of leg i: θi is free (Reach::Indeterminate), nothing to rebuild.
        const bool atA1 = std::fabs(d.l1 - d.l2) < 1e-12 && v.norm() < kIndeterminateRadius;
        const bool atA2 = std::fabs(d.l4 - d.l3) < 1e-12 && (v - Vec2(d.l5, 0)).norm() < kIndeterminateRadius;
        if (ik.reach.why == Reach::Indeterminate || atA1 || atA2) continue;
        auto fits = [](Sign want, Sign have) { return want == Sign::Zero || have == Sign::Zero || want == have; };
        for (int k = 0; k < ik.count; ++k) {
          if (c.kind == LocusKind::Parallel && (!fits(c.working1, ik.working1[k]) || !fits(c.working2, ik.working2[k])))
            continue;
          Kinetostatics ks;
          computeKinetostatics(d, ik.pose[k], ks);
          double prox = c.kind == LocusKind::Parallel ? ks.parallelProximity : ks.serialProximity[c.leg - 1];
          if (c.kind == LocusKind::Parallel && ks.serialProximityMin < kJunctionProximity)
            prox = prox <= kJunctionTol ? 0.0 : prox;
          best = std::fmin(best, prox);
        }
      }
      INFO("plane " << int(c.plane) << " kind " << int(c.kind) << " leg " << c.leg << " vertex "
                    << v.transpose());
      CHECK(best <= kOnCurveTol);
    }
  }
}

// Closed, or each end on the domain border, or shared with another curve's end (a label split
// or, in the workspace, a corner where two boundary arcs meet).
void checkEnds(const LociSet& L, double lo) {
  auto onBorder = [&](const Vec2& p) {
    for (int c = 0; c < 2; ++c)
      if (std::fabs(p[c] - lo) < kJoinTol || std::fabs(p[c] - lo - kTwoPi) < kJoinTol) return true;
    return false;
  };
  for (std::size_t ci = 0; ci < L.curves.size(); ++ci) {
    const LocusCurve& c = L.curves[ci];
    if (c.isolated) continue;
    REQUIRE(c.count >= 2);
    const Vec2 a = L.points[c.begin], b = L.points[c.begin + c.count - 1];
    if (c.closed) {
      CHECK((a - b).norm() < kJoinTol);
      continue;
    }
    for (const Vec2& e : {a, b}) {
      bool ok = c.plane == LociPlane::Joint && onBorder(e);
      for (std::size_t cj = 0; cj < L.curves.size() && !ok; ++cj) {
        const LocusCurve& o = L.curves[cj];
        if (cj == ci || o.plane != c.plane || o.isolated) continue;
        ok = (L.points[o.begin] - e).norm() < kJoinTol ||
             (L.points[o.begin + o.count - 1] - e).norm() < kJoinTol;
      }
      INFO("curve " << ci << " plane " << int(c.plane) << " kind " << int(c.kind) << " end " << e.transpose());
      CHECK(ok);
    }
    if (c.plane == LociPlane::Joint)
      for (std::uint32_t i = c.begin; i < c.begin + c.count; ++i) {
        CHECK(L.points[i].x() >= lo);
        CHECK(L.points[i].x() <= lo + kTwoPi);
        CHECK(L.points[i].y() >= lo);
        CHECK(L.points[i].y() <= lo + kTwoPi);
      }
  }
}

// Dense scan of the joint plane: per assembly mode, sign changes of B11, B22 between grid
// neighbours, and changes of FK reachability (the parallel locus bounds the FK region).
void scanJoint(const Design& d, const LociSet& L, double lo) {
  const int n = kScanJoint;
  const double h = kTwoPi / n;
  std::vector<ForwardSolutions> grid(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) grid[i * n + j] = solveForward(d, Vec2(lo + (i + 0.5) * h, lo + (j + 0.5) * h));
  int changes = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int dir = 0; dir < 2; ++dir) {
        const int i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
        if (i2 >= n || j2 >= n) continue;
        const ForwardSolutions& a = grid[i * n + j];
        const ForwardSolutions& b = grid[i2 * n + j2];
        const Vec2 mid(lo + (0.5 * (i + i2) + 0.5) * h, lo + (0.5 * (j + j2) + 0.5) * h);
        if ((a.count == 0) != (b.count == 0)) {
          ++changes;
          const double dist = distToCurves(L, mid, [](const LocusCurve& c) {
            return c.plane == LociPlane::Joint && c.kind == LocusKind::Parallel;
          });
          INFO("FK reachability changes near " << mid.transpose());
          CHECK(dist <= kNearFactor * h);
          continue;
        }
        if (a.count != 2 || b.count != 2) continue;
        for (int m = 0; m < 2; ++m) {
          const Pose& pa = a.pose[m];
          const Pose& pb = b.assembly[0] == a.assembly[m] ? b.pose[0] : b.pose[1];
          const VelocityMatrices ma = computeVelocityMatrices(d, pa), mb = computeVelocityMatrices(d, pb);
          for (int leg = 1; leg <= 2; ++leg) {
            const double ba = ma.B(leg - 1, leg - 1), bb = mb.B(leg - 1, leg - 1);
            if ((ba > 0.0) == (bb > 0.0)) continue;
            ++changes;
            const Sign as = a.assembly[m];
            const double dist = distToCurves(L, mid, [&](const LocusCurve& c) {
              return c.plane == LociPlane::Joint && c.kind == LocusKind::Serial && c.leg == leg &&
                     (c.assembly == as || c.assembly == Sign::Zero);
            });
            INFO("B" << leg << leg << " changes sign near " << mid.transpose() << " assembly " << signChar(as));
            CHECK(dist <= kNearFactor * h);
          }
        }
      }
  CHECK(changes > 0);
}

// Dense scan of the workspace plane: per working mode, sign changes of det A between
// neighbours; changes of IK reachability (the serial locus is the boundary).
void scanWorkspace(const Design& d, const LociSet& L) {
  const int n = kScanWork;
  const double x0 = -(d.l1 + d.l2), x1 = d.l5 + d.l3 + d.l4;
  const double y0 = -std::fmax(d.l1 + d.l2, d.l3 + d.l4), y1 = -y0;
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  const double h = std::fmax(hx, hy);
  std::vector<InverseSolutions> grid(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) grid[i * n + j] = solveInverse(d, Vec2(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy));
  int changes = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int dir = 0; dir < 2; ++dir) {
        const int i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
        if (i2 >= n || j2 >= n) continue;
        const InverseSolutions& a = grid[i * n + j];
        const InverseSolutions& b = grid[i2 * n + j2];
        const Vec2 mid(x0 + (0.5 * (i + i2) + 0.5) * hx, y0 + (0.5 * (j + j2) + 0.5) * hy);
        if ((a.count == 0) != (b.count == 0)) {
          ++changes;
          const double dist = distToCurves(L, mid, [](const LocusCurve& c) {
            return c.plane == LociPlane::Workspace && c.kind == LocusKind::Serial && c.boundary;
          });
          INFO("IK reachability changes near " << mid.transpose());
          CHECK(dist <= kNearFactor * h);
          continue;
        }
        if (a.count != 4 || b.count != 4) continue;
        for (int m = 0; m < 4; ++m) {  // same ordering of working modes in both
          const double da = computeVelocityMatrices(d, a.pose[m]).detA;
          const double db = computeVelocityMatrices(d, b.pose[m]).detA;
          if ((da > 0.0) == (db > 0.0)) continue;
          ++changes;
          const Sign w1 = a.working1[m], w2 = a.working2[m];
          const double dist = distToCurves(L, mid, [&](const LocusCurve& c) {
            return c.plane == LociPlane::Workspace && c.kind == LocusKind::Parallel &&
                   ((c.working1 == w1 && c.working2 == w2) || c.working1 == Sign::Zero);
          });
          INFO("det A changes sign near " << mid.transpose() << " working " << signChar(w1) << signChar(w2));
          CHECK(dist <= kNearFactor * h);
        }
      }
  CHECK(changes > 0);
}

void checkDesignLoci(const Design& d, JointDomain dom) {
  LociSettings st;
  st.domain = dom;
  LociSet L;
  computeLoci(d, L, st);
  const double lo = dom == JointDomain::ZeroToTwoPi ? 0.0 : -kPi;
  REQUIRE(!L.curves.empty());
  checkVerticesOnLoci(d, L);
  checkEnds(L, lo);
  scanJoint(d, L, lo);
  scanWorkspace(d, L);
}
}  // namespace

TEST_CASE("paper Section IV: exact singular theta2 for theta1 = 0.4 (serial) and 1.3508 (parallel)") {
  const Design d;
  double t2 = 0.0;
  REQUIRE(singularTheta2(d, 0.4, LocusKind::Serial, 1, Alignment::Extended, 3.2636, t2));
  CHECK(t2 == Approx(3.263642192).margin(1e-9));
  REQUIRE(singularTheta2(d, 1.3508, LocusKind::Parallel, 0, Alignment::Extended, 3.6883, t2));
  CHECK(t2 == Approx(3.688379128).margin(1e-9));
  SingularSetpoints all;
  findSingularTheta2(d, 1.3508, all);
  CHECK(all.count >= 2);
  for (int i = 0; i < all.count; ++i) {
    const SingularSetpoint& s = all.item[i];
    Kinetostatics k;
    computeKinetostatics(d, s.pose, k);
    CHECK(closureError(d, s.pose) < 1e-15);
    CHECK((s.kind == LocusKind::Parallel ? k.parallelProximity : k.serialProximity[s.leg - 1]) <= kOnCurveTol);
    if (i > 0) CHECK(all.item[i - 1].theta2 <= s.theta2);
  }
}

TEST_CASE("loci of the paper's design: tags / vertices on the loci / ends / brute-force scan / 0..2pi") {
  checkDesignLoci(Design{}, JointDomain::ZeroToTwoPi);
}

TEST_CASE("loci in the -pi..pi domain") { checkDesignLoci(Design{}, JointDomain::MinusPiToPi); }

TEST_CASE("loci at 20 random valid designs match the brute-force scan") {
  std::mt19937 rng(2024);
  for (int i = 0; i < kRandomDesigns; ++i) {
    const Design d = randomDesign(rng);
    INFO("design " << d.l1 << " " << d.l2 << " " << d.l3 << " " << d.l4 << " " << d.l5);
    checkDesignLoci(d, i % 2 ? JointDomain::MinusPiToPi : JointDomain::ZeroToTwoPi);
  }
}

TEST_CASE("loci tags: the paper's design has red serial and blue parallel curves in both planes") {
  LociSet L;
  computeLoci(Design{}, L);
  int count[2][2] = {{0, 0}, {0, 0}};
  for (const LocusCurve& c : L.curves) ++count[int(c.plane)][int(c.kind)];
  CHECK(count[0][0] > 0);
  CHECK(count[0][1] > 0);
  CHECK(count[1][0] > 0);
  CHECK(count[1][1] > 0);
  for (const LocusCurve& c : L.curves) {
    if (c.plane == LociPlane::Joint && c.kind == LocusKind::Serial) CHECK(c.assembly != Sign::Zero);
    if (c.plane == LociPlane::Workspace && c.kind == LocusKind::Parallel) {
      CHECK(c.working1 != Sign::Zero);
      CHECK(c.working2 != Sign::Zero);
    }
    if (c.plane == LociPlane::Workspace && c.kind == LocusKind::Serial) CHECK(c.boundary);
  }
  // Recomputing into the same buffers gives the same result (reuse, no stale data).
  const std::size_t n = L.points.size();
  computeLoci(Design{}, L);
  CHECK(L.points.size() == n);
}

TEST_CASE("degenerate designs: invalid design leaves the set empty - l1 = l2 folded locus is a point") {
  LociSet L;
  Design bad;
  bad.l5 = 5.0;  // cannot assemble
  computeLoci(bad, L);
  CHECK(L.curves.empty());
  Design d;
  d.l5 = 0.3;  // now |A1A2| < l3 + l4: P = A1 reachable with leg 1 folded
  computeLoci(d, L);
  bool isolatedA1 = false;
  for (const LocusCurve& c : L.curves)
    if (c.plane == LociPlane::Workspace && c.isolated && c.leg == 1) isolatedA1 = L.points[c.begin].norm() < 1e-15;
  CHECK(isolatedA1);
  checkVerticesOnLoci(d, L);
  SingularSetpoints sp;
  findSingularTheta2(d, std::numeric_limits<double>::quiet_NaN(), sp);
  CHECK(sp.count == 0);
}
