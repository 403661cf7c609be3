// Statics of the five-bar without gravity, eqs. (4), (8), (15), (16).
// Virtual work with the velocity constraint A δx + B δq = 0 (eq. 2): the external force f
// at P and the actuator torques τ are in equilibrium iff f·δx + τ·δq = 0 for every
// admissible (δx, δq), i.e. iff there are multipliers λ (one per constraint of eq. 10) with
//   f = Aᵀ λ,   τ = Bᵀ λ.
// Regular (det A ≠ 0): λ = A⁻ᵀ f and τ = Bᵀ A⁻ᵀ f = −Jᵀ f                       (4)
//   — equivalently f = −J_invᵀ τ                                                (8)
// Serial (det B = 0, det A ≠ 0): τ is still unique; forces f ∈ ker(Jᵀ) = A ᵀ ker(Bᵀ)
//   (the zero semi-axis of E_ẋ) are resisted with τ = 0.
// Parallel (det A = 0, rank 1): f is resistible iff f ∈ range(Aᵀ) (along bars l2–l3).
//   Then λ = λ0 + t k with k ∈ ker(Aᵀ), and the torques form the line              (15)
//   τ = τ0 + s d,  τ0 = Bᵀ λ0 the point nearest the origin,  d = Bᵀ k / |Bᵀ k|,
//   written also as τ2 = slope·τ1 + intercept when d is not vertical             (16)
// Both: the same formulas; if Bᵀ k = 0 the torque is unique again.
#pragma once

#include "fivebar/kinetostatics.hpp"

#include <cstdint>

namespace fivebar {

// f counts as lying along range(Aᵀ) when |f component ⊥ range| ≤ kResistTol·|f|:
// 1e-3 accepts the paper's printed 4-digit force (residual ≈ 3e-5) and rejects a force
// 1 mrad or more off the bars, which a controller could not hold anyway.
constexpr double kResistTol = 1e-3;

enum class StaticsCase : std::uint8_t {
  Unique,        // one τ balances f (regular or serial)
  Line,          // a whole line of τ balances f (parallel singularity, f along the bars)
  NotResistible  // no finite τ balances f (parallel singularity, f off the bars)
};

struct StaticsResult {
  StaticsCase result = StaticsCase::Unique;
  SingularityKind kind = SingularityKind::Regular;
  Vec2 tau = Vec2::Zero();      // N·m: the τ (Unique), or τ0 nearest the origin (Line); 0 otherwise
  Vec2 lineDir = Vec2::Zero();  // unit direction d of the torque line (Line only)
  bool hasSlope = false;        // Line with d not vertical: τ2 = slope·τ1 + intercept
  double slope = 0.0;
  double intercept = 0.0;       // N·m
  Vec2 lambda = Vec2::Zero();   // N/m: constraint multipliers (λ0 for Line)
  double residual = 0.0;        // |f ⊥ range(Aᵀ)| / |f| at a parallel singularity; else 0
  Vec2 rangeDir = Vec2::Zero(); // parallel: unit direction of range(Aᵀ) (the bars, ±)
  Vec2 zeroTorqueForceDir = Vec2::Zero();  // serial: unit f resisted with τ = 0; else 0
};

// No heap allocation. A non-finite f or pose gives NotResistible with zeros (never NaN).
void solveStatics(const Kinetostatics& k, const Vec2& f, StaticsResult& out,
                  double resistTol = kResistTol);

}  // namespace fivebar
