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

std::int64_t rrrEventStep(const RrrScenario& s, const RrrEvent& e) {
  return static_cast<std::int64_t>(std::llround(e.t / s.dt));
}

std::int64_t totalRrrSteps(const RrrScenario& s) { return std::llround(s.duration / s.dt); }

std::int64_t rrrOutputEvery(const RrrScenario& s) { return std::max<std::int64_t>(1, std::llround(s.outputDt / s.dt)); }

Check startRrrFromInitial(const RrrScenario& s, RrrRun& run) {
  RrrScenario resolved = s;
  const Check c = resolveRrrStart(resolved);
  if (!c.ok) return c;
  RrrRun r;
  const Check st = rrrStartState(resolved, r.state, r.nextEvent);
  if (!st.ok) return st;
  run = r;
  return {};
}

Check applyRrrDueEvents(const RrrScenario& s, const rrr::Model& m, RrrRun& run) {
  while (run.nextEvent < s.events.size() && rrrEventStep(s, s.events[run.nextEvent]) <= run.state.step) {
    const RrrEvent& e = s.events[run.nextEvent++];
    if (e.hasSetpoint) {
      const Check c = rrr::setSetpoint(m, run.state, e.setpoint);
      if (!c.ok) return c;
    }
    if (e.hasForce) {
      const Check c = rrr::setWrench(m, run.state, e.force);
      if (!c.ok) return c;
    }
  }
  return {};
}

Check stepRrrRun(const RrrScenario& s, const rrr::Model& m, RrrRun& run) {
  RrrRun next = run;
  const StepResult r = rrr::step(m, next.state);
  if (!r.ok) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "at t = %.6g s: ", run.state.t);
    return {false, std::string(buf) + r.reason};
  }
  const Check c = applyRrrDueEvents(s, m, next);
  if (!c.ok) return c;
  run = next;
  return {};
}

Check runRrrScenario(const RrrScenario& s, const RrrSampleFn& onSample, std::int64_t untilStep, RrrRun* finalRun,
                     const RrrRun* from) {
  RrrRun run;
  if (from) {
    run = *from;
  } else {
    const Check c = startRrrFromInitial(s, run);
    if (!c.ok) return c;
  }
  const rrr::Model m = rrrModel(s);
  const std::int64_t last = untilStep < 0 ? totalRrrSteps(s) : std::min(untilStep, totalRrrSteps(s));
  const std::int64_t every = rrrOutputEvery(s);
  for (;;) {
    if (run.state.step % every == 0) onSample(m, run.state);
    if (run.state.step >= last) break;
    const Check c = stepRrrRun(s, m, run);
    if (!c.ok) return c;
  }
  if (finalRun) *finalRun = run;
  return {};
}

}  // namespace fivebar
