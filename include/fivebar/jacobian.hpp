// Velocity equation of the five-bar, paper eq. (2) with C of eq. (10):
//   A ẋ + B q̇ = 0,  A = ∂C/∂x,  B = ∂C/∂q   (factor 2 of eq. 10 included)
//   A = 2 [ x − B1x   y − B1y ]      B = diag( 2 l1 (x sθ1 − y cθ1),
//         [ x − B2x   y − B2y ]                2 l4 ((x − l5) sθ2 − y cθ2) )
// det A = 0: parallel (type II) singularity; det B = 0: serial (type I).
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"

namespace fivebar {

struct VelocityMatrices {
  Mat2 A = Mat2::Zero();  // ∂C/∂x, m
  Mat2 B = Mat2::Zero();  // ∂C/∂q, m²/rad
  double detA = 0.0;
  double detB = 0.0;
};

VelocityMatrices computeVelocityMatrices(const Design& d, const Pose& pose);

}  // namespace fivebar
