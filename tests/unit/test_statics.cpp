// Statics from virtual work (eqs. 4, 8, 15, 16), the paper's torque line and forces.
#include "fivebar/statics.hpp"

#include "kin_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace fivebar;
using namespace fivebar::testing;

namespace {
constexpr double kPaper4 = 5e-5;     // half a unit of the 4-decimal slope/intercept
constexpr double kRelTol = 1e-10;    // identities, relative
constexpr double kPaperTorqueTol = 5e-3;  // N·m: Fig. 7's torques are read off a plot
}  // namespace

TEST_CASE("paper eq. (15)-(16): the paper's force is resisted by the torque line tau2 = 1.2133 tau1 + 1.9680") {
  const Design d;
  Kinetostatics k;
  computeKinetostatics(d, paperParallelPose(d), k);
  StaticsResult st;
  solveStatics(k, Vec2(-6.6381, 7.4790), st);
  INFO("residual = " << st.residual << ", slope = " << st.slope << ", intercept = " << st.intercept);
  CHECK(st.result == StaticsCase::Line);
  CHECK(st.residual > 1e-5);  // the printed force is ~3e-5 rad off the bars…
  CHECK(st.residual < 1e-4);
  CHECK(st.residual <= kResistTol);  // …within the documented tolerance
  REQUIRE(st.hasSlope);
  CHECK(std::fabs(st.slope - 1.2133) < kPaper4);
  CHECK(std::fabs(st.intercept - 1.9680) < kPaper4);
  // The paper's steady-state torques of Fig. 7 lie on the line (up to its plot reading).
  CHECK(std::fabs(1.3967 - (st.slope * -0.4735 + st.intercept)) < kPaperTorqueTol);
  // Every point of the line balances the (projected) force: f = −J_invᵀ τ, eq. (8).
  const Vec2 fpar = st.rangeDir.dot(Vec2(-6.6381, 7.4790)) * st.rangeDir;
  for (double s = -5.0; s <= 5.0; s += 1.0) {
    const Vec2 tau = st.tau + s * st.lineDir;
    CHECK((-k.Jinv->transpose() * tau - fpar).norm() <= kRelTol * 10.0 * k.Jinv->norm());
  }
}

TEST_CASE("paper Section IV-B: the force (-3.6381 / 7.4790) cannot be resisted") {
  const Design d;
  Kinetostatics k;
  computeKinetostatics(d, paperParallelPose(d), k);
  StaticsResult st;
  solveStatics(k, Vec2(-3.6381, 7.4790), st);
  INFO("residual = " << st.residual);
  CHECK(st.result == StaticsCase::NotResistible);
  CHECK(st.residual > 0.2);
  CHECK(st.tau.allFinite());
}

TEST_CASE("regular configurations: tau = -J^T f (eq. 4) and f = -J_inv^T tau (eq. 8)") {
  const Design d;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (const Pose& p : randomPoses(d, 2000, 9)) {
    Kinetostatics k;
    computeKinetostatics(d, p, k);
    const Vec2 f(u(rng), u(rng));
    StaticsResult st;
    solveStatics(k, f, st);
    REQUIRE(st.result == StaticsCase::Unique);
    const double scale = f.norm() * k.J->norm();
    CHECK((st.tau + k.J->transpose() * f).norm() <= kRelTol * scale);
    CHECK((f + k.Jinv->transpose() * st.tau).norm() <= kRelTol * scale * k.Jinv->norm());
    CHECK((k.m.A.transpose() * st.lambda - f).norm() <= kRelTol * f.norm() * 10.0);
  }
}

TEST_CASE("'both' singularity: handled / resistibility still by range(A^T)") {
  const Design d;
  const double t1 = std::acos((0.36 + d.l5 * d.l5 - d.l4 * d.l4) / (2.0 * 0.6 * d.l5));
  const Vec2 b2 = 0.6 * unit(t1);
  const Pose p{Vec2(t1, std::atan2(b2.y(), b2.x() - d.l5)), 0.4 * unit(t1), 0.2 * unit(t1), b2};
  Kinetostatics k;
  computeKinetostatics(d, p, k);
  REQUIRE(k.kind == SingularityKind::Both);
  StaticsResult st;
  solveStatics(k, 5.0 * unit(t1), st);  // along the aligned bars
  CHECK(st.result != StaticsCase::NotResistible);
  CHECK(st.tau.allFinite());
  solveStatics(k, 5.0 * perp(unit(t1)), st);
  CHECK(st.result == StaticsCase::NotResistible);
}

TEST_CASE("statics with a NaN force reports not resistible / never NaN") {
  const Design d;
  Kinetostatics k;
  computeKinetostatics(d, paperSerialPose(d), k);
  StaticsResult st;
  solveStatics(k, Vec2(std::numeric_limits<double>::quiet_NaN(), 1.0), st);
  CHECK(st.result == StaticsCase::NotResistible);
  CHECK(st.tau.allFinite());
  CHECK(std::isfinite(st.residual));
}
