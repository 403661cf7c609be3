// A and B of eq. (2) for the five-bar (eq. 10); see jacobian.hpp for the formulas.
#include "fivebar/jacobian.hpp"

#include <cmath>

namespace fivebar {

VelocityMatrices computeVelocityMatrices(const Design& d, const Pose& s) {
  VelocityMatrices m;
  const double x = s.p.x(), y = s.p.y();
  m.A << 2.0 * (x - s.b1.x()), 2.0 * (y - s.b1.y()),
         2.0 * (x - s.b2.x()), 2.0 * (y - s.b2.y());
  const double s1 = std::sin(s.q.x()), c1 = std::cos(s.q.x());
  const double s2 = std::sin(s.q.y()), c2 = std::cos(s.q.y());
  m.B << 2.0 * d.l1 * (x * s1 - y * c1), 0.0,
         0.0, 2.0 * d.l4 * ((x - d.l5) * s2 - y * c2);
  m.detA = m.A(0, 0) * m.A(1, 1) - m.A(0, 1) * m.A(1, 0);
  m.detB = m.B(0, 0) * m.B(1, 1);
  return m;
}

}  // namespace fivebar
