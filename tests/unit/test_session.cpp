// The lab session (src/session/session.hpp): the lifecycle rules of the README one by one,
// and a seeded property test over random session actions — after each action save → load
// gives an equal session, save → load → continue equals continue bit for bit, and undo of
// everything returns the first document, redo of everything the last.
#include "test_budget.hpp"
#include "io/lessons.hpp"
#include "io/permalink.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"
#include "session/session.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <random>

using namespace fivebar;

namespace {

constexpr int kPropertyActions = 10000;   // random actions (FIVEBAR_SESSION_ACTIONS overrides)
constexpr int kSegmentActions = 120;      // actions per fresh session (< kUndoMaxEntries edits)
constexpr int kContinueSteps = 500;       // steps compared after save → load
constexpr int kContinueEvery = 7;         // the continuation check every so many actions
constexpr double kResidualTol = 1e-9;     // m, checkState's closure bound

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

void requireSameSession(const Session& a, const Session& b) {
  const Document &da = a.document(), &db = b.document();
  INFO("mode " << int(da.mode) << "/" << int(db.mode) << " speed " << da.speed << "/" << db.speed << " lesson "
       << da.lesson << int(da.lessonAttached) << "/" << db.lesson << int(db.lessonAttached));
  INFO("setup equal " << (da.setup == db.setup) << "\n" << (da.setup == db.setup ? "" : serialiseScenario(da.setup) + serialiseScenario(db.setup)));
  CHECK(da == db);
  CHECK(a.run() == b.run());
  CHECK(a.running() == b.running());
}

int actionCount() {
  const char* env = std::getenv("FIVEBAR_SESSION_ACTIONS");
  return env ? std::max(1, std::atoi(env)) : test::budget(kPropertyActions);
}

}  // namespace

TEST_CASE("session: Reset then Start keeps the document's initial velocity") {
  Session s;
  REQUIRE(s.startLesson("cross-parallel"));
  const Vec2 omega0 = s.simOutputs().omega;
  REQUIRE(omega0.norm() > 0.1);
  REQUIRE(s.runUntil(0.2));
  s.reset();
  CHECK(s.simTime() == 0.0);
  CHECK(s.simOutputs().omega == omega0);
  CHECK(s.plots().size() == 1);
  const Vec2 q0 = s.pose().q;
  s.start();
  s.advance(0.1);
  CHECK((s.pose().q - q0).norm() > 1e-3);  // it moves again
}

TEST_CASE("session: Close lesson removes its timeline — nothing replays after Reset") {
  Session s;
  REQUIRE(s.startLesson("fig6-serial-force"));
  const std::size_t events = s.document().setup.events.size();
  REQUIRE(events == 2);  // the singular setpoint at 0, the force at 60 s
  REQUIRE(s.closeLesson());
  CHECK(s.lesson() == nullptr);
  CHECK(s.document().setup.events.size() == 1);  // only the start stays
  s.reset();
  REQUIRE(s.runUntil(61.0));
  CHECK(s.force() == Vec2::Zero());
}

TEST_CASE("session: a drag in a paused lesson restarts it from t = 0 with the timeline rewound") {
  Session s;
  REQUIRE(s.startLesson("fig6-serial-force"));
  REQUIRE(s.runUntil(61.0));
  REQUIRE(s.force() != Vec2::Zero());
  REQUIRE(s.moveInputs(s.pose().q + Vec2(0.01, 0.0)));
  CHECK(s.simTime() == 0.0);
  // The robot holds where it was put (the singular setpoint is gone); the force is pending again.
  REQUIRE(s.document().setup.events.size() == 1);
  CHECK(s.run().nextEvent == 0);
  CHECK(s.force() == Vec2::Zero());
  CHECK_FALSE(s.lessonAttached());
  REQUIRE(s.runUntil(60.0));
  CHECK(s.force() != Vec2::Zero());
}

TEST_CASE("session: a link made at 30 s of Fig. 6 keeps t, the setpoint, the integral and the pending force") {
  Session s;
  REQUIRE(s.startLesson("fig6-serial-force"));
  REQUIRE(s.runUntil(30.0));
  Session link = reloaded(s);
  requireSameSession(s, link);
  CHECK(link.simTime() == 30.0);
  CHECK(link.lessonAttached());
  CHECK(link.run().nextEvent == 1);
  REQUIRE(link.runUntil(120.0));
  REQUIRE(s.runUntil(120.0));
  CHECK(link.run() == s.run());  // continues identically
  CHECK(link.simState().tau.norm() < kLessonZeroTorque);
  CHECK(link.lessonCheck().holds);
}

