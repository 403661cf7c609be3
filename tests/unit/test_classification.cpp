// The status-line rule (classification.hpp): one tolerance on the scale-free proximities, with
// hysteresis: no flicker at round-off, on from the first evaluation at a singular pose.
#include "fivebar/classification.hpp"

#include "fivebar/locus_point.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;

namespace {
Kinetostatics withProximities(double parallel, double serial) {
  Kinetostatics k;
  k.parallelProximity = parallel;
  k.serialProximity[0] = k.serialProximity[1] = k.serialProximityMin = serial;
  return k;
}
}  // namespace

TEST_CASE("classification: regular far away — serial within the tolerance — both — never NaN") {
  ClassifierState st;
  CHECK(classify(withProximities(0.5, 0.5), st).kind == SingularityKind::Regular);
  CHECK(classify(withProximities(0.5, 0.5 * kSingularProximityTol), st).kind == SingularityKind::Serial);
  ClassifierState fresh;
  CHECK(classify(withProximities(0.0, 0.0), fresh).kind == SingularityKind::Both);
  ClassifierState nan;
  const Classification c = classify(withProximities(NAN, 0.3), nan);
  CHECK(c.kind == SingularityKind::Parallel);
  CHECK(c.proximity == 0.0);
}

TEST_CASE("classification: hysteresis holds the label between tol and its multiple — then releases") {
  ClassifierState st;
  const double tol = kSingularProximityTol;
  CHECK(classify(withProximities(1.0, 1.5 * tol), st).kind == SingularityKind::Regular);  // not yet on
  CHECK(classify(withProximities(1.0, 0.9 * tol), st).kind == SingularityKind::Serial);   // on
  // Ripple around the threshold (a controller at a singular setpoint, round-off): stays on.
  for (int i = 0; i < 100; ++i) {
    const double p = tol * (1.0 + 0.9 * std::sin(0.7 * i));  // within (0.1 tol, 1.9 tol)
    CHECK(classify(withProximities(1.0, p), st).kind == SingularityKind::Serial);
  }
  CHECK(classify(withProximities(1.0, 1.01 * kSingularHysteresis * tol), st).kind == SingularityKind::Regular);
}

TEST_CASE("classification: the exact singular setpoint of Fig. 6 is serial at the first evaluation") {
  const Design d;
  double t2 = 0.0;
  LocusBranch b;
  REQUIRE(nearestLocusBranch(d, Vec2(0.4, 3.26), LocusKind::Serial, 1, b, t2));
  const ForwardSolutions fk = solveForward(d, Vec2(0.4, t2));
  REQUIRE(fk.count == 2);
  Kinetostatics k;
  computeKinetostatics(d, fk.pose[0], k);
  ClassifierState st;
  const Classification c = classify(k, st);
  CHECK(c.kind == SingularityKind::Serial);
  CHECK(c.exact);
  CHECK(c.proximity < 1e-12);
}
