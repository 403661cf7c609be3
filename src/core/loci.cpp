// Singularity loci by analytic parametrisation, eqs. (9), (10); the method is in loci.hpp.
// Circle family: moving centre M(t) = c0 + ρ u(t) with radius rm, fixed circle (F, rf).
//   D²(t) = |c0 − F|² + ρ² + 2ρ (c0 − F)·u(t) = α + β cos(t − ω)
// Roots exist iff (rf − rm)² ≤ D² ≤ (rf + rm)²: solved for cos(t − ω) in closed form.
// Root σ = ±1: X = F + a e + σ h perp(e), e = (M − F)/D, a = (rf² − rm² + D²)/(2D), h² = rf² − a².
#include "fivebar/loci.hpp"

#include "fivebar/small_sort.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar {

namespace {

struct CircleFamily {
  Vec2 c0 = Vec2::Zero();
  double rho = 0.0, rm = 0.0;
  Vec2 F = Vec2::Zero();
  double rf = 0.0;
  LocusKind kind = LocusKind::Serial;
  int leg = 0;
  Alignment align = Alignment::Extended;
};

CircleFamily familyOf(const Design& d, int index) {
  const Vec2 a1(0.0, 0.0), a2(d.l5, 0.0);
  CircleFamily f;
  switch (index) {
    case 0: f = {a1, d.l1 + d.l2, d.l3, a2, d.l4, LocusKind::Serial, 1, Alignment::Extended}; break;
    case 1: f = {a1, d.l1 - d.l2, d.l3, a2, d.l4, LocusKind::Serial, 1, Alignment::Folded}; break;
    case 2: f = {a2, d.l4 + d.l3, d.l2, a1, d.l1, LocusKind::Serial, 2, Alignment::Extended}; break;
    case 3: f = {a2, d.l4 - d.l3, d.l2, a1, d.l1, LocusKind::Serial, 2, Alignment::Folded}; break;
    case 4: f = {a1, d.l1, d.l2 + d.l3, a2, d.l4, LocusKind::Parallel, 0, Alignment::Extended}; break;
    default: f = {a1, d.l1, std::fabs(d.l2 - d.l3), a2, d.l4, LocusKind::Parallel, 0, Alignment::Folded}; break;
  }
  return f;
}
constexpr int kFamilies = 6;

struct Sample {
  Vec2 q = Vec2::Zero(), p = Vec2::Zero();
  Branch labels;
};

double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// The configuration at parameter t on root σ (σ = 0: the turning point, h = 0); false only
// where the family is undefined.
bool evalFamily(const Design& d, const CircleFamily& f, double t, int sigma, Sample& s) {
  const Vec2 u = unit(t);
  const Vec2 M = f.c0 + f.rho * u;
  Vec2 e = M - f.F;
  const double D = e.norm();
  if (!(D > 0.0)) return false;
  e /= D;
  const double a = (f.rf * f.rf - f.rm * f.rm + D * D) / (2.0 * D);
  const double h2 = f.rf * f.rf - a * a;
  const double h = h2 > 0.0 ? std::sqrt(h2) : 0.0;
  const Vec2 X = f.F + a * e + (sigma * h) * perp(e);
  const Vec2 a2(d.l5, 0.0);
  Pose pose;
  if (f.kind == LocusKind::Serial && f.leg == 1) {
    pose = Pose{Vec2(t, angleOf(X - a2)), M, d.l1 * u, X};
  } else if (f.kind == LocusKind::Serial) {
    pose = Pose{Vec2(angleOf(X), t), M, X, a2 + d.l4 * u};
  } else {
    const Vec2 ev = f.rm > 0.0 ? Vec2((X - M) / f.rm) : Vec2(e);
    const bool forward = f.align == Alignment::Extended || d.l2 >= d.l3;
    pose = Pose{Vec2(t, angleOf(X - a2)), M + (forward ? d.l2 : -d.l2) * ev, M, X};
  }
  s.q = pose.q;
  s.p = pose.p;
  s.labels = branchOf(d, pose);
  return true;
}

// t-intervals where the family has real roots. Returns the number of arcs (0, 1, 2);
// full = the whole circle (then arcs is unused).
int validArcs(const CircleFamily& f, double arcs[2][2], bool& full) {
  full = false;
  const Vec2 w = f.c0 - f.F;
  const double W = w.norm();
  double omega = angleOf(w);
  const double alpha = W * W + f.rho * f.rho;
  double beta = 2.0 * f.rho * W;
  const double lo2 = (f.rf - f.rm) * (f.rf - f.rm), hi2 = (f.rf + f.rm) * (f.rf + f.rm);
  const double scale = alpha + hi2;
  if (std::fabs(beta) <= 1e-14 * scale) {  // D constant
    full = alpha >= lo2 - 1e-14 * scale && alpha <= hi2 + 1e-14 * scale;
    return 0;
  }
  if (beta < 0.0) { beta = -beta; omega += kPi; }
  const double cLo = (lo2 - alpha) / beta, cHi = (hi2 - alpha) / beta;
  if (cLo > 1.0 || cHi < -1.0 || cLo > cHi) return 0;
  if (cLo <= -1.0 && cHi >= 1.0) { full = true; return 0; }
  const double psi1 = std::acos(std::min(cHi, 1.0)), psi2 = std::acos(std::max(cLo, -1.0));
  if (cHi >= 1.0) { arcs[0][0] = omega - psi2; arcs[0][1] = omega + psi2; return 1; }
  if (cLo <= -1.0) { arcs[0][0] = omega + psi1; arcs[0][1] = omega + kTwoPi - psi1; return 1; }
  arcs[0][0] = omega + psi1; arcs[0][1] = omega + psi2;
  arcs[1][0] = omega - psi2; arcs[1][1] = omega - psi1;
  return 2;
}

enum class Key : std::uint8_t { None, Assembly, Working };

int keyOf(Key k, const Branch& b) {
  if (k == Key::Assembly) return static_cast<int>(b.assembly);
  if (k == Key::Working) {
    if (b.working1 == Sign::Zero || b.working2 == Sign::Zero) return 0;
    return 3 * static_cast<int>(b.working1) + static_cast<int>(b.working2);
  }
  return 0;
}

constexpr int kBisections = 60;

struct Emitter {
  const Design& d;
  const CircleFamily& f;
  LociSet& out;
  LociPlane plane;
  Key key;
  double lo;  // joint domain lower bound

