// The five-bar behind the generic interface of mechanism.hpp: eqs. (1), (2) with C of (10).
#include "fivebar/mechanism.hpp"

#include "fivebar/jacobian.hpp"

#include <cmath>

namespace fivebar {

FiveBarMechanism::Vec FiveBarMechanism::constraints(const Vec& x, const Vec& q) const {
  const Vec2 b1 = jointB1(d_, q.x()), b2 = jointB2(d_, q.y());
  return Vec((x - b1).squaredNorm() - d_.l2 * d_.l2, (x - b2).squaredNorm() - d_.l3 * d_.l3);
}

void FiveBarMechanism::velocityMatrices(const Vec& x, const Vec& q, Mat& A, Mat& B) const {
  const Pose pose{q, x, jointB1(d_, q.x()), jointB2(d_, q.y())};
  const VelocityMatrices m = computeVelocityMatrices(d_, pose);
  A = m.A;
  B = m.B;
}

void FiveBarMechanism::forwardSolutions(const Vec& q, Solutions& xs) const {
  const ForwardSolutions fk = solveForward(d_, q);
  xs.count = fk.count;
  xs.reach = fk.reach;
  for (int k = 0; k < fk.count; ++k) xs.v[k] = fk.pose[k].p;
}

void FiveBarMechanism::inverseSolutions(const Vec& x, Solutions& qs) const {
  const InverseSolutions ik = solveInverse(d_, x);
  qs.count = ik.count;
  qs.reach = ik.reach;
  for (int k = 0; k < ik.count; ++k) qs.v[k] = ik.pose[k].q;
}

std::array<Sign, 2> FiveBarMechanism::workingModes(const Vec& x, const Vec& q) const {
  const Pose pose{q, x, jointB1(d_, q.x()), jointB2(d_, q.y())};
  const Branch b = branchOf(d_, pose);
  return {b.working1, b.working2};
}

}  // namespace fivebar
