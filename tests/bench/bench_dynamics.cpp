// Simulation throughput (issue 4, 14): steps per second under PI-D for the default model
// (adaptive integrator, and the fixed RK4 as a same-run baseline), energy drift at the
// default tolerance (fixed RK4 as baseline),
// the 20 s default scenario at 1 kHz, the real-time factor, and as a baseline in the same
// run the same step done naively: dynamic-size Eigen, a 6×6 KKT system [M Gᵀ; G 0] solved by
// LU at every RK4 stage and dynamic-size projections.
#include "bench.hpp"

#include "fivebar/loci.hpp"
#include "fivebar/simulation.hpp"
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

using namespace fivebar;
using fivebar::bench::Figure;

namespace {

constexpr double kTargetStepsPerSecond = 1e6;  // issue 4 (the fixed RK4 step)
// The default error-controlled step: 7 stages against RK4's 4 at one substep per 1 ms step on
// smooth motion (the same floor issue 16 sets for the 3-RRR).
constexpr double kTargetAdaptiveStepsPerSecond = 5e5;
constexpr double kTargetScenarioMs = 20.0;     // 20 s at 1 kHz

const char* const kDefaultScenario = R"({
  "initial":  {"theta":[1.2,2.0], "assembly":"+", "omega":[0,0]},
  "events":   [{"t":0, "setpoint":[1.3508,3.688379128]}, {"t":8, "force":[-6.6379,7.4792]}],
  "duration": 20, "output_dt": 0.01 })";

// ---- naive baseline: the same equations with dynamic-size linear algebra ----
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

VecX naiveAccel(const Model& m, const VecX& q, const VecX& qd, const VecX& z, const State& s) {
  const Vec4 q4(q[0], q[1], q[2], q[3]), qd4(qd[0], qd[1], qd[2], qd[3]);
  const Vec2 tau = computeControlTorque(m.design, m.dynamics, m.control, q4, qd4, Vec2(z[0], z[1]), s.setpoint);
  const MatX M = massMatrix(m.design, m.dynamics, q4);
  const MatX G = constraintJacobian(m.design, q4);
  // Q − h by finite parts: Coriolis from Ṁ numerically would be unfair; reuse the analytic
  // forward model only for the right-hand side via inverse dynamics at q̈ = 0.
  const InverseDynamics id0 = computeInverseDynamics(m.design, m.dynamics, q4, qd4, Vec4::Zero(), s.force);
  // With q̈ = 0: −(Q0 − h) = E τ0 + Gᵀλ0  →  Q0 − h = −(E τ0 + Gᵀ λ0)
  VecX rhs(4);
  rhs << -id0.tau[0], 0.0, 0.0, -id0.tau[1];
  rhs -= G.transpose() * VecX(id0.lambda);
  rhs[0] += tau[0];
  rhs[3] += tau[1];
  const Vec2 gd = [&] {
    const Design& d = m.design;
    Vec2 r = Vec2::Zero();
    const double l[4] = {d.l1, d.l2, -d.l3, -d.l4};
    for (int j = 0; j < 4; ++j) r += -l[j] * unit(q[j]) * qd[j] * qd[j];
    return r;
  }();
  MatX K = MatX::Zero(6, 6);
  K.topLeftCorner(4, 4) = M;
  K.topRightCorner(4, 2) = -G.transpose();
  K.bottomLeftCorner(2, 4) = G;
  VecX b(6);
  b << rhs, -gd;
  const VecX x = K.partialPivLu().solve(b);
  return x.head(4);
}

