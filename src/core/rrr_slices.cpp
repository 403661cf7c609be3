// Singularity slices of the 3-RRR (rrr/slices.hpp): closed-form serial arcs in the
// workspace slice, marching squares with refined vertices for everything else.
#include "fivebar/rrr/slices.hpp"

#include "fivebar/small_sort.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace fivebar::rrr {

namespace {

constexpr int kRefineIterations = 40;  // Illinois steps along one grid edge (stops earlier)
constexpr double kRefineParamTol = 1e-11;  // of a grid edge: ≈ 1e-12 rad or m, far below drawing

// A grid of nu × nv cells over [u0, u0 + nu du) × [v0, v0 + nv dv); periodic grids have
// nu × nv nodes (the last row wraps to the first), others (nu + 1) × (nv + 1).
struct Grid {
  int nu = 0, nv = 0;
  double u0 = 0, du = 0, v0 = 0, dv = 0;
  bool periodic = false;
  int NU() const { return periodic ? nu : nu + 1; }
  int NV() const { return periodic ? nv : nv + 1; }
  // i in [−1, NU], j in [−1, NV]: wraps without a division (this is the inner loop).
  int node(int i, int j) const {
    const int nu1 = NU(), nv1 = NV();
    i = i >= nu1 ? i - nu1 : (i < 0 ? i + nu1 : i);
    j = j >= nv1 ? j - nv1 : (j < 0 ? j + nv1 : j);
    return i + nu1 * j;
  }
  double u(int i) const { return u0 + i * du; }
  double v(int j) const { return v0 + j * dv; }
};

// Traces the zero set of one field on the grid. `val`/`def` hold the node values (stride
// `stride`, offset `off`); eval(u, v, value, mapped) evaluates anywhere (false: undefined).
// Emits polylines of mapped points through emit(points, closed).
template <class Eval, class Emit>
void march(const Grid& g, const std::vector<double>& val, const std::vector<std::uint8_t>& def, int stride,
           int off, std::uint8_t defMask, std::uint8_t ownMask, Eval&& eval, SliceSet& ws, Emit&& emit) {
  const int NU = g.NU(), NV = g.NV();
  const int nh = g.nu * NV, nvEdges = NU * g.nv;
  ws.edgeCross.assign(static_cast<size_t>(nh + nvEdges), -1);
  ws.crossMapped.clear();
  ws.crossChart.clear();
  Vec2 lastChart = Vec2::Zero();  // (u, v) of refine's last vertex
  auto value = [&](int n) { return val[static_cast<size_t>(n) * stride + off]; };
  auto ok = [&](int n) { return (def[static_cast<size_t>(n)] & defMask) == defMask; };
  auto refine = [&](double ua, double va, double ub, double vb, double fa, double fb, Vec2& mapped) {
    double ta = 0.0, tb = 1.0;
    int side = 0;
    double t = 0.5, f = 0.0;
    Vec2 m;
    bool any = false;
    for (int it = 0; it < kRefineIterations; ++it) {
      t = (ta * fb - tb * fa) / (fb - fa);
      if (!(t > ta && t < tb)) t = 0.5 * (ta + tb);
      if (!eval(ua + t * (ub - ua), va + t * (vb - va), f, m)) {  // undefined inside: bisect
        if (!any) return false;
        break;
      }
      any = true;
      mapped = m;
      lastChart = Vec2(ua + t * (ub - ua), va + t * (vb - va));
      if (f == 0.0 || tb - ta < kRefineParamTol) break;
      if ((f > 0.0) == (fb > 0.0)) {
        tb = t;
        fb = f;
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        ta = t;
        fa = f;
        if (side == 1) fb *= 0.5;
        side = 1;
      }
    }
    return true;
  };
  // With an ownership mask, only edges of owned cells are refined (the others belong to
  // another chart family).
  auto cellOwned = [&](int i, int j) {
    if (!ownMask) return true;
    if (!g.periodic && (i < 0 || j < 0 || i >= g.nu || j >= g.nv)) return false;
    return ((def[static_cast<size_t>(g.node(i, j))] | def[static_cast<size_t>(g.node(i + 1, j))] |
             def[static_cast<size_t>(g.node(i + 1, j + 1))] | def[static_cast<size_t>(g.node(i, j + 1))]) &
            ownMask) != 0;
  };
  // Cheap tests first (defined, sign change), ownership only for the few crossing edges.
  // Signs of the field at the nodes: +1, −1, or 0 where undefined. The loops below look
  // only at these and refine the few edges where the sign changes.
  const size_t nodes = static_cast<size_t>(NU) * static_cast<size_t>(NV);
  ws.signs.resize(nodes);
  for (size_t n = 0; n < nodes; ++n)
    ws.signs[n] = static_cast<std::int8_t>(ok(static_cast<int>(n)) ? (value(static_cast<int>(n)) > 0.0 ? 1 : -1) : 0);
  const std::int8_t* sg = ws.signs.data();
  auto edgeCrossing = [&](int e, int na, int nb, double ua, double va, double ub, double vb, int ci, int cj, int di,
                          int dj) {
    if (!cellOwned(ci, cj) && !cellOwned(ci - di, cj - dj)) return;
    Vec2 m;
    if (!refine(ua, va, ub, vb, value(na), value(nb), m)) return;
    ws.edgeCross[static_cast<size_t>(e)] = static_cast<int>(ws.crossMapped.size());
    ws.crossMapped.push_back(m);
    ws.crossChart.push_back(lastChart);
  };
  for (int j = 0; j < NV; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const int na = i + NU * j, nb = (i + 1 == NU ? 0 : i + 1) + NU * j;
      if (sg[na] == 0 || sg[nb] == 0 || sg[na] == sg[nb]) continue;
      edgeCrossing(i + g.nu * j, na, nb, g.u(i), g.v(j), g.u(i + 1), g.v(j), i, j, 0, 1);
    }
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < NU; ++i) {
      const int na = i + NU * j, nb = i + NU * (j + 1 == NV ? 0 : j + 1);
      if (sg[na] == 0 || sg[nb] == 0 || sg[na] == sg[nb]) continue;
      edgeCrossing(nh + i + NU * j, na, nb, g.u(i), g.v(j), g.u(i), g.v(j + 1), i, j, 1, 0);
    }
  const int nc = static_cast<int>(ws.crossMapped.size());
  ws.adjacency.assign(static_cast<size_t>(2 * nc), -1);
  auto link = [&](int a, int b) {
    if (a < 0 || b < 0) return;
    for (int s = 0; s < 2; ++s)
      if (ws.adjacency[static_cast<size_t>(2 * a + s)] < 0) { ws.adjacency[static_cast<size_t>(2 * a + s)] = b; break; }
    for (int s = 0; s < 2; ++s)
      if (ws.adjacency[static_cast<size_t>(2 * b + s)] < 0) { ws.adjacency[static_cast<size_t>(2 * b + s)] = a; break; }
  };
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const int i1 = i + 1 == NU ? 0 : i + 1, j1 = j + 1 == NV ? 0 : j + 1;
      const int n00 = i + NU * j, n10 = i1 + NU * j, n11 = i1 + NU * j1, n01 = i + NU * j1;
      const int s00 = sg[n00], s10 = sg[n10], s11 = sg[n11], s01 = sg[n01];
      if (s00 == 0 || s10 == 0 || s11 == 0 || s01 == 0) continue;
      if (s00 == s10 && s00 == s11 && s00 == s01) continue;
      if (!cellOwned(i, j)) continue;  // another chart family traces this cell
      const int e[4] = {ws.edgeCross[static_cast<size_t>(i + g.nu * j)],
                        ws.edgeCross[static_cast<size_t>(nh + i1 + NU * j)],
                        ws.edgeCross[static_cast<size_t>(i + g.nu * j1)],
                        ws.edgeCross[static_cast<size_t>(nh + i + NU * j)]};  // bottom, right, top, left
      int c[4], n = 0;
      for (int k = 0; k < 4; ++k)
        if (e[k] >= 0) c[n++] = k;
      if (n == 2) {
        link(e[c[0]], e[c[1]]);
      } else if (n == 4) {
        double fc = 0.0;
        Vec2 m;
        const bool p00 = s00 > 0;
        const bool centre = eval(g.u(i) + 0.5 * g.du, g.v(j) + 0.5 * g.dv, fc, m) ? (fc > 0.0) : p00;
        if (centre == p00) {
          link(e[0], e[1]);  // cut off n10
          link(e[2], e[3]);  // cut off n01
        } else {
          link(e[3], e[0]);  // cut off n00
          link(e[1], e[2]);  // cut off n11
        }
      }
    }
  ws.visited.assign(static_cast<size_t>(nc), 0);
  auto walk = [&](int start) {
    ws.chain.clear();
    ws.chartChain.clear();
    int prev = -1, cur = start;
    bool closed = false;
    while (cur >= 0) {
      ws.visited[static_cast<size_t>(cur)] = 1;
      ws.chain.push_back(ws.crossMapped[static_cast<size_t>(cur)]);
      ws.chartChain.push_back(ws.crossChart[static_cast<size_t>(cur)]);
      int next = -1;
      for (int s = 0; s < 2; ++s) {
        const int a = ws.adjacency[static_cast<size_t>(2 * cur + s)];
        if (a >= 0 && a != prev && !ws.visited[static_cast<size_t>(a)]) { next = a; break; }
        if (a == start && a != prev && ws.chain.size() > 2) closed = true;
      }
      prev = cur;
      cur = next;
    }
    if (closed) {
      ws.chain.push_back(ws.chain.front());
      ws.chartChain.push_back(ws.chartChain.front());
    }
    emit(ws.chain, closed);  // ws.chartChain holds the same vertices in chart coordinates
  };
  for (int k = 0; k < nc; ++k) {
    const bool end = ws.adjacency[static_cast<size_t>(2 * k)] < 0 || ws.adjacency[static_cast<size_t>(2 * k + 1)] < 0;
    if (end && !ws.visited[static_cast<size_t>(k)]) walk(k);
  }
  for (int k = 0; k < nc; ++k)
    if (!ws.visited[static_cast<size_t>(k)]) walk(k);
}

