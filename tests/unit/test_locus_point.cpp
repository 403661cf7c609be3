// Exact locus points and the place of a setpoint (locus_point.hpp): the paper's serial point of
// Fig. 4/6, det = 0 to round-off on every branch, the branch followed along θ1, free setpoints.
#include "fivebar/locus_point.hpp"

#include "fivebar/kinetostatics.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar;

namespace {
constexpr double kPaperTheta2 = 3.2636421918936573;  // θ2 of the extended-leg-1 locus at θ1 = 0.4
constexpr double kExactTol = 1e-12;                   // rad: "to round-off" for the browser test
constexpr double kSineTol = 1e-12;                    // proximity (a sine) on the locus

double proximityOf(const Design& d, const Vec2& q, bool serial) {
  const ForwardSolutions fk = solveForward(d, q);
  double best = 1.0;
  for (int k = 0; k < fk.count; ++k) {
    Kinetostatics kin;
    computeKinetostatics(d, fk.pose[k], kin);
    best = std::fmin(best, serial ? kin.serialProximityMin : kin.parallelProximity);
  }
  return best;
}
}  // namespace

TEST_CASE("locus point: θ1 = 0.4 on the extended leg-1 serial locus is the paper's point") {
  const Design d;
  LocusBranch b;
  double t2 = 0.0;
  REQUIRE(nearestLocusBranch(d, Vec2(0.4, 3.26), LocusKind::Serial, 1, b, t2));
  CHECK(b.kind == LocusKind::Serial);
  CHECK(b.leg == 1);
  CHECK(b.alignment == Alignment::Extended);
  CHECK(std::fabs(t2 - kPaperTheta2) < kExactTol);
  double again = 0.0;
  REQUIRE(locusPointAt(d, 0.4, b, again));
  CHECK(again == t2);
  CHECK(proximityOf(d, Vec2(0.4, t2), true) < kSineTol);
}

TEST_CASE("locus point: every branch point is singular to round-off along a sweep of θ1") {
  const Design d;
  const LocusKind kinds[2] = {LocusKind::Serial, LocusKind::Parallel};
  int checked = 0;
  for (int i = 0; i < 64; ++i) {
    const double t1 = kTwoPi * i / 64.0;
    for (LocusKind kind : kinds)
      for (int leg = (kind == LocusKind::Serial ? 1 : 0); leg <= (kind == LocusKind::Serial ? 2 : 0); ++leg)
        for (int root = -1; root <= 1; root += 2)
          for (Alignment al : {Alignment::Extended, Alignment::Folded}) {
            const LocusBranch b{kind, leg, al, root};
            double t2 = 0.0;
            if (!locusPointAt(d, t1, b, t2)) continue;
            const Vec2 q(t1, t2);
            CHECK(proximityOf(d, q, kind == LocusKind::Serial) < 1e-9);
            const SetpointPlace place = locateSetpoint(d, q, Sign::Plus);
            CHECK(place.source != SetpointSource::Free);
            ++checked;
          }
  }
  CHECK(checked > 100);
}

TEST_CASE("setpoint place: the issue's typed θ2d = 3.272958 at θ1d = 0.4 is free") {
  const Design d;
  const SetpointPlace free = locateSetpoint(d, Vec2(0.4, 3.272958), Sign::Plus);
  CHECK(free.source == SetpointSource::Free);
  CHECK(std::fabs(free.offset) > 1e-3);
  CHECK(free.assemblable);
  const SetpointPlace on = locateSetpoint(d, Vec2(0.4, kPaperTheta2), Sign::Plus);
  CHECK(on.source == SetpointSource::Serial);
  CHECK(on.branch.leg == 1);
  CHECK(std::fabs(on.detB) < 1e-15);
  CHECK(std::string(setpointSourceName(on.source)) == "serial");
  // Just outside the tolerance: free.
  CHECK(locateSetpoint(d, Vec2(0.4, kPaperTheta2 + 10 * kOnLocusTol), Sign::Plus).source == SetpointSource::Free);
  // Bad input: never NaN, free.
  const SetpointPlace bad = locateSetpoint(d, Vec2(NAN, 1.0), Sign::Plus);
  CHECK(bad.source == SetpointSource::Free);
  CHECK_FALSE(bad.assemblable);
}

TEST_CASE("locus point: a branch that does not reach θ1 says so") {
  const Design d;
  const LocusBranch b{LocusKind::Serial, 1, Alignment::Extended, 1};
  double t2 = 7.0;
  int missing = 0;
  for (int i = 0; i < 64; ++i) missing += locusPointAt(d, kTwoPi * i / 64.0, b, t2) ? 0 : 1;
  CHECK(missing > 0);  // leg 1 extended reaches A2's circle only for some θ1
}
