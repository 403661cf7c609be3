// The planar 3-RRR behind the generic interface of mechanism.hpp: eqs. (1), (2) with the
// constraints C_i = |C_i − B_i|² − l2_i² (rrr/kinematics.hpp), x = (p_x, p_y, φ),
// q = (θ1, θ2, θ3).
#pragma once

#include "fivebar/mechanism.hpp"
#include "fivebar/rrr/kinematics.hpp"

namespace fivebar::rrr {

class RrrMechanism final : public ParallelMechanism<3> {
 public:
  explicit RrrMechanism(const Design& d = {}) : d_(d) {}
  const Design& design() const { return d_; }
  Vec constraints(const Vec& x, const Vec& q) const override;
  void velocityMatrices(const Vec& x, const Vec& q, Mat& A, Mat& B) const override;
  void forwardSolutions(const Vec& q, Solutions& xs) const override;   // sorted as solveForward
  void inverseSolutions(const Vec& x, Solutions& qs) const override;   // ordered as solveInverse
  std::array<Sign, 3> workingModes(const Vec& x, const Vec& q) const override;
  const char* robotName() const override { return "3-RRR"; }

 private:
  Design d_;
};

}  // namespace fivebar::rrr