  Vec2 coord(const Sample& s) const { return plane == LociPlane::Joint ? s.q : s.p; }
  double cellOf(double v) const { return std::floor((v - lo) / kTwoPi); }

  void startPiece(const LocusCurve& tmpl, const Vec2& pt) {
    LocusCurve c = tmpl;
    c.begin = static_cast<std::uint32_t>(out.scratchPoints.size());
    out.scratchCurves.push_back(c);
    out.scratchPoints.push_back(pt);
  }
  void endPiece(int keyValue) {
    LocusCurve& c = out.scratchCurves.back();
    c.count = static_cast<std::uint32_t>(out.scratchPoints.size()) - c.begin;
    tagKey(c, keyValue);
  }
  void tagKey(LocusCurve& c, int k) const {
    if (key == Key::Assembly) c.assembly = static_cast<Sign>(k);
    if (key == Key::Working && k != 0) {
      const int w1 = k > 1 ? 1 : (k < -1 ? -1 : 0);
      c.working1 = static_cast<Sign>(w1);
      c.working2 = static_cast<Sign>(k - 3 * w1);
    }
  }

  // Samples [0, n) of the scratch arrays; loop: sample n−1 equals sample 0.
  void run(int n, bool loop, const LocusCurve& tmpl) {
    out.scratchPoints.clear();
    out.scratchCurves.clear();
    const bool joint = plane == LociPlane::Joint;
    Vec2 ua = joint ? out.scratchQ[0] : out.scratchP[0];  // unwrapped coordinate
    double cell[2] = {0.0, 0.0};
    if (joint) { cell[0] = cellOf(ua.x()); cell[1] = cellOf(ua.y()); }
    const double hi = lo + kTwoPi;
    auto clampDomain = [&](double v) { return v < lo ? lo : (v > hi ? hi : v); };  // rounding only
    auto wrapped = [&](const Vec2& v) {
      if (!joint) return v;
      return Vec2(clampDomain(v.x() - kTwoPi * cell[0]), clampDomain(v.y() - kTwoPi * cell[1]));
    };
    int keyCur = keyOf(key, out.scratchLabels[0]);
    startPiece(tmpl, wrapped(ua));
    int pieces = 1;
    Sample s;
    for (int j = 1; j < n; ++j) {
      const double ta = out.scratchT[j - 1], tb = out.scratchT[j];
      const int sig = out.scratchRoot[j] != 0 ? out.scratchRoot[j] : out.scratchRoot[j - 1];
      Vec2 ub = joint ? out.scratchQ[j] : out.scratchP[j];
      if (joint) ub = Vec2(unwrapNear(ub.x(), ua.x()), unwrapNear(ub.y(), ua.y()));
      const int kb = keyOf(key, out.scratchLabels[j]);
      // Events in this segment: border crossings of θ1 / θ2, a label change.
      struct Event { double s; int what; };  // what: 0, 1 coordinate; 2 key
      Event ev[3];
      int ne = 0;
      for (int c = 0; joint && c < 2; ++c) {
        const double ca = cellOf(ua[c]), cb = cellOf(ub[c]);
        if (ca == cb) continue;
        double l = 0.0, h = 1.0;
        for (int it = 0; it < kBisections; ++it) {
          const double m = 0.5 * (l + h);
          evalFamily(d, f, ta + m * (tb - ta), sig, s);
          (cellOf(unwrapNear(coord(s)[c], ua[c])) == ca ? l : h) = m;
        }
        ev[ne++] = {h, c};
      }
      if (key != Key::None && kb != 0 && keyCur != 0 && kb != keyCur) {
        double l = 0.0, h = 1.0;
        for (int it = 0; it < kBisections; ++it) {
          const double m = 0.5 * (l + h);
          evalFamily(d, f, ta + m * (tb - ta), sig, s);
          const int km = keyOf(key, s.labels);
          (km == keyCur || km == 0 ? l : h) = m;
        }
        ev[ne++] = {l, 2};
      }
      for (int a = 1; a < ne; ++a)  // ≤ 3 events: insertion sort by position in the segment
        for (int b = a; b > 0 && ev[b].s < ev[b - 1].s; --b) std::swap(ev[b], ev[b - 1]);
      for (int e = 0; e < ne; ++e) {
        evalFamily(d, f, ta + ev[e].s * (tb - ta), sig, s);
        Vec2 pu = coord(s);
        if (joint) pu = Vec2(unwrapNear(pu.x(), ua.x()), unwrapNear(pu.y(), ua.y()));
        if (ev[e].what < 2) {
          const int c = ev[e].what;
          const double cb = cellOf(ub[c]);
          const bool up = cb > cell[c];
          Vec2 w = wrapped(pu);
          w[c] = up ? hi : lo;  // on the border exactly (the vertex moves by rounding only)
          out.scratchPoints.push_back(w);
          endPiece(keyCur);
          cell[c] = cb;
          w[c] = up ? lo : hi;
          startPiece(tmpl, w);
        } else {
          out.scratchPoints.push_back(wrapped(pu));
          endPiece(keyCur);
          keyCur = kb;
          startPiece(tmpl, wrapped(pu));
        }
        ++pieces;
      }
      out.scratchPoints.push_back(wrapped(ub));
      if (keyCur == 0) keyCur = kb;
      ua = ub;
    }
    endPiece(keyCur);
    copyOut(loop, pieces);
  }

