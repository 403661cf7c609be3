// Inverse and forward position kinematics of the 3-RRR (rrr/kinematics.hpp, eq. (10) form)
// and its velocity matrices (eq. 2).
// IK, leg i: B_i ∈ circle(A_i, l1_i) ∩ circle(C_i, l2_i). With e = (C_i − A_i)/D, n = perp(e),
//   a = (l1² − l2² + D²)/(2D), h² = l1² − a², B = A + a e + s h n gives
//   cross(B − A, C − B) = −s h D, so working mode w = −s.
// FK: the trigonometric polynomial F(φ) of the header, its roots, Newton polish, merge, sort.
#include "fivebar/rrr/kinematics.hpp"

#include "fivebar/small_lu.hpp"
#include "fivebar/small_sort.hpp"

#include <Eigen/Eigenvalues>  // RealSchur
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

namespace fivebar::rrr {

Mat2 rotation(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Mat2 R;
  R << c, -s, s, c;
  return R;
}

double wrapPi(double a) {
  if (!std::isfinite(a)) return a;
  double r = std::fmod(a, kTwoPi);
  if (r > kPi) r -= kTwoPi;
  if (r <= -kPi) r += kTwoPi;
  return r;
}

double designSize(const Design& d) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    s = std::max(s, d.base[i].norm());
    s = std::max(s, d.platform[i].norm());
    s = std::max(s, d.l1[i] + d.l2[i]);
  }
  return s;
}

Pose makePose(const Design& d, const Vec3& q, const Vec3& x) {
  Pose p;
  p.q = q;
  p.x = x;
  const Mat2 R = rotation(x.z());
  for (int i = 0; i < 3; ++i) {
    p.b[i] = d.base[i] + d.l1[i] * unit(q(i));
    p.c[i] = Vec2(x.x(), x.y()) + R * d.platform[i];
  }
  return p;
}

Vec3 constraints(const Design& d, const Vec3& q, const Vec3& x) {
  const Pose p = makePose(d, q, x);
  Vec3 c;
  for (int i = 0; i < 3; ++i) c(i) = (p.c[i] - p.b[i]).squaredNorm() - d.l2[i] * d.l2[i];
  return c;
}

double closureError(const Design& d, const Pose& pose) {
  double e = 0.0;
  for (int i = 0; i < 3; ++i) {
    e = std::max(e, std::fabs((pose.c[i] - pose.b[i]).norm() - d.l2[i]));
    e = std::max(e, std::fabs((pose.b[i] - d.base[i]).norm() - d.l1[i]));
  }
  return e;
}

VelocityMatrices computeVelocityMatrices(const Design& d, const Pose& pose) {
  VelocityMatrices m;
  const Vec2 p(pose.x.x(), pose.x.y());
  for (int i = 0; i < 3; ++i) {
    const Vec2 dv = pose.c[i] - pose.b[i];
    const Vec2 r = pose.c[i] - p;  // R(φ) c_i
    m.A(i, 0) = 2.0 * dv.x();
    m.A(i, 1) = 2.0 * dv.y();
    m.A(i, 2) = 2.0 * cross(r, dv);
    m.B(i, i) = -2.0 * cross(pose.b[i] - d.base[i], dv);
  }
  m.detA = m.A.determinant();
  m.detB = m.B(0, 0) * m.B(1, 1) * m.B(2, 2);
  return m;
}

Working workingOf(const Design& d, const Pose& pose) {
  Working w{};
  for (int i = 0; i < 3; ++i) {
    const Vec2 u = pose.b[i] - d.base[i], v = pose.c[i] - pose.b[i];
    const double c = cross(u, v), scale = u.norm() * v.norm();
    w[i] = std::fabs(c) <= kLabelTol * scale ? Sign::Zero : (c > 0.0 ? Sign::Plus : Sign::Minus);
  }
  return w;
}