TEST_CASE("session: a design change clears the plots; a setpoint edit detaches the lesson's check") {
  Session s;
  REQUIRE(s.startLesson("fig7-parallel-force"));
  REQUIRE(s.runUntil(1.0));
  REQUIRE(s.plots().size() > 50);
  CHECK(s.lessonAttached());
  REQUIRE(s.setSetpoint(Vec2(1.2, 2.0)));
  CHECK_FALSE(s.lessonAttached());
  REQUIRE(s.lastMessage());
  CHECK(s.lastMessage()->text == kLessonDetachedNote);
  REQUIRE(s.restartLesson());
  CHECK(s.lessonAttached());
  Design d = s.design();
  d.l1 = 0.21;
  REQUIRE(s.setDesign(d));
  CHECK(s.plots().size() == 1);
  CHECK(s.simTime() == 0.0);
}

TEST_CASE("session: undo and redo of a mode change leave the run going; of a force, pause at the state before") {
  Session s;
  REQUIRE(s.startLesson("fig6-serial-force"));
  s.start();
  s.advance(0.2);
  const double t1 = s.simTime();
  REQUIRE(s.setMode(KinematicsMode::Inverse));
  s.advance(0.2);
  REQUIRE(s.undo());
  CHECK(s.mode() == KinematicsMode::Forward);
  CHECK(s.running());
  CHECK(s.simTime() > t1);
  REQUIRE(s.redo());
  CHECK(s.mode() == KinematicsMode::Inverse);
  const ScenarioRun before = s.run();
  REQUIRE(s.setForce(Vec2(1.0, 2.0)));
  s.advance(0.2);
  REQUIRE(s.undo());
  CHECK_FALSE(s.running());
  CHECK(s.run() == before);
  CHECK(s.lastMessage()->text.find("paused at t =") != std::string::npos);
}

TEST_CASE("session: undo to a moment after a lesson's crossing still knows the crossing — after a drag, a lesson switch, and redo") {
  Session s;
  REQUIRE(s.startLesson("cross-parallel"));
  REQUIRE(s.runUntil(1.0));
  const LessonCheck crossed = s.lessonCheck();
  REQUIRE(crossed.holds);  // the assembly mode changed, at t ≈ 0.4 s
  const ScenarioRun at1 = s.run();
  // a drag restarts the run (and detaches the check); undo returns to t = 1 s of the lesson
  REQUIRE(s.moveInputs(s.pose().q + Vec2(0.01, 0.0)));
  REQUIRE(s.runUntil(0.2));
  REQUIRE(s.undo());
  CHECK(s.run() == at1);
  CHECK(s.lessonAttached());
  CHECK(s.lessonCheck().holds);
  CHECK(s.lessonCheck().text == crossed.text);
  // another lesson, then undo: the same
  REQUIRE(s.startLesson("fig6-serial-force"));
  REQUIRE(s.runUntil(0.5));
  const std::string fig6 = s.lessonCheck().text;
  REQUIRE(s.undo());
  CHECK(s.document().lesson == "cross-parallel");
  CHECK(s.lessonCheck().text == crossed.text);
  // redo to Fig. 6 at 0.5 s and back again
  REQUIRE(s.redo());
  CHECK(s.document().lesson == "fig6-serial-force");
  CHECK(s.lessonCheck().text == fig6);
  REQUIRE(s.undo());
  CHECK(s.lessonCheck().text == crossed.text);
  // and it runs on from there as if never undone: the check of a run from scratch to 1.5 s
  REQUIRE(s.runUntil(1.5));
  Session straight;
  REQUIRE(straight.startLesson("cross-parallel"));
  REQUIRE(straight.runUntil(1.5));
  CHECK(s.run() == straight.run());
  CHECK(s.lessonCheck().text == straight.lessonCheck().text);
}

TEST_CASE("session: a refusal stays current, whatever the wall time, until the next accepted edit") {
  Session s;
  DynamicsParams bad = s.model().dynamics;
  bad.mass[1] = -1.0;
  REQUIRE_FALSE(s.setDynamics(bad));
  const Message* m = s.lastMessage();
  REQUIRE(m != nullptr);
  CHECK(m->severity == Severity::Error);
  CHECK(s.unsuperseded(*m));
  s.advance(60.0);  // a minute later (paused): still the news under the fields
  CHECK(s.unsuperseded(*s.lastMessage()));
  const long before = s.commits();
  DynamicsParams good = s.model().dynamics;
  good.mass[1] = 0.75;
  REQUIRE(s.setDynamics(good));
  CHECK(s.commits() == before + 1);
  REQUIRE(s.lastMessage() != nullptr);
  CHECK_FALSE(s.unsuperseded(*s.lastMessage()));  // the accepted edit superseded the refusal
  CHECK(s.model().dynamics.mass[1] == 0.75);
}

