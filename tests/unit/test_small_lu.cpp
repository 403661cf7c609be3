// SmallLu (small_lu.hpp) against Eigen::FullPivLU, bit for bit: rank, isInvertible and
// solve for N = 2, 3, 4 with one right-hand side and with N of them, on random matrices of
// mixed scales, on exactly rank-deficient integer matrices and on nearly singular ones.
#include "fivebar/small_lu.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

using namespace fivebar;

namespace {

template <class M>
bool sameBits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

template <int N>
Eigen::Matrix<double, N, N> randomMatrix(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> small(-3, 3), expo(-8, 8);
  Eigen::Matrix<double, N, N> a;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) a(i, j) = u(rng) * std::ldexp(1.0, expo(rng));
  if (kind == 1) {  // exactly rank-deficient: integer rows, the last a sum of two others
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) a(i, j) = small(rng);
    a.row(N - 1) = a.row(0) + (N > 2 ? a.row(1) : a.row(0));
  } else if (kind == 2) {  // nearly singular: two columns 1e-13 apart
    a.col(N - 1) = a.col(0) * (1.0 + 1e-13);
  } else if (kind == 3) {  // zero columns or rows: FullPivLU's early stop
    a.col(0).setZero();
    if (N > 2) a.row(1).setZero();
  }
  return a;
}

template <int N>
int compareMany(std::mt19937& rng) {
  int deficient = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const auto a = randomMatrix<N>(rng, trial % 4);
    const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> ref(a);
    const SmallLu<N> lu(a);
    REQUIRE(lu.rank() == ref.rank());
    REQUIRE(lu.isInvertible() == ref.isInvertible());
    deficient += ref.rank() < N ? 1 : 0;
    const Eigen::Matrix<double, N, 1> b = randomMatrix<N>(rng, 0).col(0);
    const Eigen::Matrix<double, N, 1> x = ref.solve(b);
    REQUIRE(sameBits(lu.solve(b), x));
    const Eigen::Matrix<double, N, N> B = randomMatrix<N>(rng, 0);
    const Eigen::Matrix<double, N, N> X = ref.solve(B);
    REQUIRE(sameBits(lu.solve(B), X));
  }
  return deficient;
}

}  // namespace

TEST_CASE("SmallLu: FullPivLU's rank and solutions, bit for bit") {
  std::mt19937 rng(11);
  // about half of the trials (kinds 1 and 3, some of 2) are rank-deficient: that path is tested
  CHECK(compareMany<2>(rng) > 1500);
  CHECK(compareMany<3>(rng) > 1500);
  CHECK(compareMany<4>(rng) > 1500);
}

TEST_CASE("SmallLu: a solution of a regular system, and 0 for the free unknowns of a singular one") {
  Eigen::Matrix3d a;
  a << 2, 1, 0, 1, 3, 1, 0, 1, 4;
  const Eigen::Vector3d x(0.5, -1.25, 2.0);
  const SmallLu<3> lu(a);
  CHECK(lu.isInvertible());
  constexpr double kRoundOff = 1e-15;  // a few ulps of |x| ~ 2.4 for this well-conditioned A
  CHECK((lu.solve(Eigen::Vector3d(a * x)) - x).norm() < kRoundOff);
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  s(0, 0) = 4.0;
  const SmallLu<3> ls(s);
  CHECK(ls.rank() == 1);
  const Eigen::Vector3d y = ls.solve(Eigen::Vector3d(8.0, 1.0, 1.0));
  CHECK(y == Eigen::Vector3d(2.0, 0.0, 0.0));
}
