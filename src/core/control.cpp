// Actuator control (see control.hpp):
//   PI-D eq. (11): τ = P∘(θd − θ) + I∘∫(θd − θ)dt − D∘θ̇
//   computed torque: τ = (KᵀK + μ²I)⁻¹ Kᵀ (v − a0),  v = P∘e + I∘∫e − D∘θ̇,  θ̈ = a0 + K τ,
//                    μ² = max(0, ε² − σmin²(K)), ε = kComputedTorqueThreshold·σmax(K)
//   limits: τi ← clamp(τi, ±limit_i) when limit_i > 0
#include "fivebar/control.hpp"

#include "dynamics_detail.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace fivebar {

const char* controlTypeName(ControlType t) {
  switch (t) {
    case ControlType::None: return "none";
    case ControlType::Pid: return "pid";
    case ControlType::ComputedTorque: return "computed_torque";
  }
  return "none";
}

bool parseControlType(const char* text, ControlType& out) {
  if (!text) return false;
  for (ControlType t : {ControlType::None, ControlType::Pid, ControlType::ComputedTorque}) {
    if (!std::strcmp(text, controlTypeName(t))) {
      out = t;
      return true;
    }
  }
  return false;
}

bool operator==(const ControlParams& a, const ControlParams& b) {
  return a.type == b.type && a.P == b.P && a.I == b.I && a.D == b.D &&
         a.torqueLimit == b.torqueLimit;
}

Check checkControl(const ControlParams& c) {
  if (c.type != ControlType::None && c.type != ControlType::Pid &&
      c.type != ControlType::ComputedTorque)
    return {false, "type: unknown control type"};
  const struct {
    const char* name;
    const std::array<double, 2>& v;
    double max;
  } fields[4] = {{"P", c.P, kMaxGain}, {"I", c.I, kMaxGain}, {"D", c.D, kMaxGain},
                 {"torque_limit", c.torqueLimit, kMaxTorqueLimit}};
  for (const auto& f : fields) {
    for (int i = 0; i < 2; ++i) {
      const double v = f.v[static_cast<size_t>(i)];
      if (!std::isfinite(v) || v < 0.0 || v > f.max) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s[%d] = %g: must be a finite number in [0, %g]", f.name,
                      i, v, f.max);
        return {false, buf};
      }
    }
  }
  return {};
}

namespace {

Vec2 clampTorque(const ControlParams& c, Vec2 tau, ControlStatus* status) {
  for (int i = 0; i < 2; ++i) {
    const double lim = c.torqueLimit[static_cast<size_t>(i)];
    if (lim > 0.0) {
      if (status && std::fabs(tau[i]) > lim) status->saturated = true;
      tau[i] = std::fmin(std::fmax(tau[i], -lim), lim);
    }
  }
  return tau;
}

// Computed torque under limits: scale the whole vector (its direction is what the model
// inverse asked for; clipping one component alone turned the law into one that pumped
// energy into the passive joints: hundreds of rad/s and failed steps in the soak).
Vec2 scaleTorque(const ControlParams& c, const Vec2& tau, ControlStatus* status) {
  double f = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double lim = c.torqueLimit[static_cast<size_t>(i)];
    if (lim > 0.0 && std::fabs(tau[i]) > lim) f = std::fmin(f, lim / std::fabs(tau[i]));
  }
  if (f < 1.0 && status) status->saturated = true;
  return f < 1.0 ? Vec2(tau * f) : tau;
}

