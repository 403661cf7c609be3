// The 3-RRR's run in the lab session (src/session/session_rrr.cpp, issue 16): the session
// steps the 3-RRR on the one timeline, so N steps of it equal runRrrScenario bit for bit; a
// file or link saved mid-run continues exactly as the uninterrupted run; undo of a live edit
// while running restores the run as it was before, bit for bit; the run snapshot of a 3-RRR
// file is validated like the five-bar's. Plus a seeded property walk over 3-RRR actions.
#include "test_budget.hpp"
#include "io/permalink.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"
#include "session/session.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace fivebar;

namespace {

constexpr double kRrrResidualTol = 1e-9;   // m, rrr::checkState's closure bound (kStateClosureTol)
constexpr std::int64_t kRunSteps = 1500;   // 1.5 s: across the setpoint event at t = 1 s
constexpr std::int64_t kSaveStep = 700;    // a save in the middle of the run
constexpr int kPropertyActions = 400;      // random 3-RRR actions
constexpr int kPropertyContinueSteps = 200; // steps compared after save → load in the walk

Scenario pidWrench() {
  const ScenarioParse p = loadScenarioFile(std::string(FIVEBAR_SOURCE_DIR) + "/tests/scenarios/rrr/pid_wrench.json");
  INFO(p.message);
  REQUIRE(p.ok);
  return p.scenario;
}

// The uninterrupted run of the scenario's 3-RRR part up to `until` steps (from its snapshot, if any).
RrrRun playedTo(const Scenario& sc, std::int64_t until) {
  RrrRun end;
  const Check c = runRrrScenario(sc.rrr, [](const rrr::Model&, const rrr::State&) {}, until, &end,
                                 sc.run ? &sc.run->rrr : nullptr);
  INFO(c.message);
  REQUIRE(c.ok);
  return end;
}

Session loaded(const Scenario& sc) {
  Session s;
  REQUIRE(s.load(sc, "load"));
  return s;
}

// The session as a file would hold it, read back into a new session.
Session reloaded(const Session& s) {
  const std::string text = serialiseScenario(s.save(LabSettings{}));
  const ScenarioParse p = parseScenario(text);
  INFO(p.message << "\n" << text);
  REQUIRE(p.ok);
  Session back;
  REQUIRE(back.load(p.scenario, "load"));
  return back;
}

double seconds(std::int64_t steps, const Session& s) { return static_cast<double>(steps) * s.rrrSetup().dt; }

}  // namespace

TEST_CASE("session 3-RRR run: runUntil and Start + advance step the 3-RRR exactly as runRrrScenario") {
  const Scenario sc = pidWrench();
  Session s = loaded(sc);
  REQUIRE(s.robot() == Robot::Rrr);
  REQUIRE(s.runUntil(seconds(kRunSteps, s)));
  CHECK_FALSE(s.running());
  CHECK(s.rrrSimState().step == kRunSteps);
  const RrrRun want = playedTo(sc, kRunSteps);
  CHECK(s.rrrRun() == want);  // bit for bit: state and timeline cursor
  CHECK(s.rrrRun().nextEvent == 1);  // the setpoint at t = 1 s applied, the wrench at 10 s not yet
  CHECK(s.simTime() == want.state.t);
  // the pose shown is the run's, closed; the statics use the run's wrench
  CHECK(s.rrrPose().q == s.rrrSimState().q.head<3>());
  CHECK(rrr::closureError(s.rrrDesign(), s.rrrPose()) < kRrrResidualTol);
  CHECK(s.rrrSimOutputs().constraintError <= kRrrResidualTol);
  CHECK(s.rrrSimOutputs().setpoint == sc.rrr.events[0].setpoint);
  // the samples follow the run at the plot period: the last one is the state now
  REQUIRE(s.rrrSamples().size() > 100);
  CHECK(s.rrrSamples().back().t == s.simTime());

  // Start, then wall-clock frames at 3× speed: the same steps again
  Session f = loaded(sc);
  REQUIRE(f.setSpeed(3.0));
  f.start();
  CHECK(f.running());
  for (int i = 0; i < 30; ++i) f.advance(1.0 / 60.0);
  f.pause();
  // paused, the slices are exactly those at the run's φ and θ3 (running, they follow by kRrrSliceFollow)
  rrr::SliceSet ws, js;
  rrr::computeWorkspaceSlice(f.rrrDesign(), f.rrrPose().x.z(), ws);
  rrr::computeJointSlice(f.rrrDesign(), f.rrrPose().q.z(), js);
  CHECK(ws.points == f.rrrWorkspaceSlice().points);
  CHECK(js.points == f.rrrJointSlice().points);
  const std::int64_t n = f.rrrSimState().step;
  CHECK(n >= 1400);  // 30 frames of 1/60 s at 3× ≈ 1.5 s
  CHECK(n <= 1510);
  CHECK(f.rrrRun() == playedTo(sc, n));
  // Reset returns to the document's start; the five-bar's run was never touched
  const ScenarioRun before = f.run();
  f.reset();
  CHECK(f.rrrSimState().step == 0);
  CHECK(f.rrrRun() == playedTo(sc, 0));
  CHECK(f.run().state == before.state);
}

