// The 3-RRR behind the generic interface of mechanism.hpp (rrr/mechanism.hpp).
#include "fivebar/rrr/mechanism.hpp"

namespace fivebar::rrr {

RrrMechanism::Vec RrrMechanism::constraints(const Vec& x, const Vec& q) const {
  return rrr::constraints(d_, q, x);
}

void RrrMechanism::velocityMatrices(const Vec& x, const Vec& q, Mat& A, Mat& B) const {
  const VelocityMatrices m = computeVelocityMatrices(d_, makePose(d_, q, x));
  A = m.A;
  B = m.B;
}

void RrrMechanism::forwardSolutions(const Vec& q, Solutions& xs) const {
  const ForwardSolutions fk = solveForward(d_, q);
  xs.count = fk.count;
  xs.reach = fk.reach;
  for (int k = 0; k < fk.count; ++k) xs.v[k] = fk.pose[k].x;
}

void RrrMechanism::inverseSolutions(const Vec& x, Solutions& qs) const {
  const InverseSolutions ik = solveInverse(d_, x);
  qs.count = ik.count;
  qs.reach = ik.reach;
  for (int k = 0; k < ik.count; ++k) qs.v[k] = ik.pose[k].q;
}

std::array<Sign, 3> RrrMechanism::workingModes(const Vec& x, const Vec& q) const {
  return workingOf(d_, makePose(d_, q, x));
}

}  // namespace fivebar::rrr