namespace {

// Circle(A, l1) ∩ circle(C, l2): the foot m = A + a e, the offset h along n = perp(e).
struct LegGeometry {
  bool ok = false;
  bool merged = false;  // h = 0 within kBoundaryTol: stretched or folded
  Vec2 m, n;
  double h = 0.0;
  ReachInfo why;
};

LegGeometry legGeometry(const Design& d, int i, const Vec2& ci) {
  LegGeometry g;
  const Vec2 dv = ci - d.base[i];
  const double D = dv.norm(), l1 = d.l1[i], l2 = d.l2[i];
  const double far = l1 + l2, near = std::fabs(l1 - l2), tol = kBoundaryTol * far;
  g.why.leg = i + 1;
  g.why.value = D;
  if (!std::isfinite(D)) { g.why.why = Reach::NotFinite; return g; }
  if (D > far + tol) { g.why.why = Reach::TooFar; g.why.limit = far; return g; }
  if (D <= tol && near <= tol) { g.why.why = Reach::Indeterminate; g.why.limit = near; return g; }
  if (D < near - tol || D == 0.0) { g.why.why = Reach::TooClose; g.why.limit = near; return g; }
  const Vec2 e = dv / D;
  const double a = (l1 * l1 - l2 * l2 + D * D) / (2.0 * D);
  const double h2 = l1 * l1 - a * a;
  g.ok = true;
  g.m = d.base[i] + a * e;
  g.n = perp(e);
  if (h2 <= tol * l1) {
    g.merged = true;
    g.h = 0.0;
  } else {
    g.h = std::sqrt(h2);
  }
  return g;
}

}  // namespace

bool solveLeg(const Design& d, int leg, const Vec2& ci, Sign w, Vec2& bi, ReachInfo* why) {
  const LegGeometry g = legGeometry(d, leg, ci);
  if (!g.ok) {
    if (why) *why = g.why;
    return false;
  }
  const double s = w == Sign::Plus ? -1.0 : 1.0;  // w = −s
  bi = g.m + s * g.h * g.n;
  return true;
}

InverseSolutions solveInverse(const Design& d, const Vec3& x) {
  InverseSolutions out;
  if (!x.allFinite()) { out.reach.why = Reach::NotFinite; return out; }
  const Mat2 R = rotation(x.z());
  const Vec2 p(x.x(), x.y());
  std::array<LegGeometry, 3> g;
  std::array<Vec2, 3> c;
  for (int i = 0; i < 3; ++i) {
    c[i] = p + R * d.platform[i];
    g[i] = legGeometry(d, i, c[i]);
    if (!g[i].ok) { out.reach = g[i].why; return out; }
  }
  const Sign order[2] = {Sign::Plus, Sign::Minus};
  for (int k = 0; k < 8; ++k) {
    Working w{order[(k >> 2) & 1], order[(k >> 1) & 1], order[k & 1]};
    bool skip = false;
    for (int i = 0; i < 3; ++i) {
      if (g[i].merged) {
        if (w[i] == Sign::Minus) skip = true;
        w[i] = Sign::Zero;
      }
    }
    if (skip) continue;
    Pose& pose = out.pose[out.count];
    pose.x = x;
    for (int i = 0; i < 3; ++i) {
      const double s = w[i] == Sign::Plus ? -1.0 : (w[i] == Sign::Minus ? 1.0 : 0.0);
      pose.b[i] = g[i].m + s * g[i].h * g[i].n;
      pose.c[i] = c[i];
      const Vec2 u = pose.b[i] - d.base[i];
      pose.q(i) = wrapPi(std::atan2(u.y(), u.x()));
    }
    out.working[out.count] = w;
    ++out.count;
  }
  return out;
}

// ---- forward kinematics ----

bool refineForward(const Design& d, const Vec3& q, Vec3& x, int maxIter) {
  const double size = designSize(d), tol = kForwardClosureTol * size;
  std::array<Vec2, 3> b;
  for (int i = 0; i < 3; ++i) b[i] = d.base[i] + d.l1[i] * unit(q(i));
  for (int it = 0; it <= maxIter; ++it) {
    const Pose pose = makePose(d, q, x);
    double err = 0.0;
    Vec3 c;
    for (int i = 0; i < 3; ++i) {
      c(i) = (pose.c[i] - b[i]).squaredNorm() - d.l2[i] * d.l2[i];
      err = std::max(err, std::fabs((pose.c[i] - b[i]).norm() - d.l2[i]));
    }
    if (!(err <= 1e3 * size)) return false;
    if (err <= tol) return true;
    if (it == maxIter) break;
    const VelocityMatrices m = computeVelocityMatrices(d, pose);
    const SmallLu<3> lu(m.A);
    const Vec3 dx = lu.solve(c);
    if (!dx.allFinite()) return false;
    x -= dx;
  }
  return false;
}