// Appends a polyline as curves, cut where a coordinate jumps by more than `jump` (the
// border of a periodic domain; jump = 0: never cut).
void appendCurve(SliceSet& out, const std::vector<Vec2>& pts, bool closed, SliceCurve proto, double jump) {
  size_t start = 0;
  bool cut = false;
  auto flush = [&](size_t a, size_t b, bool isClosed) {
    if (b <= a + 1) return;
    SliceCurve c = proto;
    c.begin = static_cast<std::uint32_t>(out.points.size());
    c.count = static_cast<std::uint32_t>(b - a);
    c.closed = isClosed;
    out.points.insert(out.points.end(), pts.begin() + static_cast<std::ptrdiff_t>(a), pts.begin() + static_cast<std::ptrdiff_t>(b));
    out.curves.push_back(c);
  };
  for (size_t k = 1; k < pts.size(); ++k) {
    if (jump > 0.0 && (pts[k] - pts[k - 1]).cwiseAbs().maxCoeff() > jump) {
      flush(start, k, false);
      start = k;
      cut = true;
    }
  }
  flush(start, pts.size(), closed && !cut);
}

// ---- workspace slice ----

struct LegRows {
  bool ok = false;
  Vec3 row[2];  // rows of A/2 for w = +, −
};

LegRows legRows(const Design& d, int i, const Vec2& p, const Mat2& R) {
  LegRows r;
  const Vec2 rc = R * d.platform[i], c = p + rc;
  const Vec2 dv = c - d.base[i];
  const double D = dv.norm(), l1 = d.l1[i], l2 = d.l2[i];
  if (!(D <= l1 + l2 && D >= std::fabs(l1 - l2)) || D == 0.0) return r;
  const Vec2 e = dv / D;
  const double a = (l1 * l1 - l2 * l2 + D * D) / (2.0 * D);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
  for (int s = 0; s < 2; ++s) {
    const Vec2 b = d.base[i] + a * e + (s == 0 ? -h : h) * perp(e);  // w = + is s = −1
    const Vec2 dd = c - b;
    r.row[s] = Vec3(dd.x(), dd.y(), cross(rc, dd));
  }
  r.ok = true;
  return r;
}

