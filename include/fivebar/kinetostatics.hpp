// Singularity classification and Jacobians of the five-bar, paper Section II:
//   A ẋ + B q̇ = 0                                 (2)
//   J     = −A⁻¹ B   (ẋ = J q̇),     exists iff det A ≠ 0   (3)
//   J_inv = −B⁻¹ A   (q̇ = J_inv ẋ), exists iff det B ≠ 0   (7)
//   serial (type I) singularity:   det B = 0;  parallel (type II): det A = 0.
// With eq. (10): rows of A are 2(P−B1)ᵀ, 2(P−B2)ᵀ, and B = diag(B11, B22) with
//   B11 = −2 cross(B1−A1, P−B1),  B22 = −2 cross(B2−A2, P−B2).
// Scale-free proximities in [0, 1] (1 = far from singular, 0 = on it), usable for colouring:
//   parallel  = |det A| / (|a1| |a2|) = |sin ∠(bar l2, bar l3)|
//   serial_i  = |Bii| / (2 li l_distal) = |sin ∠(proximal bar i, distal bar i)|.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/jacobian.hpp"
#include "fivebar/kinematics.hpp"

#include <cstdint>
#include <optional>

namespace fivebar {

enum class SingularityKind : std::uint8_t { Regular, Serial, Parallel, Both };
const char* singularityName(SingularityKind k);  // "regular", "serial", "parallel", "both"

// A configuration is singular when its proximity (a sine, so relative and unitless) is at
// most this. 1e-9 ≈ a bar misaligned by 1 nrad: only exact singular setpoints qualify;
// the UI shows nearness with the proximities themselves.
struct SingularityTolerances {
  double parallel = 1e-9;
  double serial = 1e-9;
};

struct Kinetostatics {
  VelocityMatrices m;          // A (m), B (m²/rad), det A, det B
  SingularityKind kind = SingularityKind::Regular;
  double parallelProximity = 1.0;        // |sin ∠(l2, l3)| ∈ [0, 1]
  double serialProximity[2] = {1.0, 1.0};  // leg 1, leg 2: |sin ∠(li, distal)| ∈ [0, 1]
  double serialProximityMin = 1.0;       // min of the two
  int serialLeg = 0;                     // 1 or 2 (3: both legs) when serial; else 0
  std::optional<Mat2> J;     // −A⁻¹B, m/rad; empty at a parallel singularity (or "both")
  std::optional<Mat2> Jinv;  // −B⁻¹A, rad/m; empty at a serial singularity (or "both")
};

// Everything above for one pose; no heap allocation. A non-finite pose gives kind Both,
// proximities 0 and no Jacobians (never NaN).
void computeKinetostatics(const Design& d, const Pose& pose, Kinetostatics& out,
                          const SingularityTolerances& tol = {});

// φ of eq. (12): angle of bars l2–l3 with the X axis, atan2(B1y − B2y, B1x − B2x) ∈ (−π, π],
// i.e. the direction from B2 to B1 (meaningful at a parallel singularity, where they align).
double barAngle(const Design& d, const Vec2& q);

}  // namespace fivebar
