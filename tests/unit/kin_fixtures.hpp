// Shared poses for the kinematics tests: the paper's two singular setpoints (Section IV,
// computed exactly with findSingularTheta2) and random valid configurations.
#pragma once

#include "fivebar/kinematics.hpp"
#include "fivebar/loci.hpp"

#include <random>
#include <vector>

namespace fivebar::testing {

constexpr double kPaperSerialTheta1 = 0.4;       // Section IV-A
constexpr double kPaperParallelTheta1 = 1.3508;  // Section IV-B

// (0.4, 3.263642…): chain A1B1P extended, the root the paper shows (Fig. 4).
inline Pose paperSerialPose(const Design& d = {}) {
  SingularSetpoints sp;
  findSingularTheta2(d, kPaperSerialTheta1, sp);
  for (int i = 0; i < sp.count; ++i)
    if (sp.item[i].kind == LocusKind::Serial && sp.item[i].leg == 1 &&
        sp.item[i].alignment == Alignment::Extended && sp.item[i].theta2 > 3.0)
      return sp.item[i].pose;
  return Pose{};
}

// (1.3508, 3.688379…): bars l2, l3 aligned (Fig. 3).
inline Pose paperParallelPose(const Design& d = {}) {
  SingularSetpoints sp;
  findSingularTheta2(d, kPaperParallelTheta1, sp);
  for (int i = 0; i < sp.count; ++i)
    if (sp.item[i].kind == LocusKind::Parallel && sp.item[i].theta2 > 3.0) return sp.item[i].pose;
  return Pose{};
}

// `n` random reachable poses (both FK solutions of random q), deterministic.
inline std::vector<Pose> randomPoses(const Design& d, int n, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(0.0, kTwoPi);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const ForwardSolutions fk = solveForward(d, Vec2(ang(rng), ang(rng)));
    for (int k = 0; k < fk.count && static_cast<int>(out.size()) < n; ++k) out.push_back(fk.pose[k]);
  }
  return out;
}

// A random design that passes checkDesign, lengths in [0.05, 0.5] m.
inline Design randomDesign(std::mt19937& rng) {
  std::uniform_real_distribution<double> len(0.05, 0.5);
  for (;;) {
    Design d{len(rng), len(rng), len(rng), len(rng), len(rng)};
    if (checkDesign(d).ok) return d;
  }
}

}  // namespace fivebar::testing