TEST_CASE("session: one drag gesture is one undo step") {
  Session s;
  const Document first = s.document();
  s.beginGesture();
  for (int i = 1; i <= 20; ++i) REQUIRE(s.moveInputs(Vec2(1.2 + 0.005 * i, 2.0)));
  s.endGesture();
  CHECK(s.undoCount() == 1);
  REQUIRE(s.undo());
  CHECK(s.document() == first);
}

TEST_CASE("session: the undo history is bounded in count") {
  Session s;
  for (int i = 0; i < static_cast<int>(kUndoMaxEntries) + 50; ++i)
    REQUIRE(s.setSpeed(i % 2 ? 2.0 : 3.0));
  CHECK(s.undoCount() == kUndoMaxEntries);
  CHECK(s.undoBytes() <= kUndoMaxBytes);
}

TEST_CASE("session property: random actions — save/load, continuation and undo/redo are exact") {
  const int total = actionCount();
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](int n) { return static_cast<int>(u(rng) * n) % n; };
  const std::vector<Lesson>& ls = lessons();
  const Document firstDocument = Session().document();
  int done = 0, edits = 0, refused = 0, continued = 0, undoWalks = 0;
  const auto t0 = std::chrono::steady_clock::now();
  Session s;
  while (done < total) {
    // A fresh session per segment, handed the current state by a load (one edit), so that
    // "undo everything" fits the bounded history.
    Session seg;
    if (done > 0) REQUIRE(seg.load(parseScenario(serialiseScenario(s.save(LabSettings{}))).scenario, "load"));
    for (int k = 0; k < kSegmentActions && done < total; ++k, ++done) {
      const std::size_t undoBefore = seg.undoCount();
      bool ok = true;
      switch (pick(20)) {
        case 0: {
          Design d = seg.design();
          double* l[5] = {&d.l1, &d.l2, &d.l3, &d.l4, &d.l5};
          *l[pick(5)] *= 0.8 + 0.4 * u(rng);
          ok = seg.setDesign(d);
          break;
        }
        case 1: ok = seg.setMode(pick(2) ? KinematicsMode::Forward : KinematicsMode::Inverse); break;
        case 2: {
          seg.beginGesture();
          for (int i = 0; i < 3; ++i) ok = seg.moveInputs(seg.pose().q + Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.3) && ok;
          seg.endGesture();
          break;
        }
        case 3: ok = seg.moveOutput(seg.pose().p + Vec2(u(rng) - 0.5, u(rng) - 0.5) * 0.1); break;
        case 4: ok = seg.selectAssembly(pick(2) ? Sign::Plus : Sign::Minus); break;
        case 5: ok = seg.selectWorking(pick(2) ? Sign::Plus : Sign::Minus, pick(2) ? Sign::Plus : Sign::Minus); break;
        case 6: {
          DynamicsParams p = seg.model().dynamics;
          p.mass[static_cast<std::size_t>(pick(4))] = 0.2 + u(rng);
          p.friction.B1 = pick(3) == 0 ? -1.0 : 0.002 * u(rng);  // sometimes invalid
          ok = seg.setDynamics(p);
          break;
        }
        case 7: {
          ControlParams c = seg.model().control;
          c.type = pick(4) == 0 ? ControlType::ComputedTorque : ControlType::Pid;
          c.P[static_cast<std::size_t>(pick(2))] = pick(5) == 0 ? 1e9 : 20 * u(rng);
          ok = seg.setControl(c);
          break;
        }
        case 8: ok = seg.setSetpoint(seg.pose().q + Vec2(u(rng) - 0.5, u(rng) - 0.5)); break;
        case 9: ok = seg.setForce(Vec2(10 * u(rng) - 5, pick(6) == 0 ? 1e9 : 10 * u(rng) - 5)); break;
        case 10: ok = seg.setSpeed(pick(6) == 0 ? 100.0 : 0.1 + 5 * u(rng)); break;
        case 11: seg.start(); seg.advance(0.05 * u(rng)); break;
        case 12: seg.pause(); break;
        case 13: seg.reset(); break;
        case 14: ok = seg.runUntil(seg.simTime() + 0.001 * pick(200)); break;
        case 15: ok = seg.startLesson(ls[static_cast<std::size_t>(pick(static_cast<int>(ls.size())))].id); break;
        case 16: ok = pick(2) ? seg.closeLesson() : seg.restartLesson(); break;
        case 17: ok = seg.undo(); break;
        case 18: ok = seg.redo(); break;
        case 19: seg = reloaded(seg); break;
      }
      refused += !ok;
      edits += seg.undoCount() > undoBefore;
      // Invariants after every action: a closed loop, a consistent run, save → load equal.
      INFO("action " << done);
      REQUIRE(checkState(seg.model(), seg.simState()).ok);
      REQUIRE(seg.simOutputs().constraintError <= kResidualTol);
      const Session back = reloaded(seg);
      requireSameSession(seg, back);
      if (done % kContinueEvery == 0) {
        Session a = seg, b = back;
        const double until = seg.simTime() + kContinueSteps * seg.model().dt;
        const bool ra = a.runUntil(until), rb = b.runUntil(until);
        CHECK(ra == rb);
        CHECK(a.run() == b.run());
        ++continued;
      }
    }
    // Undo of everything returns the first document; redo of everything the last.
    const Document last = seg.document();
    const ScenarioRun lastRun = seg.run();
    seg.pause();
    const std::size_t n = seg.undoCount();
    REQUIRE(n < kUndoMaxEntries);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(seg.undo());
    CHECK(seg.document() == firstDocument);
    // The run is the one before the oldest edit of the experiment (settings leave it going).
    CHECK(checkState(seg.model(), seg.simState()).ok);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(seg.redo());
    CHECK(seg.document() == last);
    CHECK(checkState(seg.model(), seg.simState()).ok);
    if (!seg.running()) CHECK(seg.run() == lastRun);  // redo of the newest edit restores its run
    ++undoWalks;
    s = seg;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("session property: " << done << " actions (" << edits << " undo steps, " << refused << " refused), "
       << continued << " continuations of " << kContinueSteps << " steps, " << undoWalks
       << " undo/redo walks, " << seconds << " s");
  CHECK(done == total);
  CHECK(edits > total / 4);   // the walk really edits
  CHECK(refused > total / 50); // and really tries bad input
}

