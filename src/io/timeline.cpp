// The timeline player (timeline.hpp): start, apply due events, step — in that one order.
#include "io/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar {

bool onStepGrid(double t, double dt, std::int64_t& n) {
  const double r = std::round(t / dt);
  n = static_cast<std::int64_t>(r);
  return std::fabs(r * dt - t) <= 1e-9 * std::max(1.0, std::fabs(t));
}

std::int64_t eventStep(const Scenario& s, const Event& e) {
  return static_cast<std::int64_t>(std::llround(e.t / s.model.dt));
}

std::int64_t totalSteps(const Scenario& s) { return std::llround(s.duration / s.model.dt); }

std::int64_t outputEvery(const Scenario& s) {
  return std::max<std::int64_t>(1, std::llround(s.outputDt / s.model.dt));
}

Check startFromInitial(const Scenario& s, ScenarioRun& run) {
  ScenarioRun r;
  const InitialState& i = s.initial;
  const Check c = i.kind == InitialState::Kind::Angles
                      ? initStateFromAngles(s.model, i.theta, i.assembly, i.omega, r.state)
                      : initStateFromPoint(s.model, i.p, i.working1, i.working2, i.omega, r.state);
  if (!c.ok) return c;
  const Check e = applyDueEvents(s, r);
  if (!e.ok) return e;
  run = r;
  return {};
}

Check startRun(const Scenario& s, ScenarioRun& run) {
  if (s.run) {
    run = *s.run;
    return {};
  }
  return startFromInitial(s, run);
}

Check applyDueEvents(const Scenario& s, ScenarioRun& run) {
  while (run.nextEvent < s.events.size() && eventStep(s, s.events[run.nextEvent]) <= run.state.step) {
    const Event& e = s.events[run.nextEvent++];
    if (e.hasSetpoint) {
      const Check c = setSetpoint(s.model, run.state, e.setpoint);
      if (!c.ok) return c;
    }
    if (e.hasForce) {
      const Check c = setForce(s.model, run.state, e.force);
      if (!c.ok) return c;
    }
  }
  return {};
}

Check stepRun(const Scenario& s, ScenarioRun& run) {
  ScenarioRun next = run;
  const StepResult sr = step(s.model, next.state);
  if (!sr.ok) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "at t = %.6g s: ", run.state.t);
    return {false, std::string(buf) + sr.reason};
  }
  const Check c = applyDueEvents(s, next);
  if (!c.ok) return c;
  run = next;
  return {};
}

Check runScenario(const Scenario& s, const SampleFn& onSample, std::int64_t untilStep, ScenarioRun* finalRun) {
  ScenarioRun run;
  Check c = startRun(s, run);
  if (!c.ok) return c;
  const std::int64_t last = untilStep < 0 ? totalSteps(s) : std::min(untilStep, totalSteps(s));
  const std::int64_t every = outputEvery(s);
  for (;;) {
    if (run.state.step % every == 0) onSample(s.model, run.state);
    if (run.state.step >= last) break;
    c = stepRun(s, run);
    if (!c.ok) return c;
  }
  if (finalRun) *finalRun = run;
  return {};
}

Check runRrrScenario(const RrrScenario& s, const RrrSampleFn& onSample) {
  rrr::State st;
  std::size_t next = 0;
  const Check start = rrrStartState(s, st, next);
  if (!start.ok) return start;
  const rrr::Model m = rrrModel(s);
  std::int64_t total = 0, every = 1;
  onStepGrid(s.duration, s.dt, total);
  onStepGrid(s.outputDt, s.dt, every);
  every = std::max<std::int64_t>(1, every);
  onSample(m, st);
  while (st.step < total) {
    const StepResult r = rrr::step(m, st);
    if (!r.ok) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "at t = %g s: ", st.t);
      return {false, buf + std::string(r.reason)};
    }
    while (next < s.events.size()) {
      std::int64_t n = 0;
      onStepGrid(s.events[next].t, s.dt, n);
      if (n > st.step) break;
      const RrrEvent& e = s.events[next++];
      Check c;
      if (e.hasSetpoint && !(c = rrr::setSetpoint(m, st, e.setpoint)).ok) return c;
      if (e.hasForce && !(c = rrr::setWrench(m, st, e.force)).ok) return c;
    }
    if (st.step % every == 0) onSample(m, st);
  }
  return {};
}

}  // namespace fivebar
