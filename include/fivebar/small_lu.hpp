// LU decomposition with complete pivoting of a small fixed-size square matrix: the parts of
// Eigen::FullPivLU this project uses (rank, isInvertible, solve), step for step the same
// arithmetic (pivot search, threshold ε·N·|max pivot|, the triangular solves' operation
// order), so results are bit-identical to FullPivLU's. Why not FullPivLU itself: its generic
// dynamic-block machinery costs ~8 KB of wasm for the 3×3 case alone (issue 12: size).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

namespace fivebar {

template <int N>
class SmallLu {
 public:
  using Mat = Eigen::Matrix<double, N, N>;

  explicit SmallLu(const Mat& a) : lu_(a) {
    nonzeroPivots_ = N;
    for (int k = 0; k < N; ++k) {
      // The biggest |coefficient| of the bottom-right corner, the first in column-major order.
      int pr = k, pc = k;
      double big = std::fabs(lu_(k, k));
      for (int j = k; j < N; ++j)
        for (int i = (j == k ? k + 1 : k); i < N; ++i)
          if (std::fabs(lu_(i, j)) > big) { big = std::fabs(lu_(i, j)); pr = i; pc = j; }
      if (big == 0.0) {
        nonzeroPivots_ = k;
        for (int i = k; i < N; ++i) rowSwap_[i] = colSwap_[i] = i;
        break;
      }
      if (big > maxPivot_) maxPivot_ = big;
      rowSwap_[k] = pr;
      colSwap_[k] = pc;
      if (pr != k) lu_.row(k).swap(lu_.row(pr));
      if (pc != k) lu_.col(k).swap(lu_.col(pc));
      for (int i = k + 1; i < N; ++i) lu_(i, k) /= lu_(k, k);
      for (int j = k + 1; j < N; ++j)
        for (int i = k + 1; i < N; ++i) lu_(i, j) -= lu_(i, k) * lu_(k, j);
    }
  }

  int rank() const {
    const double threshold = maxPivot_ * (std::numeric_limits<double>::epsilon() * N);
    int r = 0;
    for (int i = 0; i < nonzeroPivots_; ++i) r += std::fabs(lu_(i, i)) > threshold;
    return r;
  }
  bool isInvertible() const { return rank() == N; }

  // A solution of A x = b (of the invertible part: the free unknowns are 0, as FullPivLU's).
  template <int M>
  Eigen::Matrix<double, N, M> solve(const Eigen::Matrix<double, N, M>& b) const {
    Eigen::Matrix<double, N, M> c = b;
    const int r = rank();
    if (r == 0) return c.setZero();
    for (int k = 0; k < N; ++k)
      if (rowSwap_[k] != k) c.row(k).swap(c.row(rowSwap_[k]));
    for (int col = 0; col < M; ++col) {
      // FullPivLU's triangular solves: Eigen's vector kernel divides and skips zero entries,
      // its matrix kernel multiplies by the reciprocal of the pivot.
      for (int i = 0; i < N; ++i) {  // L (unit lower) forward
        if (M == 1 && c(i, col) == 0.0) continue;
        for (int s = i + 1; s < N; ++s) c(s, col) -= c(i, col) * lu_(s, i);
      }
      for (int i = r - 1; i >= 0; --i) {  // U (upper, first r rows) backward
        if (M == 1) {
          if (c(i, col) == 0.0) continue;
          c(i, col) /= lu_(i, i);
        } else {
          c(i, col) *= 1.0 / lu_(i, i);
        }
        for (int s = 0; s < i; ++s) c(s, col) -= c(i, col) * lu_(s, i);
      }
      for (int i = r; i < N; ++i) c(i, col) = 0.0;
    }
    for (int k = N - 1; k >= 0; --k)
      if (colSwap_[k] != k) c.row(k).swap(c.row(colSwap_[k]));
    return c;
  }

 private:
  Mat lu_;
  std::array<int, N> rowSwap_{}, colSwap_{};
  int nonzeroPivots_ = 0;
  double maxPivot_ = 0.0;
};

}  // namespace fivebar
