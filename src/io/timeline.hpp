// The timeline of a scenario: the one place where events meet steps. The command line
// (`simulate`), the lab session, the lessons and the tests all play scenarios through it.
//
//   start:  the initial state (or the scenario's "run" snapshot), then the events due at
//           its step, in file order;
//   step:   one step of model.dt, then the events due at the new step.
// So a ScenarioRun always has the events of its own step applied, and a row sampled at step n
// already shows an event at t = n·dt. Saving a ScenarioRun at any step and continuing from it gives
// bit-identical rows (README, "Lifecycle").
#pragma once

#include "io/scenario.hpp"

#include <cstdint>
#include <functional>

namespace fivebar {

// Whether t lies on the step grid n·dt (within 1e-9 relative), and its n. Both robots' files.
bool onStepGrid(double t, double dt, std::int64_t& n);
// The step index of an event time (t on the dt grid).
std::int64_t eventStep(const Scenario& s, const Event& e);
// The last step of the scenario: duration / dt.
std::int64_t totalSteps(const Scenario& s);
// output_dt / dt (≥ 1).
std::int64_t outputEvery(const Scenario& s);

// The run at the start: s.run if the scenario has one, else the initial state with the
// events due at step 0 applied. Fails only for a scenario that was not validated.
Check startRun(const Scenario& s, ScenarioRun& run);
// The initial state with the events due at step 0, ignoring s.run (what Reset returns to).
Check startFromInitial(const Scenario& s, ScenarioRun& run);
// Applies the events due at run.state.step (t = step·dt), in file order.
Check applyDueEvents(const Scenario& s, ScenarioRun& run);
// One step of s.model.dt, then the events due at the new step. On failure the message
// says when and why, and `run` is unchanged.
Check stepRun(const Scenario& s, ScenarioRun& run);

// Plays the scenario from startRun: a sample at every step n that is a multiple of
// output_dt / dt, from the start's step to `untilStep` (default: the end, duration / dt).
// `finalRun`, if given, receives the run at untilStep (to save and continue later).
using SampleFn = std::function<void(const Model&, const State&)>;
Check runScenario(const Scenario& s, const SampleFn& onSample, std::int64_t untilStep = -1,
                  ScenarioRun* finalRun = nullptr);

// The 3-RRR's timeline (issue 16), the same rules on its part of the scenario (RrrScenario,
// RrrRun): the start state with the events due at step 0, then one step of dt and the events
// due at the new step; a sample at every multiple of output_dt / dt.
std::int64_t rrrEventStep(const RrrScenario& s, const RrrEvent& e);
std::int64_t totalRrrSteps(const RrrScenario& s);   // duration / dt
std::int64_t rrrOutputEvery(const RrrScenario& s);  // output_dt / dt (≥ 1)
// The initial state with the events due at step 0 (what Reset returns to); resolves the
// initial configuration of a copy of s (s.start need not be current).
Check startRrrFromInitial(const RrrScenario& s, RrrRun& run);
// Applies the events due at run.state.step, in file order (m = rrrModel(s)).
Check applyRrrDueEvents(const RrrScenario& s, const rrr::Model& m, RrrRun& run);
// One step of dt, then the events due at the new step. On failure the message says when and
// why, and `run` is unchanged.
Check stepRrrRun(const RrrScenario& s, const rrr::Model& m, RrrRun& run);
// Plays the 3-RRR part of a scenario from `from` (a run snapshot, e.g. Scenario::run's rrr)
// or, without it, from the start: a sample at every step n that is a multiple of
// output_dt / dt, up to `untilStep` (default: the end). `finalRun`, if given, receives the run
// at untilStep (to save and continue later).
using RrrSampleFn = std::function<void(const rrr::Model&, const rrr::State&)>;
Check runRrrScenario(const RrrScenario& s, const RrrSampleFn& onSample, std::int64_t untilStep = -1,
                     RrrRun* finalRun = nullptr, const RrrRun* from = nullptr);

}  // namespace fivebar
