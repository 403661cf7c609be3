// Soak: millions of simulation steps with randomised (bounded) designs, masses, friction,
// gains, torque limits, setpoints and forces, from a fixed seed. Setpoints are often the
// exact singular ones of findSingularTheta2 (and passive runs start with random velocities),
// so the runs cross serial and parallel singularities. Checked at every step: the state is
// finite and the loop residual |g(q4)| ≤ kSoakClosureTol; every kSignEvery steps also
// checkState (velocities on the constraints) and the det A / det B signs. A failed step
// (the adaptive integrator giving up) fails the soak (issue 14: none in the 10M steps). The plot/trace ring buffers of the
// UI (src/ui/history.hpp) are fed at the plot period. Memory (VmRSS from /proc/self/status)
// must not grow by more than kMaxRssGrowthKb between the end of the first episode and the end.
//   fivebar_soak [--steps N] [--rrr-steps M] [--seed S] [--verbose]   N default 10000000 (the
//   long form), M default N/10: the 3-RRR's part (rrr_soak.hpp), run after the five-bar's;
//   --verbose prints the model and state (hex floats) of the first failed step.
// Exit 0 when every check held; prints one summary line (and the figures) either way.
#include "fivebar/loci.hpp"
#include "fivebar/simulation.hpp"
#include "rrr_soak.hpp"
#include "ui/history.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>

namespace {

using namespace fivebar;

constexpr double kSoakClosureTol = 1e-10;  // m, loop residual at every step (simulation.hpp)
constexpr long kMaxRssGrowthKb = 4096;     // memory flat: < 4 MB growth over the run
constexpr std::int64_t kDefaultSteps = 10000000;
constexpr std::int64_t kEpisodeSteps = 20000;  // steps per random robot (20 s at 1 ms)
constexpr std::int64_t kEventEvery = 500;      // steps between random events
constexpr std::int64_t kSignEvery = 5;         // steps between det A / det B sign samples
constexpr double kSingularProbability = 0.5;   // of a setpoint being an exact singular one
constexpr int kMaxDraws = 1000;                // attempts at drawing a valid random robot

long statusKb(const char* field) {  // VmRSS / VmHWM in kB, -1 if unavailable
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0) return std::atol(line.c_str() + n + 1);
  return -1;
}

struct Stats {
  std::int64_t steps = 0, episodes = 0, events = 0, rejectedEvents = 0, singularSetpoints = 0;
  std::int64_t parallelCrossings = 0, serialCrossings = 0, stepFailures = 0;
  double maxResidual = 0.0;
  std::int64_t violations = 0;  // NaN or residual above the bound
  std::string firstViolation;
  std::string firstFailure;  // reason, model and state of the first failed step
  std::map<std::string, std::int64_t> failureReasons;  // step failures by reason
};

// The model and the state before the offending step, as hex floats (exact, for a repro).
std::string describeCase(const Model& m, const State& s) {
  std::string out = "\n  model:";
  char buf[320];
  const Design& d = m.design;
  std::snprintf(buf, sizeof buf, " l = %a %a %a %a %a dt = %a", d.l1, d.l2, d.l3, d.l4, d.l5, m.dt);
  out += buf;
  std::snprintf(buf, sizeof buf, " mass = %a %a %a %a", m.dynamics.mass[0], m.dynamics.mass[1],
                m.dynamics.mass[2], m.dynamics.mass[3]);
  out += buf;
  const Friction& f = m.dynamics.friction;
  std::snprintf(buf, sizeof buf, " friction = %a %a %a %a %a", f.A1, f.A2, f.B1, f.B2, f.P);
  out += buf;
  const ControlParams& c = m.control;
  std::snprintf(buf, sizeof buf, " control %s P %a %a I %a %a D %a %a limit %a %a", controlTypeName(c.type),
                c.P[0], c.P[1], c.I[0], c.I[1], c.D[0], c.D[1], c.torqueLimit[0], c.torqueLimit[1]);
  out += buf;
  out += "\n  state before the step: q";
  for (int i = 0; i < 4; ++i) { std::snprintf(buf, sizeof buf, " %a", s.q[i]); out += buf; }
  out += " qd";
  for (int i = 0; i < 4; ++i) { std::snprintf(buf, sizeof buf, " %a", s.qd[i]); out += buf; }
  std::snprintf(buf, sizeof buf, " integral %a %a setpoint %a %a force %a %a step %lld", s.integral.x(),
                s.integral.y(), s.setpoint.x(), s.setpoint.y(), s.force.x(), s.force.y(),
                static_cast<long long>(s.step));
  out += buf;
  return out;
}