namespace {

constexpr int kSamples = 16;        // > 2·6 + 1: the DFT is exact for degree ≤ 7
constexpr double kDegreeTol = 1e-12;  // a harmonic this small (relative) is absent
constexpr double kNearReal = 1e-2;  // |Im T| ≤ kNearReal (1 + |T|): a candidate root

struct FkContext {
  std::array<Vec2, 3> b;
  const Design* d = nullptr;
  // K_i(φ) = B_i − R(φ) c_i, M, r; F(φ) of the header
  double F(double phi) const {
    const Mat2 R = rotation(phi);
    Vec2 k[3];
    for (int i = 0; i < 3; ++i) k[i] = b[i] - R * d->platform[i];
    const double l0 = d->l2[0] * d->l2[0];
    Mat2 M;
    M.row(0) = 2.0 * (k[0] - k[1]).transpose();
    M.row(1) = 2.0 * (k[0] - k[2]).transpose();
    const Vec2 r(d->l2[1] * d->l2[1] - l0 - k[1].squaredNorm() + k[0].squaredNorm(),
                 d->l2[2] * d->l2[2] - l0 - k[2].squaredNorm() + k[0].squaredNorm());
    const double det = M.determinant();
    Mat2 adj;
    adj << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
    const Vec2 v = adj * r - det * k[0];
    return v.squaredNorm() - det * det * l0;
  }
};

using Poly = std::array<std::complex<double>, 13>;  // coefficients of T^0 … T^12

// (1 + iT)^m (1 − iT)^n, m + n ≤ 12.
Poly binomialProduct(int m, int n) {
  Poly a{}, b{}, out{};
  const std::complex<double> I(0.0, 1.0);
  for (int j = 0; j <= m; ++j) {
    double c = 1.0;
    for (int t = 1; t <= j; ++t) c = c * (m - t + 1) / t;
    a[j] = c * std::pow(I, j);
  }
  for (int j = 0; j <= n; ++j) {
    double c = 1.0;
    for (int t = 1; t <= j; ++t) c = c * (n - t + 1) / t;
    b[j] = c * std::pow(-I, j);
  }
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) out[i + j] += a[i] * b[j];
  return out;
}

using MatC = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;

// The eigenvalues of an upper Hessenberg matrix H (a companion matrix is one), exactly as
// Eigen::EigenSolver(H, false) finds them (the same scaling, Schur form and 2×2 blocks, so
// the same bits) without its Hessenberg reduction, which leaves such an H unchanged, and
// without its eigenvector code: 5.7 KB less wasm, 2.5 KB gzip (issue 12). False: no
// convergence, or a value not finite.
bool companionEigenvalues(const MatC& H, std::array<std::complex<double>, 12>& out) {
  const Eigen::Index n = H.rows();
  const double scale = H.cwiseAbs().maxCoeff();
  MatC T = MatC::Zero(n, n);
  if (!(scale < std::numeric_limits<double>::min())) {
    Eigen::RealSchur<MatC> schur(n);
    schur.computeFromHessenberg(MatC(H / scale), H, false);  // (H: the unused Q, as computeU is false)
    if (schur.info() != Eigen::Success) return false;
    T = schur.matrixT() * scale;
  }
  for (Eigen::Index i = 0; i < n;) {
    if (i == n - 1 || T(i + 1, i) == 0.0) {
      out[i] = T(i, i);
      if (!std::isfinite(T(i, i))) return false;
      ++i;
      continue;
    }
    // A 2×2 block: a complex pair; z = √|p² + t0 t1| without overflow (as EigenSolver).
    const double p = 0.5 * (T(i, i) - T(i + 1, i + 1));
    const double maxval = std::max(std::fabs(p), std::max(std::fabs(T(i + 1, i)), std::fabs(T(i, i + 1))));
    const double t0 = T(i + 1, i) / maxval, t1 = T(i, i + 1) / maxval, p0 = p / maxval;
    const double z = maxval * std::sqrt(std::fabs(p0 * p0 + t0 * t1));
    out[i] = std::complex<double>(T(i + 1, i + 1) + p, z);
    out[i + 1] = std::complex<double>(T(i + 1, i + 1) + p, -z);
    if (!std::isfinite(out[i].real()) || !std::isfinite(z)) return false;
    i += 2;
  }
  return true;
}