Vec2 computedTorque(const Design& d, const DynamicsParams& p, const Vec4& q, const Vec4& qd,
                    const Vec2& v, ControlStatus* status) {
  detail::Terms t;
  detail::evalTerms(d, p, q, t);
  Vec4 a0;
  Vec2 lambda;
  if (!detail::solveAccelerations(t, detail::forcesMinusBias(d, p, t, qd, Vec2::Zero(), Vec2::Zero()),
                                  detail::gdotQd(d, t, qd), a0, lambda)) {
    if (status) status->regularised = true;
    return Vec2::Zero();
  }
  // Columns of K: θ̈ per unit τ1, τ2 (the DAE is affine in τ; Ġq̇ does not depend on τ).
  const Mat2 Sinv = [&] {
    Mat2 r;
    r << t.S(1, 1), -t.S(0, 1), -t.S(1, 0), t.S(0, 0);
    return Mat2(r / t.detS);
  }();
  Mat2 K;
  {
    const Vec2 y1 = t.M1inv.col(0);
    const Vec2 lam = -(Sinv * (t.G1 * y1));
    K(0, 0) = y1.x() + (t.W1 * lam).x();
    K(1, 0) = (t.W2 * lam).x();
  }
  {
    const Vec2 y2 = t.M2inv.col(0);
    const Vec2 lam = -(Sinv * (t.G2 * y2));
    K(0, 1) = (t.W1 * lam).x();
    K(1, 1) = y2.x() + (t.W2 * lam).x();
  }
  // Variable damping: exact inverse while σmin ≥ ε = threshold·σmax, damped below it.
  Mat2 N = K.transpose() * K;
  const double tr = N(0, 0) + N(1, 1), det = N(0, 0) * N(1, 1) - N(0, 1) * N(1, 0);
  const double disc = std::sqrt(std::fmax(0.0, 0.25 * tr * tr - det));
  const double smax2 = 0.5 * tr + disc, smin2 = std::fmax(0.0, 0.5 * tr - disc);
  const double eps2 = kComputedTorqueThreshold * kComputedTorqueThreshold * smax2;
  const double mu2 = smin2 < eps2 ? eps2 - smin2 : 0.0;
  if (status && mu2 > 0.0) status->regularised = true;
  N(0, 0) += mu2;
  N(1, 1) += mu2;
  const double detN = N(0, 0) * N(1, 1) - N(0, 1) * N(1, 0);
  if (!(detN > 0.0)) {
    if (status) status->regularised = true;
    return Vec2::Zero();
  }
  const Vec2 rhs = K.transpose() * (v - Vec2(a0[kTheta1], a0[kTheta2]));
  const Vec2 tauDls = (adjugate(N) * rhs) / detN;
  // Regularised: blend into a PD law on the actuated bars' own inertia, τ = J∘v with
  // J = M(θi, θi) = (m1/3 + m2) l1² (leg 2 alike), weight w = σmin²/ε² → 0 at the
  // singularity; and likewise w = (r/|q̇|max)² once a bar turns faster than
  // r = kComputedTorqueMaxRate. The damped inverse alone keeps τ finite but still cancels
  // the velocity terms a0 (∝ q̇²): driven through parallel singularities to exact singular
  // setpoints, that pumped energy into the passive joints (10⁴ rad/s, 10⁷ J, failed steps
  // in the soak). The PD law is passive (D > 0 dissipates), so the motion stays bounded.
  double w = mu2 > 0.0 ? smin2 / eps2 : 1.0;
  const double rate = qd.cwiseAbs().maxCoeff();
  if (rate > kComputedTorqueMaxRate) w = std::fmin(w, (kComputedTorqueMaxRate / rate) * (kComputedTorqueMaxRate / rate));
  if (w >= 1.0) return tauDls;
  if (status) status->regularised = true;
  const Vec2 tauPd(t.M1(0, 0) * v.x(), t.M2(0, 0) * v.y());
  return w * tauDls + (1.0 - w) * tauPd;
}

}  // namespace

Vec2 computeControlTorque(const Design& d, const DynamicsParams& p, const ControlParams& c,
                          const Vec4& q, const Vec4& qd, const Vec2& integral,
                          const Vec2& setpoint, ControlStatus* status) {
  if (status) *status = ControlStatus{};
  if (c.type == ControlType::None) return Vec2::Zero();
  const Vec2 e(setpoint.x() - q[kTheta1], setpoint.y() - q[kTheta2]);
  const Vec2 w(qd[kTheta1], qd[kTheta2]);
  Vec2 v;
  for (int i = 0; i < 2; ++i) {
    const size_t k = static_cast<size_t>(i);
    v[i] = c.P[k] * e[i] + c.I[k] * integral[i] - c.D[k] * w[i];
  }
  if (c.type == ControlType::Pid) return clampTorque(c, v, status);
  return scaleTorque(c, computedTorque(d, p, q, qd, v, status), status);
}

}  // namespace fivebar