class Soak {
 public:
  explicit Soak(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool coin(double p = 0.5) { return uniform(0.0, 1.0) < p; }

  Model drawModel() {
    for (int k = 0; k < kMaxDraws; ++k) {
      Model m;
      m.design = {uniform(0.1, 0.4), uniform(0.1, 0.4), uniform(0.1, 0.4), uniform(0.1, 0.4),
                  uniform(0.02, 0.6)};
      for (double& x : m.dynamics.mass) x = uniform(0.1, 2.0);
      Friction& f = m.dynamics.friction;
      f.A1 = coin() ? 0.0 : uniform(0.0, 1e-3);
      f.A2 = coin() ? 0.0 : uniform(0.0, 1e-3);
      f.B1 = uniform(0.0, 2e-3);
      f.B2 = uniform(0.0, 2e-3);
      f.P = uniform(0.0, 2e-3);
      m.control = drawControl();
      const double dts[3] = {5e-4, 1e-3, 2e-3};
      m.dt = dts[std::uniform_int_distribution<int>(0, 2)(rng_)];
      if (checkModel(m).ok) return m;
    }
    std::fprintf(stderr, "soak: could not draw a valid model\n");
    std::exit(2);
  }

  ControlParams drawControl() {
    ControlParams c;
    const double r = uniform(0.0, 1.0);
    c.type = r < 0.15 ? ControlType::None : (r < 0.75 ? ControlType::Pid : ControlType::ComputedTorque);
    for (std::size_t i = 0; i < 2; ++i) {
      c.P[i] = uniform(0.0, 60.0);
      c.I[i] = uniform(0.0, 10.0);
      c.D[i] = uniform(0.0, 10.0);
      c.torqueLimit[i] = coin(0.3) ? uniform(0.1, 5.0) : 0.0;
    }
    return c;
  }

  Vec2 drawSetpoint(const Model& m, const State& s, Stats& st) {
    const double theta1 = uniform(-kPi, 3.0 * kPi);
    if (coin(kSingularProbability)) {
      SingularSetpoints sp;
      findSingularTheta2(m.design, theta1, sp);
      if (sp.count > 0) {
        ++st.singularSetpoints;
        const int k = std::uniform_int_distribution<int>(0, sp.count - 1)(rng_);
        return Vec2(theta1, sp.item[static_cast<std::size_t>(k)].theta2);
      }
    }
    (void)s;
    return Vec2(theta1, uniform(-kPi, 3.0 * kPi));
  }

  // Runs `budget` steps (or fewer if the episode ends); returns the steps taken.
  std::int64_t episode(std::int64_t budget, Stats& st, ui::Ring<ui::PlotSample>& plots,
                       ui::Ring<Vec2>& trace) {
    Model m = drawModel();
    State s;
    Check c;
    for (int k = 0; k < kMaxDraws; ++k) {
      const Vec2 omega = m.control.type == ControlType::None ? Vec2(uniform(-8, 8), uniform(-8, 8))
                                                             : Vec2(uniform(-1, 1), uniform(-1, 1));
      c = initStateFromAngles(m, Vec2(uniform(0, kTwoPi), uniform(0, kTwoPi)),
                              coin() ? Sign::Plus : Sign::Minus, omega, s);
      if (c.ok) break;
    }
    if (!c.ok) return 0;
    ++st.episodes;
    const std::int64_t n = std::min(budget, kEpisodeSteps);
    const std::int64_t plotEvery = std::max<std::int64_t>(1, std::llround(ui::kPlotPeriod / m.dt));
    double prevDetA = 0.0, prevDetB = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
      if (i % kEventEvery == 0) event(m, s, st);
      const State before = s;
      const StepResult r = step(m, s);
      if (!r.ok) {
        if (st.stepFailures++ == 0) st.firstFailure = r.reason + describeCase(m, before);
        ++st.failureReasons[std::string(r.reason) + " [" + controlTypeName(m.control.type) + "]"];
        if (!(s == before)) ++st.violations;  // a failed step must leave the state unchanged
        return i;
      }
      ++st.steps;
      const double res = loopClosure(m.design, s.q).norm();
      if (res > st.maxResidual) st.maxResidual = res;
      if (!(res <= kSoakClosureTol) || !s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite()) {
        if (st.violations++ == 0) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "episode %lld step %lld: residual %.3g m, finite %d",
                        static_cast<long long>(st.episodes), static_cast<long long>(i), res,
                        static_cast<int>(s.q.allFinite() && s.qd.allFinite() && s.tau.allFinite()));
          st.firstViolation = buf + describeCase(m, before);
        }
      }
      if (i % kSignEvery == 0) {
        const Check cs = checkState(m, s);  // also G q̇ = 0 within kStateClosureTol
        if (!cs.ok && st.violations++ == 0) st.firstViolation = cs.message + describeCase(m, before);
        const Outputs o = observe(m, s);
        if (i > 0 && (o.detA > 0.0) != (prevDetA > 0.0)) ++st.parallelCrossings;
        if (i > 0 && (o.detB > 0.0) != (prevDetB > 0.0)) ++st.serialCrossings;
        prevDetA = o.detA;
        prevDetB = o.detB;
        if (i % plotEvery == 0) {
          ui::PlotSample p;
          p.t = o.t;
          p.thetaD[0] = o.setpoint.x(); p.thetaD[1] = o.setpoint.y();
          p.theta[0] = o.theta.x();     p.theta[1] = o.theta.y();
          p.tau[0] = o.tau.x();         p.tau[1] = o.tau.y();
          plots.push(p);
          trace.push(o.theta);
        }
      }
    }
    return n;
  }

  void event(Model& m, State& s, Stats& st) {
    ++st.events;
    Check c;
    const double r = uniform(0.0, 1.0);
    if (r < 0.5) c = setSetpoint(m, s, drawSetpoint(m, s, st));
    else if (r < 0.8) c = setForce(m, s, coin(0.3) ? Vec2::Zero() : Vec2(uniform(-20, 20), uniform(-20, 20)));
    else if (r < 0.9) c = setControl(m, s, drawControl());
    else {
      DynamicsParams p = m.dynamics;
      for (double& x : p.mass) x = uniform(0.1, 2.0);
      c = setDynamics(m, s, p);
    }
    if (!c.ok) ++st.rejectedEvents;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

int main(int argc, char** argv) {
  std::int64_t steps = kDefaultSteps;
  std::uint64_t seed = 20190910;
  std::int64_t rrrSteps = -1;  // default: steps / 10
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--verbose") {
      verbose = true;
    } else if ((a == "--steps" || a == "--seed" || a == "--rrr-steps") && i + 1 < argc) {
      char* end = nullptr;
      const long long v = std::strtoll(argv[++i], &end, 10);
      if (*end != '\0' || v < 0 || (v == 0 && a != "--rrr-steps")) {
        std::fprintf(stderr, "soak: %s needs a positive integer\n", a.c_str());
        return 2;
      }
      if (a == "--steps") steps = v;
      else if (a == "--rrr-steps") rrrSteps = v;
      else seed = static_cast<std::uint64_t>(v);
    } else {
      std::fprintf(stderr,
                   "usage: fivebar_soak [--steps N] [--rrr-steps M] [--seed S] [--verbose]   (N default %lld, M N/10)\n",
                   static_cast<long long>(kDefaultSteps));
      return 2;
    }
  }
  if (rrrSteps < 0) rrrSteps = steps / 10;
  const auto t0 = std::chrono::steady_clock::now();
  const long rssStart = statusKb("VmRSS:");
  ui::Ring<ui::PlotSample> plots(ui::kPlotCapacity);
  ui::Ring<Vec2> trace(ui::kTraceCapacity);
  Soak soak(seed);
  Stats st;
  long rssWarm = -1;
  while (st.steps < steps) {
    soak.episode(steps - st.steps, st, plots, trace);
    if (rssWarm < 0) rssWarm = statusKb("VmRSS:");  // after the first episode: buffers allocated
  }
  // The memory bound is the five-bar's run's (its ring buffers fed for 10M steps); taken
  // before the 3-RRR part, whose own checks are the steps'.
  const long rssEnd = statusKb("VmRSS:"), hwm = statusKb("VmHWM:");
  const auto tRrr = std::chrono::steady_clock::now();
  const double secs = std::chrono::duration<double>(tRrr - t0).count();
  fivebar::soak::RrrStats rs;
  fivebar::soak::RrrSoak(seed + 1).run(rrrSteps, rs);
  const double rrrSecs = std::chrono::duration<double>(std::chrono::steady_clock::now() - tRrr).count();
  const long growth = rssEnd - rssWarm;
  const bool memOk = rssStart < 0 || growth < kMaxRssGrowthKb;
  const bool crossed = st.parallelCrossings > 0 && st.serialCrossings > 0;
  std::printf("soak: %lld steps in %.1f s (%.2f M steps/s), %lld episodes, %lld events (%lld rejected), "
              "%lld exact singular setpoints\n",
              static_cast<long long>(st.steps), secs, static_cast<double>(st.steps) / secs / 1e6,
              static_cast<long long>(st.episodes), static_cast<long long>(st.events),
              static_cast<long long>(st.rejectedEvents), static_cast<long long>(st.singularSetpoints));
  std::printf("soak: crossings parallel %lld serial %lld; step failures %lld; max residual %.3g m "
              "(bound %g); violations %lld\n",
              static_cast<long long>(st.parallelCrossings), static_cast<long long>(st.serialCrossings),
              static_cast<long long>(st.stepFailures), st.maxResidual, kSoakClosureTol,
              static_cast<long long>(st.violations));
  std::printf("soak: RSS start %ld kB, after episode 1 %ld kB, end %ld kB (growth %ld kB, bound %ld), "
              "peak %ld kB; plot ring %zu/%zu, trace %zu/%zu\n",
              rssStart, rssWarm, rssEnd, growth, kMaxRssGrowthKb, hwm, plots.size(), plots.capacity(),
              trace.size(), trace.capacity());
  for (const auto& [reason, count] : st.failureReasons)
    std::printf("soak: step failure x%lld: %s\n", static_cast<long long>(count), reason.c_str());
  if (st.stepFailures && verbose) std::printf("soak: first step failure: %s\n", st.firstFailure.c_str());
  if (st.violations) std::printf("soak: first violation: %s\n", st.firstViolation.c_str());
  std::printf("soak: 3-RRR %lld steps in %.1f s, %lld episodes, %lld events (%lld rejected); crossings parallel "
              "%lld serial %lld; step failures %lld; max residual %.3g m; violations %lld\n",
              static_cast<long long>(rs.steps), rrrSecs, static_cast<long long>(rs.episodes),
              static_cast<long long>(rs.events), static_cast<long long>(rs.rejectedEvents),
              static_cast<long long>(rs.parallelCrossings), static_cast<long long>(rs.serialCrossings),
              static_cast<long long>(rs.stepFailures), rs.maxResidual, static_cast<long long>(rs.violations));
  for (const auto& [reason, count] : rs.failureReasons)
    std::printf("soak: 3-RRR step failure x%lld: %s\n", static_cast<long long>(count), reason.c_str());
  if (!rs.firstProblem.empty()) std::printf("soak: 3-RRR first problem: %s\n", rs.firstProblem.c_str());
  // Crossings are required once the 3-RRR part is long enough to hold passive episodes.
  constexpr std::int64_t kRrrCrossingSteps = 200000;
  const bool rrrOk = rs.steps >= rrrSteps && rs.violations == 0 && rs.stepFailures == 0 &&
                     (rrrSteps < kRrrCrossingSteps || (rs.parallelCrossings > 0 && rs.serialCrossings > 0));
  const bool ok = st.violations == 0 && st.stepFailures == 0 && memOk && crossed && rrrOk;  // issue 14: no failed step
  std::printf("soak: %s\n", ok ? "ok" : (!crossed ? "FAILED (no singularity crossed)"
                                        : st.stepFailures ? "FAILED (failed steps)"
                                        : !rrrOk ? "FAILED (3-RRR part)" : "FAILED"));
  return ok ? 0 : 1;
}