double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a.x() * (b.y() * c.z() - b.z() * c.y()) - a.y() * (b.x() * c.z() - b.z() * c.x()) +
         a.z() * (b.x() * c.y() - b.y() * c.x());
}

void serialArcs(const Design& d, double phi, SliceSet& out, const SliceSettings& s) {
  const Mat2 R = rotation(phi);
  std::array<Vec2, 3> k;
  std::array<double, 3> lo, hi;
  for (int i = 0; i < 3; ++i) {
    k[i] = d.base[i] - R * d.platform[i];
    lo[i] = std::fabs(d.l1[i] - d.l2[i]);
    hi[i] = d.l1[i] + d.l2[i];
  }
  const double tol = 1e-12 * designSize(d);
  auto inside = [&](const Vec2& p, int skip) {
    for (int j = 0; j < 3; ++j) {
      if (j == skip) continue;
      const double r = (p - k[j]).norm();
      if (r < lo[j] - tol || r > hi[j] + tol) return false;
    }
    return true;
  };
  std::vector<double> cuts;
  std::vector<Vec2> pts;
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 2; ++a) {
      const double r = a == 0 ? hi[i] : lo[i];
      if (r <= tol) continue;  // l1 = l2: the folded locus is the single point K_i
      cuts.assign(1, 0.0);
      for (int j = 0; j < 3; ++j) {
        if (j == i) continue;
        const Vec2 dv = k[j] - k[i];
        const double D = dv.norm();
        if (D == 0.0) continue;
        for (double rj : {lo[j], hi[j]}) {
          const double x = (r * r - rj * rj + D * D) / (2.0 * D);
          const double h2 = r * r - x * x;
          if (h2 < 0.0) continue;
          const double base = std::atan2(dv.y(), dv.x()), off = std::atan2(std::sqrt(h2), x);
          cuts.push_back(wrapTwoPi(base + off));
          cuts.push_back(wrapTwoPi(base - off));
        }
      }
      smallSort(cuts.begin(), cuts.end(), [](double u, double v) { return u < v; });  // ≤ 9 cuts
      cuts.push_back(kTwoPi);
      SliceCurve proto;
      proto.kind = LocusKind::Serial;
      proto.leg = i + 1;
      proto.alignment = a == 0 ? Alignment::Extended : Alignment::Folded;
      const bool whole = cuts.size() == 2;
      // Arcs between consecutive cuts whose midpoint lies in the other annuli; adjacent
      // inside arcs are merged, and the arc through angle 0 is joined across it.
      pts.clear();
      auto at = [&](double t) { return Vec2(k[i] + r * unit(t)); };
      std::vector<std::pair<double, double>> arcs;
      for (size_t c = 0; c + 1 < cuts.size(); ++c) {
        const double t0 = cuts[c], t1 = cuts[c + 1];
        if (t1 - t0 <= 0.0) continue;
        if (!inside(at(0.5 * (t0 + t1)), i)) continue;
        if (!arcs.empty() && arcs.back().second == t0) arcs.back().second = t1;
        else arcs.emplace_back(t0, t1);
      }
      if (arcs.size() > 1 && arcs.front().first == 0.0 && arcs.back().second == kTwoPi) {
        arcs.front().first = arcs.back().first - kTwoPi;
        arcs.pop_back();
      }
      for (const auto& [t0, t1] : arcs) {
        const int n = std::max(2, static_cast<int>(std::ceil((t1 - t0) / kTwoPi * s.arcSamples)));
        pts.clear();
        for (int m = 0; m <= n; ++m) pts.push_back(at(t0 + (t1 - t0) * m / n));
        const bool closed = whole && arcs.size() == 1 && t1 - t0 >= kTwoPi;
        if (closed) pts.back() = pts.front();
        appendCurve(out, pts, closed, proto, 0.0);
      }
    }
}