  // Appends the scratch pieces to the result; a split loop's last and first pieces are one.
  void copyOut(bool loop, int pieces) {
    auto append = [&](const LocusCurve& c, std::uint32_t skip) {
      for (std::uint32_t i = c.begin + skip; i < c.begin + c.count; ++i)
        out.points.push_back(out.scratchPoints[i]);
    };
    if (pieces == 1) {
      LocusCurve c = out.scratchCurves[0];
      c.begin = static_cast<std::uint32_t>(out.points.size());
      c.closed = loop;
      if (c.count >= 2) { append(out.scratchCurves[0], 0); out.curves.push_back(c); }
      return;
    }
    const int last = pieces - 1;
    // The loop start joins the last piece to the first unless a label changes exactly there
    // (parallel loops start at a turning point, where the working mode of leg 2 flips).
    const LocusCurve& c0 = out.scratchCurves[0];
    const LocusCurve& cl = out.scratchCurves[last];
    auto same = [](Sign a, Sign b) { return a == Sign::Zero || b == Sign::Zero || a == b; };
    const bool merge = loop && same(c0.assembly, cl.assembly) && same(c0.working1, cl.working1) &&
                       same(c0.working2, cl.working2);
    loop = merge;
    for (int i = loop ? 1 : 0; i < pieces; ++i) {
      LocusCurve c = out.scratchCurves[i];
      c.begin = static_cast<std::uint32_t>(out.points.size());
      c.closed = false;
      append(out.scratchCurves[i], 0);
      if (loop && i == last) {
        append(out.scratchCurves[0], 1);
        if (c.assembly == Sign::Zero) c.assembly = c0.assembly;
        if (c.working1 == Sign::Zero) { c.working1 = c0.working1; c.working2 = c0.working2; }
      }
      c.count = static_cast<std::uint32_t>(out.points.size()) - c.begin;
      if (c.count >= 2) out.curves.push_back(c);
      else out.points.resize(c.begin);
    }
  }
};

void pushIsolated(LociSet& out, const LocusCurve& tmpl, const Vec2& pt) {
  LocusCurve c = tmpl;
  c.begin = static_cast<std::uint32_t>(out.points.size());
  c.count = 1;
  c.isolated = true;
  out.points.push_back(pt);
  out.curves.push_back(c);
}

double wrapInto(double a, double lo) { return lo + wrapTwoPi(a - lo); }

}  // namespace

