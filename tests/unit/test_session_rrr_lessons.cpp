// The 3-RRR's lessons in the lab session (issue 16, parts 3 and 5): starting one switches the
// lab to the 3-RRR (its file holds the robot), the session feeds its RrrLessonWatch from the
// session's own run, and the live check turns true where the lesson says — the same check as
// `simulate --lesson` gives; an edit of the setup detaches it (as for the five-bar), switching
// to the other robot detaches it, L (a setting) does not, and Close lesson removes its timeline.
#include "io/rrr_lessons.hpp"
#include "io/timeline.hpp"
#include "session/session.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace fivebar;

namespace {

// The check `simulate --lesson` gives: the watch fed every output sample of the lesson's run.
LessonCheck headlessCheck(const Lesson& l) {
  RrrLessonWatch w(l);
  LessonCheck last;
  const Check c = runRrrScenario(l.scenario.rrr, [&](const rrr::Model& m, const rrr::State& s) { last = w.update(m, s); });
  INFO(c.message);
  REQUIRE(c.ok);
  return last;
}

}  // namespace

TEST_CASE("session 3-RRR lessons: starting one switches the robot - the live check turns true on the session's run") {
  for (const char* id : {"rrr-a-serial-force", "rrr-b-parallel-held", "rrr-c-parallel-unbalanced"}) {
    INFO(id);
    const Lesson* l = findRrrLesson(id);
    REQUIRE(l);
    Session s;
    REQUIRE(s.robot() == Robot::FiveBar);
    REQUIRE(s.startLesson(id));
    CHECK(s.robot() == Robot::Rrr);
    REQUIRE(s.lesson() == l);
    CHECK(s.lessonAttached());
    CHECK_FALSE(s.lessonCheck().holds);  // t = 0: no force yet
    CHECK(s.lessonCheck().text.find("no force yet") == 0);
    REQUIRE(s.runUntil(l->scenario.rrr.duration));
    INFO(s.lessonCheck().text);
    CHECK(s.lessonCheck().holds);
    // the session's run is the headless one: the same check, word for word
    CHECK(s.lessonCheck().text == headlessCheck(*l).text);
    WARN(id << " at t = " << s.simTime() << " s: " << s.lessonCheck().text);
    // Reset: the check starts again
    s.reset();
    CHECK(s.simTime() == 0.0);
    CHECK_FALSE(s.lessonCheck().holds);
  }
}

TEST_CASE("session 3-RRR lesson rrr-d-units: true at once - L is a setting that changes the check without detaching it") {
  Session s;
  REQUIRE(s.startLesson("rrr-d-units"));
  REQUIRE(s.robot() == Robot::Rrr);
  INFO(s.lessonCheck().text);
  CHECK(s.lessonCheck().holds);
  WARN("rrr-d-units: " << s.lessonCheck().text);
  REQUIRE(s.setCharacteristicLength(kRrrUnitsShortL));  // at 5 mm the pose looks near-singular
  CHECK(s.lessonAttached());
  CHECK_FALSE(s.lessonCheck().holds);
  CHECK(s.lessonCheck().text.find("looks near-singular at the L in use") == 0);
  REQUIRE(s.resetCharacteristicLength());
  CHECK(s.lessonCheck().holds);
}

TEST_CASE("session 3-RRR lessons: an edit detaches the check - so does the other robot - undo and Close lesson") {
  Session s;
  REQUIRE(s.startLesson("rrr-a-serial-force"));
  REQUIRE(s.runUntil(3.0));  // after the force
  REQUIRE(s.setRrrWrench(rrr::Vec3(1.0, 0.0, 0.0)));
  CHECK_FALSE(s.lessonAttached());
  REQUIRE(s.undo());
  CHECK(s.lessonAttached());
  REQUIRE(s.setRobot(Robot::FiveBar));
  CHECK_FALSE(s.lessonAttached());  // a 3-RRR lesson checks the 3-RRR's run
  REQUIRE(s.undo());
  CHECK(s.robot() == Robot::Rrr);
  CHECK(s.lessonAttached());
  // a five-bar lesson switches back
  REQUIRE(s.startLesson("fig6-serial-force"));
  CHECK(s.robot() == Robot::FiveBar);
  CHECK(s.lesson() == findLesson("fig6-serial-force"));
  // Close lesson: the 3-RRR's timeline after t = 0 goes, its start stays
  REQUIRE(s.startLesson("rrr-b-parallel-held"));
  const std::size_t events = s.rrrSetup().events.size();
  REQUIRE(events == 2);  // the setpoint at 0, the force at 2 s
  REQUIRE(s.closeLesson());
  CHECK(s.lesson() == nullptr);
  REQUIRE(s.rrrSetup().events.size() == 1);
  CHECK(s.rrrSetup().events[0].hasSetpoint);
  REQUIRE(s.runUntil(3.0));
  CHECK(s.rrrSimState().wrench.norm() == 0.0);  // no force came
  // a saved lab names its 3-RRR lesson and opens with it
  REQUIRE(s.startLesson("rrr-c-parallel-unbalanced"));
  const Scenario saved = s.save(LabSettings{});
  Session back;
  REQUIRE(back.load(saved, "load"));
  REQUIRE(back.lesson() == findRrrLesson("rrr-c-parallel-unbalanced"));
  CHECK(back.lessonAttached());
}
