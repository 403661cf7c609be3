// The closed-form 2×2 SVD (svd2.hpp, eq. 5) against Eigen::JacobiSVD.
#include "fivebar/svd2.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include <random>

using namespace fivebar;

namespace {
constexpr double kSvdTol = 1e-12;     // relative to s0: values, reconstruction, orthogonality
constexpr double kDirTol = 1e-9;      // |sin| between our and Eigen's singular directions
constexpr double kGapForDirs = 1e-3;  // directions are only defined when s0 − s1 > this·s0
constexpr int kSamples = 20000;

void checkAgainstEigen(const Mat2& M) {
  const Svd2 s = computeSvd2(M);
  const Eigen::JacobiSVD<Mat2> ref(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double scale = ref.singularValues()(0) > 0.0 ? ref.singularValues()(0) : 1.0;
  CHECK(s.s(0) >= s.s(1));
  CHECK(s.s(1) >= 0.0);
  CHECK(std::fabs(s.s(0) - ref.singularValues()(0)) <= kSvdTol * scale);
  CHECK(std::fabs(s.s(1) - ref.singularValues()(1)) <= kSvdTol * scale);
  const Mat2 back = s.U * s.s.asDiagonal() * s.V.transpose();
  CHECK((back - M).norm() <= kSvdTol * scale * 4.0);
  CHECK((s.U.transpose() * s.U - Mat2::Identity()).norm() <= kSvdTol);
  CHECK((s.V.transpose() * s.V - Mat2::Identity()).norm() <= kSvdTol);
  CHECK(s.V.determinant() == Approx(1.0));
  if (ref.singularValues()(0) - ref.singularValues()(1) > kGapForDirs * scale) {
    for (int i = 0; i < 2; ++i) {
      CHECK(std::fabs(cross(s.U.col(i), ref.matrixU().col(i))) <= kDirTol);
      CHECK(std::fabs(cross(s.V.col(i), ref.matrixV().col(i))) <= kDirTol);
    }
  }
}
}  // namespace

TEST_CASE("closed-form SVD matches JacobiSVD on random / rank-1 / diagonal and special matrices") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < kSamples; ++i) {
    Mat2 M;
    M << u(rng), u(rng), u(rng), u(rng);
    checkAgainstEigen(M);
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    checkAgainstEigen(a * b.transpose());  // rank 1
  }
  Mat2 M;
  M << 0.0, 0.0, 0.0, 0.0;
  checkAgainstEigen(M);
  M << 2.0, 0.0, 0.0, 2.0;  // isotropic
  checkAgainstEigen(M);
  M << 0.0, -3.0, 3.0, 0.0;  // rotation times 3
  checkAgainstEigen(M);
  M << 1.0, 0.0, 0.0, -1e-9;  // reflection, nearly singular
  checkAgainstEigen(M);
  M << 0.2655, -0.2992, -0.2655, 0.2992;  // the paper's A, eq. (13): rank 1
  checkAgainstEigen(M);
}

TEST_CASE("closed-form SVD of a nearly singular matrix keeps its small value accurate") {
  constexpr double kEps = 1e-13;
  Mat2 M;
  M << 1.0, 1.0, 1.0, 1.0 + kEps;  // det = kEps, s1 ≈ kEps/2
  const Svd2 s = computeSvd2(M);
  CHECK(s.s(1) == Approx(kEps / s.s(0)).epsilon(1e-3));
}