void computeLoci(const Design& d, LociSet& out, const LociSettings& settings) {
  out.points.clear();
  out.curves.clear();
  if (!checkDesign(d).ok) return;
  // Bounded both ways: too few samples miss turning points, too many exhaust memory.
  constexpr int kMaxSamplesPerTurn = 1 << 16;
  const int N = std::clamp(settings.samplesPerTurn, 16, kMaxSamplesPerTurn);
  const double lo = settings.domain == JointDomain::ZeroToTwoPi ? 0.0 : -kPi;
  constexpr int kMinArcSamples = 8;
  for (int fi = 0; fi < kFamilies; ++fi) {
    const CircleFamily f = familyOf(d, fi);
    LocusCurve tmpl;
    tmpl.kind = f.kind;
    tmpl.leg = f.leg;
    tmpl.alignment = f.align;
    const double scale = d.l1 + d.l2 + d.l3 + d.l4;
    if (f.kind == LocusKind::Parallel && f.rm <= 1e-12 * scale) {
      // l2 = l3 folded: B1 = B2 only where |B1 − A2| = l4, isolated joint-plane points.
      double arcs[2][2];
      bool full = false;
      CircleFamily g = f;
      g.rm = 0.0;
      const int na = validArcs(g, arcs, full);
      Sample s;
      for (int a = 0; a < na; ++a)
        for (int e = 0; e < 2; ++e) {
          if (e == 1 && arcs[a][1] - arcs[a][0] < 1e-12) continue;
          if (!evalFamily(d, g, arcs[a][e], 1, s)) continue;
          tmpl.plane = LociPlane::Joint;
          pushIsolated(out, tmpl, Vec2(wrapInto(s.q.x(), lo), wrapInto(s.q.y(), lo)));
        }
      continue;
    }
    double arcs[2][2];
    bool full = false;
    const int na = validArcs(f, arcs, full);
    const int loops = full ? 2 : na;
    for (int L = 0; L < loops; ++L) {
      // Parameter list of one loop: an arc goes out on root + and back on root −.
      out.scratchT.clear();
      out.scratchRoot.clear();
      int halfEnd = 0;  // samples [0, halfEnd) are the root-+ half (for the workspace serial arc)
      if (full) {
        const int sig = L == 0 ? 1 : -1;
        for (int j = 0; j <= N; ++j) {
          out.scratchT.push_back(lo + kTwoPi * j / N);
          out.scratchRoot.push_back(static_cast<std::int8_t>(sig));
        }
        halfEnd = N + 1;
      } else {
        const double ta = arcs[L][0], tb = arcs[L][1];
        const int n = std::max(kMinArcSamples,
                               static_cast<int>(std::ceil(N * (tb - ta) / kTwoPi)));
        // Root 0 at the two ends: the exact turning point (h = 0), so both halves share it.
        for (int j = 0; j <= n; ++j) {
          out.scratchT.push_back(j == n ? tb : ta + (tb - ta) * 0.5 * (1.0 - std::cos(kPi * j / n)));
          out.scratchRoot.push_back(static_cast<std::int8_t>(j == 0 || j == n ? 0 : 1));
        }
        halfEnd = n + 1;
        for (int j = n - 1; j >= 0; --j) {
          out.scratchT.push_back(out.scratchT[j]);
          out.scratchRoot.push_back(static_cast<std::int8_t>(j == 0 ? 0 : -1));
        }
      }
      const int n = static_cast<int>(out.scratchT.size());
      out.scratchQ.resize(n);
      out.scratchP.resize(n);
      out.scratchLabels.resize(n);
      Sample s;
      for (int j = 0; j < n; ++j) {
        evalFamily(d, f, out.scratchT[j], out.scratchRoot[j], s);
        out.scratchQ[j] = s.q;
        out.scratchP[j] = s.p;
        out.scratchLabels[j] = s.labels;
      }
      // Joint plane.
      tmpl.plane = LociPlane::Joint;
      Emitter ej{d, f, out, LociPlane::Joint, f.kind == LocusKind::Serial ? Key::Assembly : Key::None, lo};
      ej.run(n, true, tmpl);
      // Workspace plane.
      tmpl.plane = LociPlane::Workspace;
      if (f.kind == LocusKind::Serial) {
        if (std::fabs(f.rho) <= 1e-12 * scale) {  // folded leg with equal bars: P = Ai
          if (L == 0) pushIsolated(out, tmpl, out.scratchP[0]);
          continue;
        }
        if (full && L == 1) continue;  // both roots give the same P
        LocusCurve wt = tmpl;
        wt.boundary = true;
        Emitter ew{d, f, out, LociPlane::Workspace, Key::None, lo};
        ew.run(halfEnd, full, wt);
      } else {
        Emitter ew{d, f, out, LociPlane::Workspace, Key::Working, lo};
        ew.run(n, true, tmpl);
      }
    }
  }
}