void naiveStep(const Model& m, State& s) {
  const double h = m.dt;
  VecX q(4), qd(4), z(2);
  for (int i = 0; i < 4; ++i) { q[i] = s.q[i]; qd[i] = s.qd[i]; }
  z << s.integral[0], s.integral[1];
  const auto dz = [&](const VecX& x) {
    VecX r(2);
    r << s.setpoint[0] - x[0], s.setpoint[1] - x[3];
    return r;
  };
  const VecX a1 = naiveAccel(m, q, qd, z, s), v1 = qd, z1 = dz(q);
  const VecX a2 = naiveAccel(m, q + h / 2 * v1, qd + h / 2 * a1, z + h / 2 * z1, s), v2 = qd + h / 2 * a1,
             z2 = dz(q + h / 2 * v1);
  const VecX a3 = naiveAccel(m, q + h / 2 * v2, qd + h / 2 * a2, z + h / 2 * z2, s), v3 = qd + h / 2 * a2,
             z3 = dz(q + h / 2 * v2);
  const VecX a4 = naiveAccel(m, q + h * v3, qd + h * a3, z + h * z3, s), v4 = qd + h * a3, z4 = dz(q + h * v3);
  q += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
  qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  z += h / 6 * (z1 + 2 * z2 + 2 * z3 + z4);
  for (int it = 0; it < 2; ++it) {  // Newton projection, dynamic size
    const Vec4 q4(q[0], q[1], q[2], q[3]);
    const MatX G = constraintJacobian(m.design, q4);
    const VecX g = loopClosure(m.design, q4);
    const MatX Minv = MatX(massMatrix(m.design, m.dynamics, q4)).inverse();
    q -= Minv * G.transpose() * (G * Minv * G.transpose()).ldlt().solve(g);
  }
  const Vec4 q4(q[0], q[1], q[2], q[3]);
  const MatX G = constraintJacobian(m.design, q4);
  const MatX Minv = MatX(massMatrix(m.design, m.dynamics, q4)).inverse();
  qd -= Minv * G.transpose() * (G * Minv * G.transpose()).ldlt().solve(G * qd);
  for (int i = 0; i < 4; ++i) { s.q[i] = q[i]; s.qd[i] = qd[i]; }
  s.integral = Vec2(z[0], z[1]);
  s.step += 1;
  s.t = static_cast<double>(s.step) * m.dt;
}

State startState(const Model& m) {
  State s;
  initStateFromAngles(m, Vec2(1.2, 2.0), Sign::Plus, Vec2::Zero(), s);
  setSetpoint(m, s, Vec2(1.3508, 3.688379128));
  return s;
}

}  // namespace