TEST_CASE("session 3-RRR run: a file saved mid-run, and its link, continue bit for bit like the uninterrupted run") {
  const Scenario sc = pidWrench();
  Session s = loaded(sc);
  REQUIRE(s.runUntil(seconds(kSaveStep, s)));
  const Scenario saved = s.save(LabSettings{});
  REQUIRE(saved.run.has_value());
  CHECK(saved.run->rrr == s.rrrRun());
  // the file: the same document and run after load (rrr::State == is bitwise)
  Session file = reloaded(s);
  CHECK(file.document() == s.document());
  CHECK(file.rrrRun() == s.rrrRun());
  CHECK(file.simTime() == s.simTime());
  // the link
  const std::string fragment = encodePermalink(saved);
  CHECK(permalinkFits(fragment));
  const PermalinkDecode link = decodePermalink(fragment);
  INFO(link.message);
  REQUIRE(link.ok);
  Session opened = loaded(link.scenario);
  CHECK(opened.document() == s.document());
  CHECK(opened.rrrRun() == s.rrrRun());
  // continue all three to 1.5 s: bit-identical to each other and to the uninterrupted run
  const RrrRun want = playedTo(sc, kRunSteps);
  for (Session* x : {&s, &file, &opened}) {
    REQUIRE(x->runUntil(seconds(kRunSteps, *x)));
    CHECK(x->rrrRun() == want);
  }
  // a running session saves its running flag and loads running
  Session r = loaded(sc);
  r.start();
  r.advance(0.05);
  Session back = reloaded(r);
  CHECK(back.running());
  CHECK(back.rrrRun() == r.rrrRun());
}

TEST_CASE("session 3-RRR run: undo of a setpoint or wrench edit while running restores the run bit for bit, paused") {
  Session s = loaded(pidWrench());
  s.start();
  for (int i = 0; i < 20; ++i) s.advance(1.0 / 60.0);
  REQUIRE(s.running());
  const Document doc = s.document();
  const RrrRun before = s.rrrRun();
  REQUIRE(before.state.step > 0);
  const rrr::Vec3 sp = before.state.setpoint + rrr::Vec3(0.05, -0.05, 0.02);
  REQUIRE(s.setRrrSetpoint(sp));
  CHECK(s.running());                     // a live edit: the run goes on
  CHECK(s.document() == doc);             // mid-run: not the document's
  CHECK(s.rrrSimState().setpoint == sp);
  for (int i = 0; i < 10; ++i) s.advance(1.0 / 60.0);
  const RrrRun edited = s.rrrRun();
  REQUIRE(s.undo());
  CHECK_FALSE(s.running());
  CHECK(s.rrrRun() == before);            // the run just before the edit, bit for bit
  CHECK(s.document() == doc);
  REQUIRE(s.lastMessage() != nullptr);
  CHECK(s.lastMessage()->text.rfind("undone: setpoint — paused at t = ", 0) == 0);
  REQUIRE(s.redo());
  CHECK(s.rrrRun() == edited);            // the run as it was when undo was pressed
  CHECK(s.rrrSimState().setpoint == sp);
  // a wrench while paused mid-run: live too; undo restores
  const RrrRun atWrench = s.rrrRun();
  REQUIRE(s.setRrrWrench(rrr::Vec3(0.3, -0.2, 0.01)));
  CHECK(s.rrrSimState().wrench == rrr::Vec3(0.3, -0.2, 0.01));
  CHECK(s.rrrStatics().s.tau.allFinite());
  REQUIRE(s.undo());
  CHECK(s.rrrRun() == atWrench);
  // out of reach or out of range: refused with the reason, nothing changes
  const RrrRun kept = s.rrrRun();
  CHECK_FALSE(s.setRrrSetpoint(rrr::Vec3(9.0, 9.0, 9.0)));
  CHECK(s.lastMessage()->text.rfind("setpoint not applied: setpoint: ", 0) == 0);
  CHECK_FALSE(s.setRrrWrench(rrr::Vec3(2e3, 0.0, 0.0)));
  CHECK(s.lastMessage()->text.rfind("wrench not applied: ", 0) == 0);
  CHECK(s.rrrRun() == kept);
  // Reset forgets the mid-run edits: the document's setpoint and wrench
  s.reset();
  CHECK(s.rrrRun() == playedTo(pidWrench(), 0));
}