// Real roots (and near-real ones) of Σ c_k T^k, k ≤ deg.
int candidateRoots(const std::array<double, 13>& c, int deg, std::array<double, 12>& roots) {
  while (deg > 0 && c[deg] == 0.0) --deg;
  if (deg <= 0) return 0;
  // Scale T = σ S so that the first and last coefficients match in size.
  const double sigma = c[0] != 0.0 ? std::pow(std::fabs(c[0] / c[deg]), 1.0 / deg) : 1.0;
  MatC C = MatC::Zero(deg, deg);
  double sp = 1.0;
  std::array<double, 13> s{};
  for (int k = 0; k <= deg; ++k) {
    s[k] = c[k] * sp;
    sp *= sigma;
  }
  for (int k = 0; k < deg; ++k) C(0, k) = -s[deg - 1 - k] / s[deg];
  for (int k = 1; k < deg; ++k) C(k, k - 1) = 1.0;
  std::array<std::complex<double>, 12> eig{};
  if (!companionEigenvalues(C, eig)) return -1;
  int n = 0;
  for (int k = 0; k < deg; ++k) {
    const std::complex<double> z = eig[k] * sigma;
    if (std::fabs(z.imag()) <= kNearReal * (1.0 + std::abs(z))) roots[n++] = z.real();
  }
  return n;
}

}  // namespace

ForwardSolutions solveForward(const Design& d, const Vec3& q) {
  ForwardSolutions out;
  if (!q.allFinite()) { out.reach.why = Reach::NotFinite; return out; }
  FkContext ctx;
  ctx.d = &d;
  for (int i = 0; i < 3; ++i) ctx.b[i] = d.base[i] + d.l1[i] * unit(q(i));
  // Trigonometric coefficients of F from kSamples samples.
  std::array<double, kSamples> f{};
  int jMax = 0;
  for (int j = 0; j < kSamples; ++j) {
    f[j] = ctx.F(kTwoPi * j / kSamples);
    if (std::fabs(f[j]) > std::fabs(f[jMax])) jMax = j;
  }
  std::array<double, 7> a{}, b{};
  for (int k = 0; k <= 6; ++k) {
    for (int j = 0; j < kSamples; ++j) {
      const double t = kTwoPi * k * j / kSamples;
      a[k] += f[j] * std::cos(t);
      b[k] += f[j] * std::sin(t);
    }
    a[k] *= (k == 0 ? 1.0 : 2.0) / kSamples;
    b[k] *= 2.0 / kSamples;
  }
  // Shift the origin to φ0 so that T = ∞ (φ = φ0 + π) is the largest sample, not a root.
  const double phi0 = kTwoPi * jMax / kSamples - kPi;
  double big = 0.0;
  for (int k = 0; k <= 6; ++k) {
    const double ca = std::cos(k * phi0), sa = std::sin(k * phi0);
    const double ak = a[k] * ca + b[k] * sa, bk = b[k] * ca - a[k] * sa;
    a[k] = ak;
    b[k] = bk;
    big = std::max(big, std::fabs(ak) + std::fabs(bk));
  }
  if (!(big > 0.0) || !std::isfinite(big)) {
    out.reach.why = big == 0.0 ? Reach::Indeterminate : Reach::NotFinite;
    return out;
  }
  int N = 6;
  while (N > 0 && std::fabs(a[N]) + std::fabs(b[N]) <= kDegreeTol * big) --N;
  // (1 + T²)^N F = Σ_k a_k Re[(1+iT)^(N+k)(1−iT)^(N−k)] + b_k Im[...]
  std::array<double, 13> c{};
  for (int k = 0; k <= N; ++k) {
    const Poly p = binomialProduct(N + k, N - k);
    for (int t = 0; t <= 2 * N; ++t) c[t] += a[k] * p[t].real() + b[k] * p[t].imag();
  }
  std::array<double, 12> roots{};
  const int nr = candidateRoots(c, 2 * N, roots);
  // Polish every candidate from up to three seeds of p; keep the distinct solutions.
  const double size = designSize(d), merge = kForwardMergeTol * size;
  const double rp = std::max(platformCircumradius(d), 1e-3);
  std::array<Vec3, 24> found;
  int nf = 0;
  auto add = [&](Vec3 x) {
    if (!refineForward(d, q, x)) return;
    x.z() = wrapPi(x.z());
    for (int k = 0; k < nf; ++k)
      if ((found[k].head<2>() - x.head<2>()).norm() + rp * std::fabs(wrapPi(found[k].z() - x.z())) <= merge) return;
    if (nf < static_cast<int>(found.size())) found[nf++] = x;
  };
  for (int r = 0; r < nr; ++r) {
    const double phi = phi0 + 2.0 * std::atan(roots[r]);
    const Mat2 R = rotation(phi);
    Vec2 k[3];
    for (int i = 0; i < 3; ++i) k[i] = ctx.b[i] - R * d.platform[i];
    Mat2 M;
    M.row(0) = 2.0 * (k[0] - k[1]).transpose();
    M.row(1) = 2.0 * (k[0] - k[2]).transpose();
    const double l0 = d.l2[0] * d.l2[0];
    const Vec2 rr(d.l2[1] * d.l2[1] - l0 - k[1].squaredNorm() + k[0].squaredNorm(),
                  d.l2[2] * d.l2[2] - l0 - k[2].squaredNorm() + k[0].squaredNorm());
    const double det = M.determinant();
    const int before = nf;
    if (std::fabs(det) > 1e-9 * M.squaredNorm()) {
      const Vec2 p = M.partialPivLu().solve(rr);
      add(Vec3(p.x(), p.y(), phi));
    }
    if (nf == before) {  // ill-conditioned M or no convergence: seeds on circles 1 ∩ 2
      const Vec2 dv = k[1] - k[0];
      const double D = dv.norm();
      if (D > 0.0) {
        const Vec2 e = dv / D;
        const double a0 = (l0 - d.l2[1] * d.l2[1] + D * D) / (2.0 * D);
        const double h = std::sqrt(std::max(0.0, l0 - a0 * a0));
        const Vec2 m = k[0] + a0 * e;
        add(Vec3(m.x() + h * perp(e).x(), m.y() + h * perp(e).y(), phi));
        add(Vec3(m.x() - h * perp(e).x(), m.y() - h * perp(e).y(), phi));
      }
    }
  }
  smallSort(found.begin(), found.begin() + nf, [](const Vec3& u, const Vec3& v) {
    if (u.z() != v.z()) return u.z() < v.z();
    if (u.x() != v.x()) return u.x() < v.x();
    return u.y() < v.y();
  });
  out.count = std::min(nf, kMaxForward);
  for (int k = 0; k < out.count; ++k) {
    out.pose[k] = makePose(d, q, found[k]);
    out.working[k] = workingOf(d, out.pose[k]);
    out.detA[k] = computeVelocityMatrices(d, out.pose[k]).detA;
  }
  if (out.count == 0) {
    out.reach.why = Reach::TooFar;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double D = (ctx.b[i] - ctx.b[j]).norm();
        const double lim = d.l2[i] + d.l2[j] + (d.platform[i] - d.platform[j]).norm();
        if (D > lim && out.reach.leg == 0) {  // the first pair that cannot close
          out.reach.leg = 10 * (i + 1) + (j + 1);
          out.reach.value = D;
          out.reach.limit = lim;
        }
      }
  }
  return out;
}