int clampGrid(int g) { return std::min(2048, std::max(8, g)); }

}  // namespace

bool workspaceDetA(const Design& d, const Vec2& p, double phi, const Working& w, double& detA) {
  const Mat2 R = rotation(phi);
  Vec3 rows[3];
  for (int i = 0; i < 3; ++i) {
    const LegRows r = legRows(d, i, p, R);
    if (!r.ok) return false;
    rows[i] = r.row[w[i] == Sign::Minus ? 1 : 0];
  }
  detA = 8.0 * det3(rows[0], rows[1], rows[2]);
  return true;
}

void computeWorkspaceSlice(const Design& d, double phi, SliceSet& out, const SliceSettings& s) {
  out.points.clear();
  out.curves.clear();
  out.lo = out.hi = Vec2::Zero();
  if (!std::isfinite(phi)) return;
  const Mat2 R = rotation(phi);
  Vec2 lo(-1e300, -1e300), hi(1e300, 1e300);
  for (int i = 0; i < 3; ++i) {
    const Vec2 k = d.base[i] - R * d.platform[i];
    const double r = d.l1[i] + d.l2[i];
    lo = lo.cwiseMax(Vec2(k.array() - r));
    hi = hi.cwiseMin(Vec2(k.array() + r));
  }
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) return;
  out.lo = lo;
  out.hi = hi;
  serialArcs(d, phi, out, s);
  Grid g;
  g.nu = g.nv = clampGrid(s.grid);
  // A small irrational offset keeps grid nodes off symmetric lines of the default design.
  const Vec2 pad = 1e-3 * (hi - lo);
  g.u0 = lo.x() - pad.x() * 0.731;
  g.v0 = lo.y() - pad.y() * 0.577;
  g.du = (hi.x() - lo.x() + 2.0 * pad.x()) / g.nu;
  g.dv = (hi.y() - lo.y() + 2.0 * pad.y()) / g.nv;
  const size_t nodes = static_cast<size_t>(g.NU()) * static_cast<size_t>(g.NV());
  out.values.assign(nodes * 8, 0.0);
  out.defined.assign(nodes, 0);
  for (int j = 0; j < g.NV(); ++j)
    for (int i = 0; i < g.NU(); ++i) {
      const Vec2 p(g.u(i), g.v(j));
      LegRows r[3];
      bool all = true;
      for (int l = 0; l < 3 && all; ++l) {
        r[l] = legRows(d, l, p, R);
        all = r[l].ok;
      }
      if (!all) continue;
      const size_t n = static_cast<size_t>(g.node(i, j));
      out.defined[n] = 1;
      for (int w = 0; w < 8; ++w)
        out.values[n * 8 + static_cast<size_t>(w)] =
            det3(r[0].row[(w >> 2) & 1], r[1].row[(w >> 1) & 1], r[2].row[w & 1]);
    }
  for (int w = 0; w < 8; ++w) {
    Working wm{(w >> 2) & 1 ? Sign::Minus : Sign::Plus, (w >> 1) & 1 ? Sign::Minus : Sign::Plus,
               w & 1 ? Sign::Minus : Sign::Plus};
    SliceCurve proto;
    proto.kind = LocusKind::Parallel;
    proto.working = wm;
    auto eval = [&](double u, double v, double& f, Vec2& m) {
      m = Vec2(u, v);
      return workspaceDetA(d, m, phi, wm, f);
    };
    march(g, out.values, out.defined, 8, w, 1, 0, eval, out,
          [&](const std::vector<Vec2>& pts, bool closed) { appendCurve(out, pts, closed, proto, 0.0); });
  }
}