TEST_CASE("session 3-RRR run: edits at t = 0 are the document's; drags wait for a pause; gains act at once") {
  Session s;
  REQUIRE(s.setRobot(Robot::Rrr));
  // at t = 0 the wrench and the setpoint edit the document and the run restarts from it
  REQUIRE(s.setRrrWrench(rrr::Vec3(0.2, 0.1, 0.0)));
  CHECK(s.rrrSetup().wrench == rrr::Vec3(0.2, 0.1, 0.0));
  const rrr::Vec3 sp = s.rrrPose().q + rrr::Vec3(0.1, 0.0, -0.1);
  REQUIRE(s.setRrrSetpoint(sp));
  REQUIRE(s.rrrSetup().events.size() == 1);
  CHECK(s.rrrSetup().events[0].t == 0.0);
  CHECK(s.rrrSetup().events[0].setpoint == sp);
  CHECK(s.rrrSimState().setpoint == sp);
  CHECK(s.rrrSimState().wrench == rrr::Vec3(0.2, 0.1, 0.0));
  // Start is no longer refused: it runs
  s.start();
  CHECK(s.running());
  s.advance(0.1);
  CHECK(s.simTime() > 0.0);
  CHECK(s.simulationActive());
  // drags and choices of solution are refused while running, with the reason
  const RrrRun running = s.rrrRun();
  CHECK_FALSE(s.rrrTranslate(s.rrrPose().x.head<2>() + Vec2(0.01, 0.0)));
  CHECK(s.lastMessage()->text == "pause the control simulation to move the robot by hand");
  CHECK_FALSE(s.selectRrrAssembly(0));
  CHECK(s.rrrRun() == running);
  // gains while running act at once (τ of this state recomputed); too stiff is refused
  rrr::ControlParams c = s.rrrSetup().control;
  c.P = {20.0, 20.0, 20.0};
  REQUIRE(s.setRrrControl(c));
  CHECK(s.rrrSetup().control == c);
  CHECK(s.rrrSimState().tau != running.state.tau);
  c.P = {1e6, 1e6, 1e6};
  CHECK_FALSE(s.setRrrControl(c));
  CHECK(s.lastMessage()->text.rfind("control not applied: ", 0) == 0);
  rrr::DynamicsParams d = s.rrrSetup().dynamics;
  d.platformMass = 0.8;
  REQUIRE(s.setRrrDynamics(d));
  CHECK(s.rrrSetup().dynamics.platformMass == 0.8);
  d.l1Mass[1] = -1.0;
  CHECK_FALSE(s.setRrrDynamics(d));
  // paused mid-run, a drag restarts the run from the dragged pose (the hand holds it: no step-0 setpoint)
  s.pause();
  s.advance(0.1);
  REQUIRE(s.rrrTranslate(s.rrrPose().x.head<2>() + Vec2(0.005, 0.0)));
  CHECK(s.rrrSimState().step == 0);
  CHECK(s.rrrSetup().events.empty());
  CHECK(s.rrrSimState().setpoint == s.rrrPose().q);
  // a torque limit shows in the controller's status while it clips
  c = s.rrrSetup().control;
  c.P = {10.0, 10.0, 10.0};
  c.torqueLimit = {1e-4, 1e-4, 1e-4};
  REQUIRE(s.setRrrControl(c));
  REQUIRE(s.setRrrSetpoint(s.rrrPose().q + rrr::Vec3(0.3, 0.0, 0.0)));
  REQUIRE(s.runUntil(0.05));
  CHECK(s.rrrSimOutputs().control.saturated);
  CHECK(s.rrrSimState().tau.cwiseAbs().maxCoeff() <= 1e-4);
  // the five-bar's run waits in memory while the 3-RRR runs, and goes on after the switch back
  REQUIRE(s.setRobot(Robot::FiveBar));
  CHECK(s.simTime() == 0.0);
  REQUIRE(s.runUntil(0.02));
  const RrrRun rrrWaiting = s.rrrRun();
  REQUIRE(s.setRobot(Robot::Rrr));
  CHECK(s.rrrRun() == rrrWaiting);
  CHECK(s.simTime() == rrrWaiting.state.t);
}

