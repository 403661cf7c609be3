// The 3-RRR part of the soak (soak.cpp runs it after the five-bar's): random designs near
// the default, masses, friction, PI-D / computed torque / passive runs with torque limits,
// random setpoints and wrenches every 500 steps; passive runs start fast so that they cross
// serial and parallel singularities. Checked at every step: finite, loop residual ≤ 1e-10 m;
// every 5 steps checkState and the det A / det B signs. A failed step fails the soak.
#pragma once

#include "fivebar/rrr/simulation.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <string>

namespace fivebar::soak {

struct RrrStats {
  std::int64_t steps = 0, episodes = 0, events = 0, rejectedEvents = 0;
  std::int64_t parallelCrossings = 0, serialCrossings = 0, stepFailures = 0, violations = 0;
  double maxResidual = 0.0;
  std::string firstProblem;
  std::map<std::string, std::int64_t> failureReasons;
};

class RrrSoak {
 public:
  explicit RrrSoak(std::uint64_t seed) : rng_(seed) {}

  void run(std::int64_t steps, RrrStats& st) {
    while (st.steps < steps)
      if (episode(steps - st.steps, st) == 0 && st.episodes == 0) return;  // nothing assembles
  }

 private:
  static constexpr double kClosureTol = 1e-10;  // m
  static constexpr std::int64_t kEpisodeSteps = 20000;
  static constexpr std::int64_t kEventEvery = 500;
  static constexpr std::int64_t kSignEvery = 5;

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool coin(double p = 0.5) { return uniform(0.0, 1.0) < p; }

  rrr::ControlParams drawControl() {
    rrr::ControlParams c;
    const double r = uniform(0.0, 1.0);
    c.type = r < 0.2 ? ControlType::None : (r < 0.75 ? ControlType::Pid : ControlType::ComputedTorque);
    for (std::size_t i = 0; i < 3; ++i) {
      c.P[i] = uniform(0.0, c.type == ControlType::ComputedTorque ? 200.0 : 20.0);
      c.I[i] = uniform(0.0, 10.0);
      c.D[i] = uniform(0.0, c.type == ControlType::ComputedTorque ? 20.0 : 2.0);
      c.torqueLimit[i] = coin(0.3) ? uniform(0.05, 2.0) : 0.0;
    }
    return c;
  }

  bool drawModel(rrr::Model& m) {
    for (int k = 0; k < 1000; ++k) {
      m = rrr::Model{};
      for (std::size_t i = 0; i < 3; ++i) {
        m.design.base[i] += 0.04 * Vec2(uniform(-1, 1), uniform(-1, 1));
        m.design.platform[i] += 0.02 * Vec2(uniform(-1, 1), uniform(-1, 1));
        m.design.l1[i] = uniform(0.10, 0.18);
        m.design.l2[i] = uniform(0.08, 0.16);
        m.dynamics.l1Mass[i] = uniform(0.1, 1.0);
        m.dynamics.l2Mass[i] = uniform(0.1, 1.0);
        m.dynamics.friction.A[i] = coin() ? 0.0 : uniform(0.0, 1e-3);
        m.dynamics.friction.B[i] = uniform(0.0, 1e-3);
        m.dynamics.friction.C[i] = uniform(0.0, 1e-3);
      }
      m.dynamics.platformMass = uniform(0.1, 1.0);
      if (coin(0.2)) m.dynamics.platformInertia = uniform(1e-5, 1e-3);
      m.control = drawControl();
      if (rrr::checkModel(m).ok) return true;
    }
    return false;
  }

  std::int64_t episode(std::int64_t budget, RrrStats& st) {
    rrr::Model m;
    if (!drawModel(m)) return 0;
    rrr::State s;
    bool ok = false;
    for (int k = 0; k < 200 && !ok; ++k) {
      const double w = m.control.type == ControlType::None ? 6.0 : 0.5;
      const rrr::Vec3 pose(uniform(-0.06, 0.06), uniform(-0.06, 0.06), uniform(-0.5, 0.5));
      const rrr::Working wm{coin() ? Sign::Plus : Sign::Minus, coin() ? Sign::Plus : Sign::Minus,
                            coin() ? Sign::Plus : Sign::Minus};
      ok = rrr::initStateFromPose(m, pose, wm, rrr::Vec3(uniform(-w, w), uniform(-w, w), uniform(-w, w)), s).ok;
    }
    if (!ok) return 0;
    ++st.episodes;
    const std::int64_t n = std::min(budget, kEpisodeSteps);
    double prevA = 0.0, prevB = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
      if (i % kEventEvery == 0 && i > 0) event(m, s, st);
      const rrr::State before = s;
      const StepResult r = rrr::step(m, s);
      if (!r.ok) {
        if (st.stepFailures++ == 0) st.firstProblem = r.reason;
        ++st.failureReasons[std::string(r.reason) + " [" + controlTypeName(m.control.type) + "]"];
        if (!(s == before)) ++st.violations;
        return i;
      }
      ++st.steps;
      const double res = rrr::loopClosure(m.design, s.q).norm();
      st.maxResidual = std::fmax(st.maxResidual, res);
      if (!(res <= kClosureTol) || !s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite()) {
        if (st.violations++ == 0) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "3-RRR episode %lld step %lld: residual %.3g m",
                        static_cast<long long>(st.episodes), static_cast<long long>(i), res);
          st.firstProblem = buf;
        }
      }
      if (i % kSignEvery == 0) {
        const Check cs = rrr::checkState(m, s);
        if (!cs.ok && st.violations++ == 0) st.firstProblem = "3-RRR: " + cs.message;
        const rrr::Outputs o = rrr::observe(m, s);
        if (i > 0 && (o.detA > 0.0) != (prevA > 0.0)) ++st.parallelCrossings;
        if (i > 0 && (o.detB > 0.0) != (prevB > 0.0)) ++st.serialCrossings;
        prevA = o.detA;
        prevB = o.detB;
      }
    }
    return n;
  }

  void event(rrr::Model& m, rrr::State& s, RrrStats& st) {
    ++st.events;
    Check c;
    const double r = uniform(0.0, 1.0);
    if (r < 0.5) {
      c = rrr::setSetpoint(m, s, s.q.head<3>() + rrr::Vec3(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5)));
    } else if (r < 0.85) {
      c = rrr::setWrench(m, s, coin(0.3) ? rrr::Vec3::Zero()
                                          : rrr::Vec3(uniform(-5, 5), uniform(-5, 5), uniform(-0.5, 0.5)));
    } else {
      rrr::Model changed = m;
      changed.control = drawControl();
      c = rrr::checkModel(changed);
      if (c.ok) {
        m = changed;
        s.tau = rrr::computeControlTorque(m, s.q, s.qd, s.integral, s.setpoint);
      }
    }
    if (!c.ok) ++st.rejectedEvents;
  }

  std::mt19937_64 rng_;
};

}  // namespace fivebar::soak