// ---- joint slice ----

bool jointChartPose(const Design& d, double theta3, double theta1, double psi, int sigma, int tau, Pose& pose) {
  Pose p;
  p.b[0] = d.base[0] + d.l1[0] * unit(theta1);
  p.b[2] = d.base[2] + d.l1[2] * unit(theta3);
  p.c[0] = p.b[0] + d.l2[0] * unit(psi);
  const Vec2 e13 = d.platform[2] - d.platform[0];
  const double r13 = e13.norm();
  const Vec2 dv = p.b[2] - p.c[0];
  const double D = dv.norm(), r3 = d.l2[2];
  if (D == 0.0) return false;
  const double a = (r13 * r13 - r3 * r3 + D * D) / (2.0 * D), h2 = r13 * r13 - a * a;
  if (h2 < 0.0) return false;
  const Vec2 e = dv / D;
  p.c[2] = p.c[0] + a * e + (sigma > 0 ? 1.0 : -1.0) * std::sqrt(h2) * perp(e);
  const Vec2 f = p.c[2] - p.c[0];
  const double cphi = e13.dot(f) / (r13 * r13), sphi = cross(e13, f) / (r13 * r13);
  Mat2 R;
  R << cphi, -sphi, sphi, cphi;
  const Vec2 pos = p.c[0] - R * d.platform[0];
  p.c[1] = pos + R * d.platform[1];
  p.x = Vec3(pos.x(), pos.y(), std::atan2(sphi, cphi));
  if (!solveLeg(d, 1, p.c[1], tau > 0 ? Sign::Plus : Sign::Minus, p.b[1])) return false;
  for (int i = 0; i < 3; ++i) {
    const Vec2 u = p.b[i] - d.base[i];
    p.q(i) = std::atan2(u.y(), u.x());
  }
  p.q(2) = wrapPi(theta3);
  pose = p;
  return true;
}