TEST_CASE("scenario 3-RRR run snapshot: written in the run format, read back exactly, validated with the key path") {
  Scenario sc = pidWrench();
  const RrrRun mid = playedTo(sc, kSaveStep);
  sc.run = ScenarioRun{};
  sc.run->rrr = mid;
  const std::string text = serialiseScenario(sc);
  const ScenarioParse back = parseScenario(text);
  INFO(back.message);
  REQUIRE(back.ok);
  CHECK(back.scenario == sc);
  CHECK(back.scenario.run->rrr == sc.run->rrr);
  CHECK(validateScenario(sc).ok);
  // continuing the snapshot on the timeline equals the uninterrupted run
  CHECK(playedTo(back.scenario, kRunSteps) == playedTo(pidWrench(), kRunSteps));
  // bad snapshots: refused with the key path
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  const std::string stepText = "\"step\": " + std::to_string(kSaveStep);
  const std::string nextText = "\"next_event\": 0";
  REQUIRE(text.find(nextText) != std::string::npos);
  const struct { std::string text; const char* path; } bad[] = {
      {edited(stepText, "\"step\": 30000"), "run.step: after the end"},
      {edited(stepText, "\"step\": 1200"), "run.t: must be step · dt"},
      {edited(nextText, "\"next_event\": 1"), "run.next_event: events[0]"},
      {edited(nextText, "\"next_event\": 3"), "run.next_event: must be ≤ the number of events"},
      {edited("\"h_next\"", "\"h_nxt\""), "run.h_nxt: unknown key"},
      {edited("\"version\": 2", "\"version\": 1"), "run: needs \"version\": 2"},
  };
  for (const auto& b : bad) {
    const ScenarioParse p = parseScenario(b.text);
    INFO(b.path << " -> " << p.message);
    CHECK_FALSE(p.ok);
    CHECK(p.message.rfind(b.path, 0) == 0);
  }
  // an open loop: the core's checkState refuses it
  Scenario open = sc;
  open.run->rrr.state.q[rrr::kX] += 1e-3;
  const ScenarioParse p = parseScenario(serialiseScenario(open));
  INFO(p.message);
  CHECK_FALSE(p.ok);
  CHECK(p.message.rfind("run: ", 0) == 0);
  CHECK_FALSE(validateScenario(open).ok);
}

TEST_CASE("session 3-RRR property: random actions — save/load, continuation and undo are exact") {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](int n) { return static_cast<int>(u(rng) * n) % n; };
  Session s = loaded(pidWrench());
  int refused = 0, continued = 0;
  const int actions = test::budget(kPropertyActions);  // a quarter under the sanitizers
  for (int k = 0; k < actions; ++k) {
    bool ok = true;
    switch (pick(12)) {
      case 0: s.start(); s.advance(0.02 + 0.05 * u(rng)); break;
      case 1: s.pause(); break;
      case 2: ok = s.runUntil(s.simTime() + 0.001 * pick(100)); break;
      case 3: ok = s.setRrrSetpoint(s.rrrSimState().setpoint + rrr::Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.2); break;
      case 4: ok = s.setRrrWrench(rrr::Vec3(u(rng) - 0.5, u(rng) - 0.5, pick(8) == 0 ? 5e3 : 0.02 * (u(rng) - 0.5))); break;
      case 5: ok = s.rrrTranslate(s.rrrPose().x.head<2>() + Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.01); break;
      case 6: {
        rrr::ControlParams c = s.rrrSetup().control;
        c.P[static_cast<std::size_t>(pick(3))] = pick(6) == 0 ? 1e9 : 5.0 + 20.0 * u(rng);
        ok = s.setRrrControl(c);
        break;
      }
      case 7: if (pick(4) == 0) s.reset(); break;
      case 8: ok = s.undoCount() > 1 && s.undo(); break;  // not the load: a file holds one robot
      case 9: ok = s.redo(); break;
      case 10: s = reloaded(s); break;
      case 11: ok = s.setCharacteristicLength(0.05 + 0.1 * u(rng)); break;
    }
    refused += !ok;
    INFO("action " << k);
    REQUIRE(rrr::checkState(rrrModel(s.rrrSetup()), s.rrrSimState()).ok);
    const Session back = reloaded(s);
    INFO(serialiseScenario(s.document().setup) << "\n---\n" << serialiseScenario(back.document().setup));
    REQUIRE(back.document() == s.document());
    REQUIRE(back.rrrRun() == s.rrrRun());
    CHECK(back.running() == s.running());
    if (k % 9 == 0) {
      Session a = s, b = back;
      const double until = a.simTime() + kPropertyContinueSteps * a.rrrSetup().dt;
      CHECK(a.runUntil(until) == b.runUntil(until));
      CHECK(a.rrrRun() == b.rrrRun());
      ++continued;
    }
  }
  // undo of everything in the history: every run it restores is a valid state
  s.pause();
  while (s.undoCount() > 0) {
    REQUIRE(s.undo());
    if (s.robot() == Robot::Rrr) REQUIRE(rrr::checkState(rrrModel(s.rrrSetup()), s.rrrSimState()).ok);
  }
  WARN("session 3-RRR property: " << actions << " actions, " << refused << " refused, " << continued
       << " continuations of " << kPropertyContinueSteps << " steps");
  CHECK(refused > 0);
  CHECK(continued > 10);
}