FIVEBAR_BENCH(bench_dynamics) {
  std::vector<Figure> out;
  const Model m;  // paper defaults, PI-D, dt = 1 ms

  // Steps per second, from the same start each batch (20 000 steps = 20 s of motion): the
  // fixed RK4 step (issue 4's target, against a naive dynamic-size KKT RK4) and the default
  // adaptive DOPRI5 step (issue 14, against the fixed step of the same motion).
  constexpr long kSteps = 20000;
  const State s0 = startState(m);
  const auto stepsPerSecond = [&](const Model& mm) {
    State s = s0;
    const double per = bench::secondsPerCall(
        [&](long i) {
          if (i % kSteps == 0) s = s0;
          step(mm, s);
          bench::keep(s.q);
        },
        kSteps, 7);
    return 1.0 / per;
  };
  Model fixed = m;
  fixed.integrator = Integrator::Fixed;
  const double fixedPerSecond = stepsPerSecond(fixed);
  const double adaptivePerSecond = stepsPerSecond(m);
  State n = s0;
  const double perNaive = bench::secondsPerCall(
      [&](long i) {
        if (i % 2000 == 0) n = s0;
        naiveStep(m, n);
        bench::keep(n.q);
      },
      2000, 3);
  out.push_back({"dyn.steps_per_s", fixedPerSecond, "steps/s", kTargetStepsPerSecond, true,
                 "dyn.naive_kkt_steps_per_s", 1.0 / perNaive});
  {  // the baseline computes the same motion (guards against benchmarking a wrong step)
    State a = s0, b = s0;
    for (int i = 0; i < 1000; ++i) {
      step(fixed, a);
      naiveStep(m, b);
    }
    out.push_back({"dyn.naive_vs_fast_diff_rad", (a.q - b.q).cwiseAbs().maxCoeff(), "rad", 1e-9, false, "", 0.0});
  }
  out.push_back({"dyn.step_ns", 1e9 / adaptivePerSecond, "ns", 1e9 / kTargetAdaptiveStepsPerSecond, false, "", 0.0});
  out.push_back({"dyn.adaptive_steps_per_s", adaptivePerSecond, "steps/s", kTargetAdaptiveStepsPerSecond, true,
                 "dyn.fixed_rk4_steps_per_s", fixedPerSecond});
  // Energy drift at the default tolerance (issue 14), 10 s passive frictionless, max over
  // every step: the default robot through both singularities (target 1e-10) and a violent
  // start 0.1 mrad from a parallel singularity (target 1e-9); baseline: the fixed 1 ms RK4.
  {
    const auto drift = [](const Model& mm, const Vec2& th, const Vec2& om, long& substeps) {
      State st;
      initStateFromAngles(mm, th, Sign::Plus, om, st);
      const double e0 = kineticEnergy(mm.design, mm.dynamics, st.q, st.qd);
      double d = 0.0;
      substeps = 0;
      for (int i = 0; i < 10000; ++i) {
        const StepResult r = step(mm, st);
        if (!r.ok) return 1.0;
        substeps += r.substeps;
        d = std::fmax(d, std::fabs(kineticEnergy(mm.design, mm.dynamics, st.q, st.qd) - e0) / e0);
      }
      return d;
    };
    Model passive;
    passive.control.type = ControlType::None;
    passive.dynamics.friction = Friction{0, 0, 0, 0, 0};
    Model passiveFixed = passive;
    passiveFixed.integrator = Integrator::Fixed;
    long sub = 0, subFixed = 0;
    const Vec2 th(1.2, 2.0), om(1.0, -1.0);
    out.push_back({"dyn.energy_drift_passive", drift(passive, th, om, sub), "rel", 1e-10, false,
                   "dyn.energy_drift_passive_fixed", drift(passiveFixed, th, om, subFixed)});
    SingularSetpoints sp;
    findSingularTheta2(passive.design, 1.3508, sp);
    const Vec2 thv(1.3508, sp.item[0].theta2 + 1e-4), omv(2.0, -2.0);
    out.push_back({"dyn.energy_drift_violent", drift(passive, thv, omv, sub), "rel", 1e-9, false,
                   "dyn.energy_drift_violent_fixed", drift(passiveFixed, thv, omv, subFixed)});
    out.push_back({"dyn.violent_substeps_per_step", static_cast<double>(sub) / 10000.0, "x", 0.0, false, "", 0.0});
  }
  out.push_back({"dyn.realtime_factor", m.dt * adaptivePerSecond, "x", 0.0, true, "", 0.0});

  // The 20 s default scenario at 1 kHz: stepping + events (the samples only counted), then
  // with the derived outputs of every 10 ms row, then with the CSV text.
  const ScenarioParse p = parseScenario(kDefaultScenario);
  if (p.ok) {
    const double sec = bench::secondsPerCall(
        [&](long) {
          long rows = 0;
          runScenario(p.scenario, [&](const Model&, const State&) { ++rows; });
          bench::keep(rows);
        },
        1, 9);
    out.push_back({"dyn.scenario_20s_ms", sec * 1e3, "ms", kTargetScenarioMs, false, "", 0.0});
    const double obsSec = bench::secondsPerCall(
        [&](long) {
          double acc = 0.0;
          runScenario(p.scenario, [&](const Model& mm, const State& st) { acc += observe(mm, st).energy; });
          bench::keep(acc);
        },
        1, 5);
    out.push_back({"dyn.scenario_20s_observe_ms", obsSec * 1e3, "ms", 0.0, false, "", 0.0});
    const double csvSec = bench::secondsPerCall(
        [&](long) {
          std::string csv;
          runScenario(p.scenario, [&](const Model& mm, const State& st) { appendCsvRow(csv, observe(mm, st)); });
          bench::keep(csv);
        },
        1, 5);
    out.push_back({"dyn.scenario_20s_csv_ms", csvSec * 1e3, "ms", 0.0, false, "", 0.0});
  }
  return out;
}