namespace {

// Everything the joint slice needs at one chart point (θ1, ψ) of family f, root σ = ±.
// Family 0 pivots on leg 1 (ψ = angle of B1C1, C3 from circle(C1, |c1c3|) ∩ circle(B3, l2_3)),
// family 1 on leg 3 (ψ = angle of B3C3, C1 from circle(C3, |c1c3|) ∩ circle(B1, l2_1)).
// A family's chart degenerates where its circle intersection is tangent, i.e. where
// sin ∠(platform side C1C3, the other leg's distal bar) = 0; each point belongs to the family
// whose sine is larger there (`own`), so every curve is traced away from chart edges.
struct ChartSample {
  bool ok[2] = {false, false};       // σ chart defined
  bool reach2[2] = {false, false};   // leg 2 reaches (τ charts defined)
  bool own[2] = {false, false};      // this family owns the point
  double disc2[2] = {0, 0};          // leg 2: h² (m²), zero on its serial curve
  double cross3[2] = {0, 0};         // leg 3: cross(B3 − A3, C3 − B3)
  double cross1[2] = {0, 0};         // leg 1: cross(B1 − A1, C1 − B1)
  double detA[2][2] = {{0, 0}, {0, 0}};
  double theta2[2][2] = {{0, 0}, {0, 0}};  // [σ][τ]; at disc2 < 0 the foot point's angle
};

double absSin(const Vec2& a, const Vec2& b) {
  const double n = a.norm() * b.norm();
  return n > 0.0 ? std::fabs(cross(a, b)) / n : 0.0;
}

// b1 = B1(θ1), upsi = u(ψ); `only` ≥ 0 computes that root only; `angles` the θ2 values
// (needed for the mapped vertices, not for the grid's signs).
ChartSample chartSampleAt(const Design& d, int family, const Vec2& b1, const Vec2& b3, const Vec2& upsi, int only,
                          bool angles) {
  ChartSample cs;
  const Vec2 e13 = d.platform[2] - d.platform[0];
  const double r13sq = e13.squaredNorm();
  // pivot joint (C1 or C3), known; the other one on circle(pivot, r13) ∩ circle(B_other, l2_other)
  const Vec2 pivot = family == 0 ? Vec2(b1 + d.l2[0] * upsi) : Vec2(b3 + d.l2[2] * upsi);
  const Vec2 bo = family == 0 ? b3 : b1;
  const double ro = family == 0 ? d.l2[2] : d.l2[0];
  const Vec2 dv = bo - pivot;
  const double D = dv.norm();
  if (D == 0.0) return cs;
  const double a = (r13sq - ro * ro + D * D) / (2.0 * D), h2 = r13sq - a * a;
  if (h2 < 0.0) return cs;
  const Vec2 e = dv / D, n = perp(e);
  const double h = std::sqrt(h2);
  for (int s = 0; s < 2; ++s) {
    if (only >= 0 && s != only) continue;
    const Vec2 other = pivot + a * e + (s == 0 ? h : -h) * n;
    const Vec2 c1 = family == 0 ? pivot : other, c3 = family == 0 ? other : pivot;
    const Vec2 f = c3 - c1;
    const double cphi = e13.dot(f) / r13sq, sphi = cross(e13, f) / r13sq;
    Mat2 R;
    R << cphi, -sphi, sphi, cphi;
    const Vec2 pos = c1 - R * d.platform[0];
    const Vec2 c2 = pos + R * d.platform[1];
    cs.ok[s] = true;
    cs.own[s] = family == 0 ? absSin(f, b3 - c3) >= absSin(f, b1 - c1) : absSin(f, b1 - c1) > absSin(f, b3 - c3);
    cs.cross1[s] = cross(b1 - d.base[0], c1 - b1);
    cs.cross3[s] = cross(b3 - d.base[2], c3 - b3);
    // Leg 2.
    const Vec2 d2 = c2 - d.base[1];
    const double D2 = d2.norm(), l1 = d.l1[1], l2 = d.l2[1];
    const Vec2 e2 = D2 > 0.0 ? Vec2(d2 / D2) : Vec2(1.0, 0.0);
    const double a2 = D2 > 0.0 ? (l1 * l1 - l2 * l2 + D2 * D2) / (2.0 * D2) : 0.0;
    cs.disc2[s] = l1 * l1 - a2 * a2;
    cs.reach2[s] = cs.disc2[s] >= 0.0 && D2 > 0.0;
    const double h2l = std::sqrt(std::max(0.0, cs.disc2[s]));
    const Vec3 row1(c1.x() - b1.x(), c1.y() - b1.y(), cross(c1 - pos, c1 - b1));
    const Vec3 row3(c3.x() - b3.x(), c3.y() - b3.y(), cross(c3 - pos, c3 - b3));
    for (int t = 0; t < 2; ++t) {
      const Vec2 b2 = d.base[1] + a2 * e2 + (t == 0 ? -h2l : h2l) * perp(e2);  // τ = + is w2 = +
      if (angles) {
        const Vec2 u = b2 - d.base[1];
        cs.theta2[s][t] = std::atan2(u.y(), u.x());
      }
      const Vec2 row2v = c2 - b2;
      const Vec3 row2(row2v.x(), row2v.y(), cross(c2 - pos, row2v));
      cs.detA[s][t] = 8.0 * det3(row1, row2, row3);
    }
  }
  return cs;
}

ChartSample chartSample(const Design& d, int family, const Vec2& b3, double theta1, double psi, int only) {
  return chartSampleAt(d, family, d.base[0] + d.l1[0] * unit(theta1), b3, unit(psi), only, true);
}

// Joins open ends of the charts τ = + and τ = − that face each other across leg 2's fold
// (see computeJointSlice) with a 3-vertex polyline through the exact crossing point.
void bridgeFold(const Design& d, int family, int sg, int field, const Vec2& b3, double cell, const SliceCurve& proto,
                SliceSet& out) {
  auto fields = [&](const Vec2& z, Vec2& gval, Vec2& mapped) {
    const ChartSample cs = chartSample(d, family, b3, z.x(), z.y(), sg);
    if (!cs.ok[sg]) return false;
    gval = Vec2(cs.disc2[sg], field == 0 ? cs.detA[sg][0] : (field == 1 ? cs.cross1[sg] : cs.cross3[sg]));
    mapped = Vec2(wrapPi(z.x()), wrapPi(cs.theta2[sg][0]));
    return true;
  };
  std::vector<SliceSet::OpenEnd>& ends = out.ends;
  std::vector<std::uint8_t> used(ends.size(), 0);
  std::vector<Vec2> pts(3);
  for (size_t a = 0; a < ends.size(); ++a) {
    if (used[a] || ends[a].tau != 0) continue;
    size_t best = ends.size();
    double bestD = 3.0 * cell;  // each side stops within a cell of the fold, at any angle
    Vec2 bz = Vec2::Zero();
    for (size_t b = 0; b < ends.size(); ++b) {
      if (used[b] || ends[b].tau != 1) continue;
      const Vec2 z(unwrapNear(ends[b].chart.x(), ends[a].chart.x()), unwrapNear(ends[b].chart.y(), ends[a].chart.y()));
      const double dist = (z - ends[a].chart).norm();
      if (dist < bestD) { bestD = dist; best = b; bz = z; }
    }
    if (best == ends.size()) continue;
    // Newton on (disc2, field) = 0 from the midpoint, finite-difference Jacobian.
    const Vec2 z0 = 0.5 * (ends[a].chart + bz);
    Vec2 z = z0, gz = Vec2::Zero(), mapped = Vec2::Zero();
    bool converged = false;
    for (int it = 0; it < 20 && fields(z, gz, mapped); ++it) {
      Mat2 Jm = Mat2::Zero();
      bool okJ = true;
      for (int k = 0; k < 2 && okJ; ++k) {
        Vec2 dz = Vec2::Zero(), gp = Vec2::Zero(), gm = Vec2::Zero(), mm = Vec2::Zero();
        dz(k) = 1e-7;
        okJ = fields(z + dz, gp, mm) && fields(z - dz, gm, mm);
        Jm.col(k) = (gp - gm) / 2e-7;
      }
      const double det = Jm.determinant();
      if (!okJ || !(std::fabs(det) > 0.0)) break;
      const Vec2 step = Jm.inverse() * gz;
      z -= step;
      if (!((z - z0).norm() < 3.0 * cell)) break;
      if (step.norm() < 1e-13) { converged = fields(z, gz, mapped); break; }
    }
    if (!converged) continue;
    used[a] = used[best] = 1;
    pts[0] = ends[a].mapped;
    pts[1] = mapped;
    pts[2] = ends[best].mapped;
    appendCurve(out, pts, false, proto, kPi);
  }
}

}  // namespace