std::string describe(const ReachInfo& r) {
  char buf[256];
  switch (r.why) {
    case Reach::Ok: return "";
    case Reach::NotFinite: return "not a finite number";
    case Reach::Indeterminate:
      std::snprintf(buf, sizeof buf, "leg %d: C%d = A%d with l1 = l2, the input angle is free", r.leg, r.leg, r.leg);
      return buf;
    case Reach::TooFar:
      if (r.leg >= 10) {
        std::snprintf(buf, sizeof buf, "no assembly mode: |B%dB%d| = %.4g m > l2_%d + l2_%d + |c%dc%d| = %.4g m",
                      r.leg / 10, r.leg % 10, r.value, r.leg / 10, r.leg % 10, r.leg / 10, r.leg % 10, r.limit);
        return buf;
      }
      if (r.leg == 0) return "no assembly mode: the three legs cannot close the loop for these inputs";
      std::snprintf(buf, sizeof buf, "leg %d cannot reach: |C%d - A%d| = %.4g m > l1 + l2 = %.4g m", r.leg, r.leg,
                    r.leg, r.value, r.limit);
      return buf;
    case Reach::TooClose:
      std::snprintf(buf, sizeof buf, "leg %d cannot fold that far: |C%d - A%d| = %.4g m < |l1 - l2| = %.4g m",
                    r.leg, r.leg, r.leg, r.value, r.limit);
      return buf;
  }
  return "";
}

}  // namespace fivebar::rrr
