// The 3-RRR's actuator control (rrr/simulation.hpp): PI-D of eq. (11) per actuator and
// computed torque through the DAE, regularised near parallel singularities as the
// five-bar's (control.hpp); torque limits.
#include "fivebar/rrr/simulation.hpp"

#include "rrr_dynamics_detail.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar::rrr {

bool operator==(const ControlParams& a, const ControlParams& b) {
  return a.type == b.type && a.P == b.P && a.I == b.I && a.D == b.D && a.torqueLimit == b.torqueLimit;
}

Check checkControl(const ControlParams& c) {
  if (c.type != ControlType::None && c.type != ControlType::Pid && c.type != ControlType::ComputedTorque)
    return {false, "control.type: must be none, pid or computed_torque"};
  const struct {
    const char* name;
    const std::array<double, 3>& v;
    double max;
  } fields[4] = {{"P", c.P, kMaxGain}, {"I", c.I, kMaxGain}, {"D", c.D, kMaxGain},
                 {"torque_limit", c.torqueLimit, kMaxTorqueLimit}};
  for (const auto& f : fields)
    for (int i = 0; i < 3; ++i) {
      const double v = f.v[static_cast<size_t>(i)];
      if (!std::isfinite(v) || v < 0.0 || v > f.max) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s[%d] = %g: must be a finite number in [0, %g]", f.name, i, v, f.max);
        return {false, buf};
      }
    }
  return {};
}

namespace {

Vec3 clampTorque(const ControlParams& c, Vec3 tau, ControlStatus* status) {
  for (int i = 0; i < 3; ++i) {
    const double lim = c.torqueLimit[static_cast<size_t>(i)];
    if (lim > 0.0) {
      if (status && std::fabs(tau[i]) > lim) status->saturated = true;
      tau[i] = std::fmin(std::fmax(tau[i], -lim), lim);
    }
  }
  return tau;
}

// Computed torque keeps its direction under limits (see control.cpp).
Vec3 scaleTorque(const ControlParams& c, const Vec3& tau, ControlStatus* status) {
  double f = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double lim = c.torqueLimit[static_cast<size_t>(i)];
    if (lim > 0.0 && std::fabs(tau[i]) > lim) f = std::fmin(f, lim / std::fabs(tau[i]));
  }
  if (f < 1.0 && status) status->saturated = true;
  return f < 1.0 ? Vec3(tau * f) : tau;
}

Vec3 computedTorque(const Model& m, const Vec9& q, const Vec9& qd, const Vec3& v, ControlStatus* status) {
  const detail::Constants k = detail::makeConstants(m.design, m.dynamics);
  detail::Terms t;
  detail::evalTerms(m.design, k, q, t);
  const Vec6 gamma = detail::gdotQd(m.design, k, t, qd);
  Vec9 a0;
  if (!detail::solveAccelerations(t, detail::forcesMinusBias(k, m.dynamics, t, qd, Vec3::Zero(), Vec3::Zero()), gamma,
                                  a0)) {
    if (status) status->regularised = true;
    return Vec3::Zero();
  }
  // K = ∂θ̈/∂τ: the DAE is affine in τ (γ does not depend on it), so column j is the
  // response to a unit τ_j with γ = 0.
  Mat3 K;
  for (int j = 0; j < 3; ++j) {
    Vec9 e = Vec9::Zero();
    e[kTheta0 + j] = 1.0;
    Vec9 a;
    detail::solveAccelerations(t, e, Vec6::Zero(), a);
    K.col(j) = a.head<3>();
  }
  Mat3 N = K.transpose() * K;
  const Eigen::SelfAdjointEigenSolver<Mat3> es(N, Eigen::EigenvaluesOnly);
  const double smax2 = std::fmax(0.0, es.eigenvalues()[2]), smin2 = std::fmax(0.0, es.eigenvalues()[0]);
  const double eps2 = kComputedTorqueThreshold * kComputedTorqueThreshold * smax2;
  const double mu2 = smin2 < eps2 ? eps2 - smin2 : 0.0;
  if (status && mu2 > 0.0) status->regularised = true;
  N += mu2 * Mat3::Identity();
  const Eigen::LDLT<Mat3> ldlt(N);
  if (ldlt.info() != Eigen::Success || !(smax2 > 0.0)) {
    if (status) status->regularised = true;
    return Vec3::Zero();
  }
  const Vec3 tauDls = ldlt.solve(K.transpose() * (v - a0.head<3>()));
  double w = mu2 > 0.0 ? smin2 / eps2 : 1.0;
  const double rate = qd.head<6>().cwiseAbs().maxCoeff();
  if (rate > kComputedTorqueMaxRate) w = std::fmin(w, (kComputedTorqueMaxRate / rate) * (kComputedTorqueMaxRate / rate));
  if (w >= 1.0) return tauDls;
  if (status) status->regularised = true;
  const Vec3 tauPd(t.M[0](0, 0) * v.x(), t.M[1](0, 0) * v.y(), t.M[2](0, 0) * v.z());
  return w * tauDls + (1.0 - w) * tauPd;
}

}  // namespace

Vec3 computeControlTorque(const Model& m, const Vec9& q, const Vec9& qd, const Vec3& integral, const Vec3& setpoint,
                          ControlStatus* status) {
  if (status) *status = ControlStatus{};
  const ControlParams& c = m.control;
  if (c.type == ControlType::None) return Vec3::Zero();
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const size_t u = static_cast<size_t>(i);
    v[i] = c.P[u] * (setpoint[i] - q[kTheta0 + i]) + c.I[u] * integral[i] - c.D[u] * qd[kTheta0 + i];
  }
  if (c.type == ControlType::Pid) return clampTorque(c, v, status);
  return scaleTorque(c, computedTorque(m, q, qd, v, status), status);
}

}  // namespace fivebar::rrr