// ---- exact setpoints on a line θ1 = const ----

namespace {
// Circle–circle intersection, root σ; false when there is none.
bool intersect(const Vec2& c0, double r0, const Vec2& c1, double r1, int sigma, Vec2& x) {
  Vec2 e = c1 - c0;
  const double D = e.norm();
  const double tol = 1e-12 * (r0 + r1);
  if (!(D > 0.0) || D > r0 + r1 + tol || D < std::fabs(r0 - r1) - tol) return false;
  e /= D;
  // Measured from the centre of the SMALLER circle: h² = r² − a² then cancels numbers of
  // the size of that radius only. From the larger one, near tangency with a tiny r1 (the
  // folded parallel locus with l2 ≈ l3: r1 = |l2 − l3|), the rounding of r0² − a² gave
  // h ~ √ε·r0 ≈ 5e-9 m, comparable to r1, and the point left the small circle by that much
  // (loop closure 1.7e-9 relative; found by fuzz_kinematics). Same point, same root σ.
  if (r1 < r0) {
    const double a1 = (r1 * r1 - r0 * r0 + D * D) / (2.0 * D);  // from c1 towards c0
    const double h2 = r1 * r1 - a1 * a1;
    x = c1 - a1 * e + (sigma * (h2 > 0.0 ? std::sqrt(h2) : 0.0)) * perp(e);
    return true;
  }
  const double a = (r0 * r0 - r1 * r1 + D * D) / (2.0 * D);
  const double h2 = r0 * r0 - a * a;
  x = c0 + a * e + (sigma * (h2 > 0.0 ? std::sqrt(h2) : 0.0)) * perp(e);
  return true;
}
}  // namespace