void computeJointSlice(const Design& d, double theta3, SliceSet& out, const SliceSettings& s) {
  out.points.clear();
  out.curves.clear();
  out.lo = Vec2(-kPi, -kPi);
  out.hi = Vec2(kPi, kPi);
  if (!std::isfinite(theta3)) return;
  Grid g;
  g.periodic = true;
  g.nu = g.nv = clampGrid(s.grid);
  g.du = g.dv = kTwoPi / g.nu;
  g.u0 = -kPi;
  g.v0 = -kPi + 0.5 * g.dv;  // ψ nodes never equal θ1 nodes (leg 1's curve is ψ = θ1 (+π))
  const Vec2 b3 = d.base[2] + d.l1[2] * unit(theta3);
  const size_t nodes = static_cast<size_t>(g.nu) * static_cast<size_t>(g.nv);
  // Fields per node: [σ][field], field 0 detA τ+, 1 detA τ−, 2 cross1, 3 cross3, 4 disc2.
  constexpr int kFields = 5, kStride = 2 * kFields;
  // u(θ1) and u(ψ) of the grid lines, once.
  out.chain.resize(static_cast<size_t>(g.nu + g.nv));
  for (int i = 0; i < g.nu; ++i) out.chain[static_cast<size_t>(i)] = d.base[0] + d.l1[0] * unit(g.u(i));
  for (int j = 0; j < g.nv; ++j) out.chain[static_cast<size_t>(g.nu + j)] = unit(g.v(j));
  const std::vector<Vec2> lines = out.chain;
  for (int family = 0; family < 2; ++family) {
    out.values.assign(nodes * kStride, 0.0);
    out.defined.assign(nodes, 0);
    for (int j = 0; j < g.nv; ++j)
      for (int i = 0; i < g.nu; ++i) {
        const ChartSample cs = chartSampleAt(d, family, lines[static_cast<size_t>(i)], b3,
                                             lines[static_cast<size_t>(g.nu + j)], -1, false);
        const size_t n = static_cast<size_t>(g.node(i, j));
        std::uint8_t mask = 0;
        for (int sg = 0; sg < 2; ++sg) {
          if (!cs.ok[sg]) continue;
          mask |= static_cast<std::uint8_t>(1u << sg);                      // bit σ: chart defined
          if (cs.reach2[sg]) mask |= static_cast<std::uint8_t>(4u << sg);   // bit 2+σ: leg 2 reaches
          if (cs.own[sg]) mask |= static_cast<std::uint8_t>(16u << sg);     // bit 4+σ: owned
          double* v = &out.values[n * kStride + static_cast<size_t>(sg * kFields)];
          v[0] = cs.detA[sg][0];
          v[1] = cs.detA[sg][1];
          v[2] = cs.cross1[sg];
          v[3] = cs.cross3[sg];
          v[4] = cs.disc2[sg];
        }
        out.defined[n] = mask;
      }
    for (int sg = 0; sg < 2; ++sg) {
      const std::uint8_t chart = static_cast<std::uint8_t>(1u << sg);
      const std::uint8_t both = static_cast<std::uint8_t>(chart | (4u << sg));
      const std::uint8_t own = static_cast<std::uint8_t>(16u << sg);
      // Parallel, serial leg 1, serial leg 3 on the charts (σ, τ = ±). A curve that crosses
      // leg 2's serial curve (the fold where τ = + meets τ = −) leaves one chart for the other;
      // marching stops each side within a cell of the fold, so the two open ends are bridged
      // through the exact crossing point (disc2 = 0 and the field = 0, Newton in (θ1, ψ)).
      for (int f = 0; f < 3; ++f) {
        SliceCurve proto;
        proto.kind = f == 0 ? LocusKind::Parallel : LocusKind::Serial;
        proto.leg = f == 0 ? 0 : (f == 1 ? 1 : 3);
        out.ends.clear();
        for (int t = 0; t < 2; ++t) {
          const int fields[3] = {t, 2, 3};
          auto eval = [&](double u, double v, double& val, Vec2& m) {
            const ChartSample cs = chartSample(d, family, b3, u, v, sg);
            if (!cs.ok[sg] || !cs.reach2[sg]) return false;
            val = f == 0 ? cs.detA[sg][t] : (f == 1 ? cs.cross1[sg] : cs.cross3[sg]);
            m = Vec2(wrapPi(u), wrapPi(cs.theta2[sg][t]));
            return true;
          };
          march(g, out.values, out.defined, kStride, sg * kFields + fields[f], both, own, eval, out,
                [&](const std::vector<Vec2>& pts, bool closed) {
                  appendCurve(out, pts, closed, proto, kPi);
                  if (closed || pts.empty()) return;
                  out.ends.push_back({out.chartChain.front(), pts.front(), t});
                  out.ends.push_back({out.chartChain.back(), pts.back(), t});
                });
        }
        bridgeFold(d, family, sg, f, b3, g.du, proto, out);
      }
      // Serial leg 2: its discriminant on chart σ (both τ meet there).
      SliceCurve proto;
      proto.kind = LocusKind::Serial;
      proto.leg = 2;
      auto eval = [&](double u, double v, double& val, Vec2& m) {
        const ChartSample cs = chartSample(d, family, b3, u, v, sg);
        if (!cs.ok[sg]) return false;
        val = cs.disc2[sg];
        m = Vec2(wrapPi(u), wrapPi(cs.theta2[sg][0]));
        return true;
      };
      march(g, out.values, out.defined, kStride, sg * kFields + 4, chart, own, eval, out,
            [&](const std::vector<Vec2>& pts, bool closed) { appendCurve(out, pts, closed, proto, kPi); });
    }
  }
}

}  // namespace fivebar::rrr
