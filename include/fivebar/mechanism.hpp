// A general n-DOF parallel mechanism in the input–output form of Section II, eqs. (1)-(8):
//   C(x, q) = 0 (1),   A ẋ + B q̇ = 0 with A = ∂C/∂x, B = ∂C/∂q (2),
//   J = −A⁻¹B (3), τ = −Jᵀ f (4), J_inv = −B⁻¹A (7), f = −J_invᵀ τ (8).
// Both robots implement ParallelMechanism<N>: the five-bar (N = 2, below) and the planar
// 3-RRR (N = 3, rrr/mechanism.hpp); the generic kinetostatics below work for any N with
// Eigen::JacobiSVD, and the fk / ik commands (src/io/kinematics_command.cpp) run both robots
// through this interface. The five-bar's own
// functions (kinetostatics.hpp, ellipses.hpp, statics.hpp) are the 2×2 fast path (closed-form
// SVD) and must agree with these (tests/unit/test_mechanism.cpp checks it).
// Generic proximities are inverse condition numbers σmin/σmax of A (parallel) and B (serial):
// scale-free in [0, 1] and zero exactly at the singularities; the five-bar's sines are
// easier to read but need the leg lengths, which a generic B does not carry.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"
#include "fivebar/kinetostatics.hpp"
#include "fivebar/small_lu.hpp"
#include "fivebar/statics.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <optional>

namespace fivebar {

template <int N>
class ParallelMechanism {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;  // x (output) or q (input), SI units
  using Mat = Eigen::Matrix<double, N, N>;
  static constexpr int kMaxSolutions = 16;  // 3-RRR: ≤ 6 FK, 8 IK solutions
  struct Solutions {
    int count = 0;
    std::array<Vec, kMaxSolutions> v{};  // valid [0, count)
    ReachInfo reach;                     // why, when count == 0
  };

  virtual ~ParallelMechanism() = default;
  ParallelMechanism() = default;
  ParallelMechanism(const ParallelMechanism&) = default;
  ParallelMechanism& operator=(const ParallelMechanism&) = default;

  virtual Vec constraints(const Vec& x, const Vec& q) const = 0;                       // (1)
  virtual void velocityMatrices(const Vec& x, const Vec& q, Mat& A, Mat& B) const = 0;  // (2)
  virtual void forwardSolutions(const Vec& q, Solutions& xs) const = 0;  // all x with C = 0
  virtual void inverseSolutions(const Vec& x, Solutions& qs) const = 0;  // all q with C = 0
  // Working mode of each leg (leg i = input i): the sign of cross(proximal, distal), Zero on
  // the leg's serial singularity.
  virtual std::array<Sign, N> workingModes(const Vec& x, const Vec& q) const = 0;
  virtual const char* robotName() const = 0;  // as in files: "five-bar", "3-RRR"
};

// The five-bar as a ParallelMechanism<2>: C of eq. (10), x = P, q = (θ1, θ2).
class FiveBarMechanism final : public ParallelMechanism<2> {
 public:
  explicit FiveBarMechanism(const Design& d = {}) : d_(d) {}
  const Design& design() const { return d_; }
  Vec constraints(const Vec& x, const Vec& q) const override;
  void velocityMatrices(const Vec& x, const Vec& q, Mat& A, Mat& B) const override;
  void forwardSolutions(const Vec& q, Solutions& xs) const override;
  void inverseSolutions(const Vec& x, Solutions& qs) const override;
  std::array<Sign, 2> workingModes(const Vec& x, const Vec& q) const override;
  const char* robotName() const override { return "five-bar"; }