// ---- the 3-RRR in the session (issue 15) ----------------------------------------------------

namespace {
constexpr double kRrrClosureTol = 1e-10;  // m, closure of every pose the session shows
}  // namespace

TEST_CASE("session 3-RRR: switch, drags, L and wrench; save → load and links give the same document; undo returns each step bit for bit") {
  Session s;
  const Document fiveBar = s.document();
  REQUIRE(s.setRobot(Robot::Rrr));
  CHECK(s.robot() == Robot::Rrr);
  CHECK(rrr::closureError(s.rrrDesign(), s.rrrPose()) < kRrrClosureTol);
  CHECK(s.rrrForward().count >= 1);
  CHECK(s.rrrInverse().count == 8);
  CHECK_FALSE(s.rrrWorkspaceSlice().curves.empty());
  CHECK_FALSE(s.rrrJointSlice().curves.empty());
  CHECK(s.rrrL() == rrr::platformCircumradius(s.rrrDesign()));
  // Start runs the 3-RRR (issue 16; its run: test_session_rrr.cpp); Reset brings it back
  s.start();
  CHECK(s.running());
  REQUIRE(s.runUntil(0.1));
  CHECK(s.rrrSimState().step == 100);
  s.reset();
  CHECK(s.rrrSimState().step == 0);

  std::vector<Document> docs{s.document()};
  REQUIRE(s.rrrTranslate(Vec2(0.02, -0.01)));
  CHECK((s.rrrPose().x.head<2>() - Vec2(0.02, -0.01)).norm() < 1e-12);
  docs.push_back(s.document());
  REQUIRE(s.rrrRotate(0.2));
  CHECK(std::fabs(s.rrrPose().x.z() - 0.2) < 1e-12);
  docs.push_back(s.document());
  const double theta1 = s.rrrPose().q.x();
  REQUIRE(s.rrrTurnInput(1, theta1 + 0.05));
  CHECK(std::fabs(s.rrrPose().q.x() - (theta1 + 0.05)) < 1e-12);
  CHECK(s.rrrSetup().initial == RrrScenario::Initial::Theta);
  docs.push_back(s.document());
  const rrr::Vec3 sigmaAtDefault = s.rrrKinetostatics().sigma;
  const double detA = s.rrrKinetostatics().m.detA;
  REQUIRE(s.setCharacteristicLength(0.2));
  CHECK(s.rrrL() == 0.2);
  CHECK(s.rrrKinetostatics().m.detA == detA);           // det A does not depend on L
  CHECK((s.rrrKinetostatics().sigma - sigmaAtDefault).norm() > 1e-6);  // σ(J_h) does
  docs.push_back(s.document());
  REQUIRE(s.setRrrWrench(rrr::Vec3(1.0, -2.0, 0.1)));
  CHECK(s.rrrStatics().s.tau.allFinite());
  docs.push_back(s.document());
  const rrr::Working w = s.rrrWorking();
  REQUIRE(s.selectRrrWorking({w[0] == Sign::Plus ? Sign::Minus : Sign::Plus, w[1], w[2]}));
  docs.push_back(s.document());

  // save → load, and the link, reproduce the document exactly
  {
    const Session back = reloaded(s);
    requireSameSession(s, back);
    CHECK(back.rrrPose().x == s.rrrPose().x);
    CHECK(back.rrrPose().q == s.rrrPose().q);
    const PermalinkDecode link = decodePermalink(encodePermalink(s.save(LabSettings{})));
    REQUIRE(link.ok);
    Session opened;
    REQUIRE(opened.load(link.scenario, "open link"));
    requireSameSession(s, opened);
  }
  // an impossible design is refused with the reason; the last valid one stays
  rrr::Design bad = s.rrrDesign();
  bad.l1 = {0.01, 0.01, 0.01};
  bad.l2 = {0.01, 0.01, 0.01};
  CHECK_FALSE(s.setRrrDesign(bad));
  CHECK(s.lastMessage()->text.rfind("design not applied: ", 0) == 0);
  CHECK(s.document() == docs.back());
  // a drag far out of reach stops at the edge, says so, and the robot is whole
  REQUIRE(s.rrrTranslate(Vec2(1.0, 0.0)));
  CHECK(s.lastMessage()->text.rfind("drag stopped at the edge", 0) == 0);
  CHECK(rrr::closureError(s.rrrDesign(), s.rrrPose()) < kRrrClosureTol);
  docs.push_back(s.document());
  // a design change keeps the pose's branch where it can
  rrr::Design longer = s.rrrDesign();
  longer.l2 = {0.125, 0.12, 0.12};
  REQUIRE(s.setRrrDesign(longer));
  CHECK(rrr::closureError(s.rrrDesign(), s.rrrPose()) < kRrrClosureTol);
  docs.push_back(s.document());
  // Reset keeps the 3-RRR where the document has it
  s.reset();
  CHECK(s.document() == docs.back());
  // undo walks back through every document, to the five-bar's; redo forward again
  for (std::size_t i = docs.size() - 1; i-- > 0;) {
    REQUIRE(s.undo());
    CHECK(s.document() == docs[i]);
  }
  REQUIRE(s.undo());
  CHECK(s.document() == fiveBar);
  CHECK(s.robot() == Robot::FiveBar);
  for (std::size_t i = 0; i < docs.size(); ++i) {
    REQUIRE(s.redo());
    CHECK(s.document() == docs[i]);
  }
  // nothing the session shows is NaN
  CHECK(s.rrrKinetostatics().sigma.allFinite());
  CHECK(s.rrrPose().x.allFinite());
}

TEST_CASE("session 3-RRR: loading a 3-RRR file and then a five-bar file switches robot; a running 3-RRR file runs") {
  Session s;
  const ScenarioParse p = parseScenario(R"({"robot": "3-RRR", "initial": {"pose": [0.01, 0.02, 0.1], "working": ["+", "-", "+"]}, "lab": {"running": true}})");
  REQUIRE(p.ok);
  REQUIRE(s.load(p.scenario, "load"));
  CHECK(s.robot() == Robot::Rrr);
  CHECK(s.running());
  CHECK((s.rrrPose().x - rrr::Vec3(0.01, 0.02, 0.1)).norm() == 0.0);
  s.advance(0.5);
  CHECK(s.simTime() > 0.2);  // one frame counts at most kMaxFrameSeconds = 0.25 s
  CHECK(s.simTime() <= kMaxFrameSeconds);
  const ScenarioParse f = parseScenario(R"({"version": 1, "design": {"l1": 0.2}})");
  REQUIRE(f.ok);
  REQUIRE(s.load(f.scenario, "load"));
  CHECK(s.robot() == Robot::FiveBar);
  CHECK(s.design().l1 == 0.2);
}