void findSingularTheta2(const Design& d, double theta1, SingularSetpoints& out) {
  out.count = 0;
  if (!std::isfinite(theta1) || !checkDesign(d).ok) return;
  const Vec2 a2(d.l5, 0.0);
  const Vec2 u1 = unit(theta1), b1 = d.l1 * u1;
  auto add = [&](LocusKind kind, int leg, Alignment al, int sigma, const Pose& pose) {
    SingularSetpoint& s = out.item[out.count++];
    s.theta2 = wrapTwoPi(pose.q.y());
    s.kind = kind;
    s.leg = leg;
    s.alignment = al;
    s.root = sigma;
    s.pose = pose;
    s.pose.q.y() = s.theta2;
    s.labels = branchOf(d, s.pose);
  };
  for (int al = 0; al < 2; ++al) {
    const Alignment A = al == 0 ? Alignment::Extended : Alignment::Folded;
    for (int sigma = 1; sigma >= -1; sigma -= 2) {
      Vec2 x;
      // Leg 1 straight: P = (l1 ± l2) u1, B2 on circle(A2, l4) ∩ circle(P, l3).
      const Vec2 p1 = (al == 0 ? d.l1 + d.l2 : d.l1 - d.l2) * u1;
      if (intersect(a2, d.l4, p1, d.l3, sigma, x))
        add(LocusKind::Serial, 1, A, sigma, Pose{Vec2(theta1, angleOf(x - a2)), p1, b1, x});
      // Leg 2 straight: P = A2 + ρ u(θ2), ρ = l4 ± l3, P on circle(A2, |ρ|) ∩ circle(B1, l2).
      const double rho = al == 0 ? d.l4 + d.l3 : d.l4 - d.l3;
      if (std::fabs(rho) > 1e-12 * (d.l3 + d.l4) && intersect(a2, std::fabs(rho), b1, d.l2, sigma, x)) {
        const double t2 = angleOf(rho > 0.0 ? Vec2(x - a2) : Vec2(a2 - x));
        add(LocusKind::Serial, 2, A, sigma, Pose{Vec2(theta1, t2), x, b1, a2 + d.l4 * unit(t2)});
      }
      // Bars l2, l3 aligned: B2 on circle(A2, l4) ∩ circle(B1, l2 + l3 | |l2 − l3|).
      const double rm = al == 0 ? d.l2 + d.l3 : std::fabs(d.l2 - d.l3);
      if (rm > 1e-12 * (d.l2 + d.l3) && intersect(a2, d.l4, b1, rm, sigma, x)) {
        // The unit vector B1→B2 from the point found, not divided by rm: B2 may lie up to
        // 1e-12·(l4 + rm) off the circle of radius rm (the intersection's tolerance), and
        // dividing by a small rm = |l2 − l3| amplified that (folded parallel locus, l2 ≈ l3).
        const double dist = (x - b1).norm();
        const Vec2 ev = dist > 0.0 ? Vec2((x - b1) / dist) : unit(theta1);
        const bool fwd = al == 0 || d.l2 >= d.l3;
        add(LocusKind::Parallel, 0, A, sigma,
            Pose{Vec2(theta1, angleOf(x - a2)), b1 + (fwd ? d.l2 : -d.l2) * ev, b1, x});
      }
    }
  }
  smallSort(out.item.begin(), out.item.begin() + out.count,
            [](const SingularSetpoint& a, const SingularSetpoint& b) { return a.theta2 < b.theta2; });
}

bool singularTheta2(const Design& d, double theta1, LocusKind kind, int leg, Alignment alignment,
                    double near, double& theta2) {
  SingularSetpoints all;
  findSingularTheta2(d, theta1, all);
  bool found = false;
  double best = 0.0;
  for (int i = 0; i < all.count; ++i) {
    const SingularSetpoint& s = all.item[i];
    if (s.kind != kind || s.alignment != alignment || (kind == LocusKind::Serial && s.leg != leg)) continue;
    const double dist = std::fabs(unwrapNear(s.theta2, near) - near);
    if (!found || dist < best) { found = true; best = dist; theta2 = s.theta2; }
  }
  return found;
}

}  // namespace fivebar