 private:
  Design d_;
};

// ---- generic kinetostatics, any N ----

template <int N>
struct KinetostaticsN {
  using Mat = Eigen::Matrix<double, N, N>;
  SingularityKind kind = SingularityKind::Regular;
  double parallelProximity = 1.0;  // σmin(A)/σmax(A)
  double serialProximity = 1.0;    // σmin(B)/σmax(B)
  std::optional<Mat> J, Jinv;
};

template <int N>
double inverseCondition(const Eigen::Matrix<double, N, N>& M) {
  Eigen::JacobiSVD<Eigen::Matrix<double, N, N>> svd(M);
  const auto& s = svd.singularValues();
  return s(0) > 0.0 && std::isfinite(s(0)) ? s(N - 1) / s(0) : 0.0;
}

template <int N>
void computeKinetostaticsN(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, N>& B,
                           KinetostaticsN<N>& out, const SingularityTolerances& tol = {}) {
  using Mat = Eigen::Matrix<double, N, N>;
  out.parallelProximity = inverseCondition<N>(A);
  out.serialProximity = inverseCondition<N>(B);
  const bool par = out.parallelProximity <= tol.parallel, ser = out.serialProximity <= tol.serial;
  out.kind = par ? (ser ? SingularityKind::Both : SingularityKind::Parallel)
                 : (ser ? SingularityKind::Serial : SingularityKind::Regular);
  out.J.reset();
  out.Jinv.reset();
  if (!par) out.J = Mat(-SmallLu<N>(A).solve(B));
  if (!ser) out.Jinv = Mat(-SmallLu<N>(B).solve(A));
}

// One ellipsoid: semi-axis i has length lengths(i) along axes.col(i), decreasing; unbounded(i)
// marks an infinite one (its length is stored as 0).
template <int N>
struct EllipsoidN {
  Eigen::Matrix<double, N, 1> lengths = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, N> axes = Eigen::Matrix<double, N, N>::Identity();
  std::array<bool, N> unbounded{};
};
template <int N>
struct EllipsoidsN {
  bool defined = false;
  EllipsoidN<N> xdot, f, qdot, tau;  // as in ellipses.hpp
};

// SVD of whichever Jacobian exists with A or B better conditioned; J = U S Vᵀ.
template <int N>
void computeEllipsoidsN(const KinetostaticsN<N>& k, EllipsoidsN<N>& out) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  out = EllipsoidsN<N>{};
  if (!k.J && !k.Jinv) return;
  const bool useJ = k.J && (!k.Jinv || k.parallelProximity >= k.serialProximity);
  Mat U, V;
  Vec s;                            // singular values of J, decreasing
  std::array<bool, N> zero{}, inf{};
  if (useJ) {
    Eigen::JacobiSVD<Mat> svd(*k.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    U = svd.matrixU();
    V = svd.matrixV();
    s = svd.singularValues();
    if (!k.Jinv) { zero[N - 1] = true; s(N - 1) = 0.0; }
  } else {
    Eigen::JacobiSVD<Mat> svd(*k.Jinv, Eigen::ComputeFullU | Eigen::ComputeFullV);
    for (int i = 0; i < N; ++i) {  // reverse: J's i-th value is 1/σ_{N−1−i}
      const int r = N - 1 - i;
      U.col(i) = svd.matrixV().col(r);
      V.col(i) = svd.matrixU().col(r);
      const double sig = svd.singularValues()(r);
      inf[i] = (!k.J && i == 0) || !(sig > 0.0);
      s(i) = inf[i] ? 0.0 : 1.0 / sig;
    }
  }
  out.defined = true;
  out.xdot.axes = out.f.axes = U;
  out.tau.axes = out.qdot.axes = V;
  for (int i = 0; i < N; ++i) {
    out.xdot.lengths(i) = out.tau.lengths(i) = s(i);
    out.xdot.unbounded[i] = out.tau.unbounded[i] = inf[i];
    // Reciprocals, reversed so that lengths stay decreasing.
    const int r = N - 1 - i;
    out.f.axes.col(i) = U.col(r);
    out.qdot.axes.col(i) = V.col(r);
    const bool infR = zero[r] || (!inf[r] && !(s(r) > 0.0));
    out.f.lengths(i) = out.qdot.lengths(i) = (inf[r] || infR) ? 0.0 : 1.0 / s(r);
    out.f.unbounded[i] = out.qdot.unbounded[i] = infR;
  }
}

// Statics of statics.hpp for any N: f = Aᵀλ, τ = Bᵀλ. At a parallel singularity the
// torques form τ0 + span(basis columns [0, nullity)).
template <int N>
struct StaticsN {
  StaticsCase result = StaticsCase::Unique;
  Eigen::Matrix<double, N, 1> tau = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, N> basis = Eigen::Matrix<double, N, N>::Zero();
  int nullity = 0;
  double residual = 0.0;
};

template <int N>
void solveStaticsN(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, N>& B,
                   const KinetostaticsN<N>& k, const Eigen::Matrix<double, N, 1>& f,
                   StaticsN<N>& out, double resistTol = kResistTol) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  out = StaticsN<N>{};
  if (!f.allFinite() || !A.allFinite() || !B.allFinite()) { out.result = StaticsCase::NotResistible; return; }
  const bool par = k.kind == SingularityKind::Parallel || k.kind == SingularityKind::Both;
  if (!par) {
    out.tau = B.transpose() * SmallLu<N>(A.transpose()).solve(f);
    return;
  }
  // Aᵀ = V S Uᵀ: range(Aᵀ) = span V[:, s > tol], ker(Aᵀ) = span U[:, s ≈ 0].
  Eigen::JacobiSVD<Mat> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < N; ++i) rank += s(i) > SingularityTolerances{}.parallel * s(0) ? 1 : 0;
  Vec lambda = Vec::Zero();
  Vec fr = Vec::Zero();
  for (int i = 0; i < rank; ++i) {
    const double c = svd.matrixV().col(i).dot(f);
    fr += c * svd.matrixV().col(i);
    lambda += (c / s(i)) * svd.matrixU().col(i);
  }
  const double fn = f.norm();
  out.residual = fn > 0.0 ? (f - fr).norm() / fn : 0.0;
  if (out.residual > resistTol) { out.result = StaticsCase::NotResistible; return; }
  out.tau = B.transpose() * lambda;
  // Torque directions Bᵀ k, k ∈ ker(Aᵀ), orthonormalised; τ0 made nearest the origin.
  Mat D = Mat::Zero();
  for (int i = rank; i < N; ++i) D.col(i - rank) = B.transpose() * svd.matrixU().col(i);
  Eigen::JacobiSVD<Mat> dsvd(D, Eigen::ComputeFullU);
  const double dmax = dsvd.singularValues()(0);
  for (int i = 0; i < N - rank; ++i)
    if (dsvd.singularValues()(i) > 1e-12 * (dmax > 0.0 ? dmax : 1.0) && dmax > 0.0)
      out.basis.col(out.nullity++) = dsvd.matrixU().col(i);
  for (int i = 0; i < out.nullity; ++i) out.tau -= out.basis.col(i).dot(out.tau) * out.basis.col(i);
  out.result = out.nullity > 0 ? StaticsCase::Line : StaticsCase::Unique;
}

}  // namespace fivebar
