// The 3-RRR lessons (src/io/rrr_lessons.hpp): every lesson is a valid 3-RRR scenario that
// round-trips, its singular poses are exact where the lesson says so, and its live check turns
// true on the lesson's own run (fed every output sample, as `simulate --lesson` does) with
// the numbers measured here as bounds — and turns out false for a perturbed case (a force off
// the leg's line, a wrench beside O, the held wrench in the unbalanced lesson, a singular pose
// or an L that makes the pose look singular in the units lesson), so each test can fail.
#include "io/rrr_lessons.hpp"

#include "fivebar/rrr/kinetostatics.hpp"
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/simulate_command.hpp"
#include "io/timeline.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace fivebar;
using rrr::Vec3;

namespace {

// Measured on the lessons' own runs (g++ 12 -O2, default integrator), with margin.
constexpr double kMeasuredZeroTau = 1e-12;        // N·m, (a) |τ| at the end (measured 6.4e-14)
constexpr double kMeasuredZeroErr = 1e-12;        // rad, (a) |θ − θd| at the end (7.4e-15)
constexpr double kMeasuredSetDistance = 2e-5;     // N·m, (b) distance to the torque set (6.1e-6)
constexpr double kMeasuredBalance = 5e-5;         // (b) |Aᵀ B⁻ᵀ τ − w| / |w| at the end (1.2e-5)
constexpr double kMeasuredHeldTau = 0.2;          // N·m, (b) |τ| at the end (0.211): torque is taken
constexpr double kMeasuredGrowth = 1.05;          // (c) |τ| ratio per 10 s window from 30 s (≥ 1.07)
constexpr double kMeasuredUnitsShort = 0.09;      // (d) σmin/σmax at 5 mm (0.081)
constexpr double kMeasuredUnitsInUse = 0.8;       // (d) … at the circumradius (0.806)
constexpr double kMeasuredUnitsLong = 0.07;       // (d) … at 1 m (0.062)
constexpr double kPerturbAngle = 0.1;             // rad: (a)'s force turned about C1
constexpr double kPerturbedTau = 0.5;             // N·m: (a) perturbed |τ| at the end (1.1)
constexpr double kSingularProximity = 1e-12;      // σmin/σmax at the lessons' singular poses
constexpr double kStretchTol = 1e-15;             // relative, |C1 − A1| = l1 + l2

struct RunResult {
  LessonCheck first, last;
  std::vector<std::pair<double, LessonCheck>> checks;  // (t, check) every output sample
  std::vector<std::pair<double, double>> tau;          // (t, |τ|) every output sample
  rrr::State end;
  rrr::Model model;
  RrrLessonWatch watch;  // as it ended
};

RunResult runLesson(const Lesson& l) {
  RunResult r;
  RrrLessonWatch w(l);
  bool any = false;
  const Check c = runRrrScenario(l.scenario.rrr, [&](const rrr::Model& m, const rrr::State& s) {
    const LessonCheck k = w.update(m, s);
    if (!any) r.first = k;
    any = true;
    r.last = k;
    r.checks.emplace_back(s.t, k);
    r.tau.emplace_back(s.t, s.tau.norm());
    r.end = s;
    r.model = m;
  });
  r.watch = w;
  INFO(l.id << ": " << c.message);
  REQUIRE(c.ok);
  REQUIRE(any);
  return r;
}

void checkText(const LessonCheck& k) {
  INFO(k.text);
  const std::string tick = " ✓";
  CHECK(!k.text.empty());
  CHECK(k.text.find("nan") == std::string::npos);
  CHECK(k.text.find("inf") == std::string::npos);
  const bool ticked = k.text.size() >= tick.size() && k.text.compare(k.text.size() - tick.size(), tick.size(), tick) == 0;
  CHECK(ticked == k.holds);
}

const Lesson& lesson(const char* id) {
  const Lesson* l = findRrrLesson(id);
  REQUIRE(l);
  return *l;
}

// A copy of a lesson with its force event replaced.
Lesson withForce(const Lesson& l, const Vec3& w) {
  Lesson c = l;
  for (RrrEvent& e : c.scenario.rrr.events)
    if (e.hasForce) e.force = w;
  return c;
}

Vec3 forceOf(const Lesson& l) {
  for (const RrrEvent& e : l.scenario.rrr.events)
    if (e.hasForce) return e.force;
  FAIL("no force event in " << l.id);
  return Vec3::Zero();
}

rrr::Statics staticsAtStart(const Lesson& l, const Vec3& w) {
  rrr::Kinetostatics k;
  rrr::computeKinetostatics(l.scenario.rrr.design, l.scenario.rrr.start, characteristicLength(l.scenario.rrr), k);
  rrr::Statics st;
  rrr::solveStatics(k, w, st);
  return st;
}

}  // namespace

TEST_CASE("3-RRR lessons: ids stable and unique with texts and every scenario a valid round-tripping 3-RRR file") {
  const std::vector<Lesson>& all = rrrLessons();
  REQUIRE(all.size() == 4);
  const char* ids[] = {"rrr-a-serial-force", "rrr-b-parallel-held", "rrr-c-parallel-unbalanced", "rrr-d-units"};
  std::set<std::string> seen;
  for (const Lesson& l : lessons()) seen.insert(l.id);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Lesson& l = all[i];
    INFO(l.id);
    CHECK(l.id == ids[i]);
    CHECK(seen.insert(l.id).second);  // no clash with the five-bar's ids
    CHECK(l.title.size() > 10);
    CHECK(l.text.size() > 100);
    CHECK(!l.watch.empty());
    CHECK(findRrrLesson(l.id) == &l);
    CHECK(findAnyLesson(l.id) == &l);
    CHECK(findLesson(l.id) == nullptr);  // the five-bar's catalogue is unchanged
    CHECK(l.scenario.robot == Robot::Rrr);
    const ScenarioParse p = parseScenario(serialiseScenario(l.scenario));
    INFO(p.message);
    REQUIRE(p.ok);
    CHECK(p.scenario == l.scenario);
    CHECK(p.scenario.rrr.start.x == l.scenario.rrr.start.x);  // the parsed start is the lesson's pose
    const nlohmann::json lab = nlohmann::json::parse(l.scenario.lab);
    CHECK(lab["mode"] == "forward");
    CHECK(lab["running"].get<bool>() == !l.kinematic);
    const std::string tab = lab["tab"];
    CHECK((tab == "Control" || tab == "Jacobian"));
    // every lesson starts at its setpoint, so the runs stay short
    REQUIRE(!l.scenario.rrr.events.empty());
    CHECK(l.scenario.rrr.events[0].t == 0.0);
    CHECK(l.scenario.rrr.events[0].setpoint == l.scenario.rrr.start.q);
  }
  CHECK(allLessons().size() == lessons().size() + 4);
  CHECK(allLessonIds().find("rrr-d-units") != std::string::npos);
  CHECK(allLessonIds().find("fig6-serial-force") != std::string::npos);
  CHECK(findAnyLesson("fig6-serial-force") == findLesson("fig6-serial-force"));
  CHECK(findAnyLesson("no-such-lesson") == nullptr);
}

TEST_CASE("3-RRR lessons: the singular poses and the forces come out of the core exactly") {
  const Lesson& a = lesson("rrr-a-serial-force");
  const Lesson& b = lesson("rrr-b-parallel-held");
  const Lesson& c = lesson("rrr-c-parallel-unbalanced");
  const rrr::Design& d = a.scenario.rrr.design;
  // (a) leg 1 stretched: |C1 − A1| = l1 + l2, serial proximity 0, IK labels leg 1 Zero
  const rrr::Pose& sa = a.scenario.rrr.start;
  CHECK(std::fabs((sa.c[0] - d.base[0]).norm() - (d.l1[0] + d.l2[0])) <= kStretchTol * (d.l1[0] + d.l2[0]));
  CHECK(rrr::workingOf(d, sa)[0] == Sign::Zero);
  rrr::Kinetostatics ka;
  rrr::computeKinetostatics(d, sa, characteristicLength(a.scenario.rrr), ka);
  CHECK(ka.h.serialProximity < kSingularProximity);
  CHECK(ka.h.parallelProximity > kLessonRegularProximity);  // and only serial
  // its force: 10 N along C1 → A1, through C1 (zero moment about C1)
  const Vec3 wa = forceOf(a);
  CHECK(wa.head<2>().norm() == Approx(10.0).epsilon(1e-15));
  CHECK(cross(wa.head<2>(), d.base[0] - sa.c[0]) == Approx(0.0).margin(1e-14));
  CHECK(wa.z() - cross(sa.c[0] - sa.x.head<2>(), wa.head<2>()) == Approx(0.0).margin(1e-15));
  // (b), (c) one parallel singular pose; (b)'s wrench resistible, (c)'s the same force 2 cm off O
  CHECK(b.scenario.rrr.start.x == c.scenario.rrr.start.x);
  const rrr::Statics sb = staticsAtStart(b, forceOf(b)), sc = staticsAtStart(c, forceOf(c));
  rrr::Kinetostatics kb;
  rrr::computeKinetostatics(d, b.scenario.rrr.start, characteristicLength(b.scenario.rrr), kb);
  INFO("det A " << kb.m.detA << ", proximity " << kb.h.parallelProximity << ", O " << sb.centre.transpose());
  CHECK(kb.h.parallelProximity < kSingularProximity);
  REQUIRE(sb.parallel);
  REQUIRE(sb.concurrent);
  CHECK(sb.s.result == StaticsCase::Line);
  CHECK(sb.work < 1e-12);
  CHECK(sc.s.result == StaticsCase::NotResistible);
  CHECK(forceOf(c).head<2>() == forceOf(b).head<2>());
  CHECK(std::fabs(forceOf(c).z() - forceOf(b).z()) == Approx(forceOf(b).head<2>().norm() * kRrrLessonOffLine).epsilon(1e-12));
}

TEST_CASE("3-RRR lesson rrr-a-serial-force: tau -> 0 and theta at the setpoint - a force off the leg takes torque") {
  const Lesson& l = lesson("rrr-a-serial-force");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.first);
  checkText(r.last);
  CHECK_FALSE(r.first.holds);  // no force yet
  CHECK(r.last.holds);
  CHECK(r.end.tau.norm() < kMeasuredZeroTau);
  CHECK((r.end.q.head<3>() - r.end.setpoint).norm() < kMeasuredZeroErr);
  CHECK(r.end.wrench == forceOf(l));
  WARN("rrr-a end: " << r.last.text);
  // perturbed: the same force turned by 0.1 rad about C1 is no longer along the leg
  const Vec3 w = forceOf(l);
  const Vec2 F = rrr::rotation(kPerturbAngle) * Vec2(w.head<2>());
  const rrr::Pose& sp = l.scenario.rrr.start;
  const Lesson off = withForce(l, Vec3(F.x(), F.y(), cross(sp.c[0] - sp.x.head<2>(), F)));
  const RunResult p = runLesson(off);
  INFO("perturbed: " << p.last.text);
  checkText(p.last);
  CHECK_FALSE(p.last.holds);
  CHECK(p.end.tau.norm() > kPerturbedTau);
  WARN("rrr-a perturbed end: " << p.last.text);
}

TEST_CASE("3-RRR lesson rrr-b-parallel-held: tau settles on the torque set of eq. 16 generalised - a wrench beside O does not") {
  const Lesson& l = lesson("rrr-b-parallel-held");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.last);
  CHECK(r.last.holds);
  // false after the force while the robot is disturbed, true at the end
  bool falseAfterForce = false;
  double firstHolds = -1.0;
  for (const auto& [t, k] : r.checks) {
    if (t > l.forceTime && !k.holds) falseAfterForce = true;
    if (k.holds && firstHolds < 0.0) firstHolds = t;
  }
  CHECK(falseAfterForce);
  // independently: τ = Bᵀλ with Aᵀλ = w at the setpoint's pose, up to the null directions
  const rrr::Statics st = staticsAtStart(l, r.end.wrench);
  REQUIRE(st.s.result == StaticsCase::Line);
  REQUIRE(st.s.nullity == 1);
  const Vec3 dv = r.end.tau - st.s.tau;
  const double dist = (dv - st.s.basis.col(0).dot(dv) * st.s.basis.col(0)).norm();
  CHECK(dist < kMeasuredSetDistance);
  CHECK(r.end.tau.norm() > kMeasuredHeldTau);  // unlike (a) it does take torque
  // and without solveStatics: B is regular there, so λ = B⁻ᵀτ and the statics say Aᵀλ = w
  const rrr::VelocityMatrices vm = rrr::computeVelocityMatrices(l.scenario.rrr.design, l.scenario.rrr.start);
  const Vec3 lambda = vm.B.transpose().fullPivLu().solve(r.end.tau);
  const double balance = (vm.A.transpose() * lambda - r.end.wrench).norm() / r.end.wrench.norm();
  CHECK(balance < kMeasuredBalance);
  WARN("rrr-b: |Aᵀ B⁻ᵀ τ − w| / |w| = " << balance);
  WARN("rrr-b end: " << r.last.text << " (holds from t = " << firstHolds << " s)");
  // perturbed: (c)'s wrench in (b)'s lesson: no torque balances it, the check says so
  const Lesson across = withForce(l, forceOf(lesson("rrr-c-parallel-unbalanced")));
  const RunResult p = runLesson(across);
  INFO("perturbed: " << p.last.text);
  checkText(p.last);
  CHECK_FALSE(p.last.holds);
  WARN("rrr-b perturbed end: " << p.last.text);
}

TEST_CASE("3-RRR lesson rrr-c-parallel-unbalanced: |tau| keeps growing and theta_d is not reached - the held wrench settles") {
  const Lesson& l = lesson("rrr-c-parallel-unbalanced");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.last);
  CHECK(r.last.holds);
  // |τ| grows over each window, independently of the watch
  std::vector<double> at;  // |τ| at the end of each 10 s window from 30 s
  for (const auto& [t, tau] : r.tau) {
    const double k = t / kRrrLessonGrowthWindow;
    if (t >= 30.0 - 1e-9 && std::fabs(k - std::round(k)) < 1e-9) at.push_back(tau);
  }
  REQUIRE(at.size() == 4);  // 30, 40, 50, 60 s
  for (std::size_t i = 1; i < at.size(); ++i) CHECK(at[i] > kMeasuredGrowth * at[i - 1]);
  CHECK((r.end.setpoint - r.end.q.head<3>()).norm() > kLessonNeverReachedTol);
  WARN("rrr-c end: " << r.last.text);
  RrrLessonWatch w = r.watch;  // rewound to t = 0 and forward again: the history restarted
  rrr::State start;
  std::size_t next = 0;
  REQUIRE(rrrStartState(l.scenario.rrr, start, next).ok);
  CHECK_FALSE(w.update(r.model, start).holds);
  CHECK_FALSE(w.update(r.model, r.end).holds);
  // perturbed: (b)'s wrench in (c)'s lesson settles: not growing
  const Lesson held = withForce(l, forceOf(lesson("rrr-b-parallel-held")));
  const RunResult p = runLesson(held);
  INFO("perturbed: " << p.last.text);
  checkText(p.last);
  CHECK_FALSE(p.last.holds);
  WARN("rrr-c perturbed end: " << p.last.text);
}

TEST_CASE("3-RRR lesson rrr-d-units: the proximity depends on L while det A does not - a singular pose or a bad L fails") {
  const Lesson& l = lesson("rrr-d-units");
  REQUIRE(l.kinematic);
  const RrrScenario& sc = l.scenario.rrr;
  const rrr::Model m = rrrModel(sc);
  rrr::State s;
  std::size_t next = 0;
  REQUIRE(rrrStartState(sc, s, next).ok);
  RrrLessonWatch w(l);
  const LessonCheck c = w.update(m, s);
  INFO(c.text);
  checkText(c);
  CHECK(c.holds);
  WARN("rrr-d at t = 0: " << c.text);
  // the measured numbers, independently
  double prox[3], detA[3];
  const double Ls[3] = {kRrrUnitsShortL, characteristicLength(sc), kRrrUnitsLongL};
  for (int i = 0; i < 3; ++i) {
    rrr::Kinetostatics k;
    rrr::computeKinetostatics(sc.design, sc.start, Ls[i], k);
    prox[i] = k.h.parallelProximity;
    detA[i] = k.m.detA;
  }
  CHECK(prox[0] < kMeasuredUnitsShort);
  CHECK(prox[1] > kMeasuredUnitsInUse);
  CHECK(prox[2] < kMeasuredUnitsLong);
  CHECK(detA[0] == detA[1]);
  CHECK(detA[2] == detA[1]);
  CHECK(detA[1] != 0.0);
  // perturbed: the parallel singular pose of (b) looks singular at every L
  const rrr::Pose& singular = lesson("rrr-b-parallel-held").scenario.rrr.start;
  const LessonCheck atSingular = w.update(m, s, &singular);
  INFO(atSingular.text);
  checkText(atSingular);
  CHECK_FALSE(atSingular.holds);
  // perturbed: with L = 1 m in use the pose looks near-singular at the L in use
  const LessonCheck longL = w.update(m, s, nullptr, kRrrUnitsLongL);
  INFO(longL.text);
  checkText(longL);
  CHECK_FALSE(longL.holds);
}

TEST_CASE("3-RRR lesson watch: rewinding restarts it and a five-bar watch refuses it - never nan") {
  const Lesson& c = lesson("rrr-c-parallel-unbalanced");
  const rrr::Model m = rrrModel(c.scenario.rrr);
  rrr::State s;
  std::size_t next = 0;
  REQUIRE(rrrStartState(c.scenario.rrr, s, next).ok);
  // a state under the force at t = 60 s: a fresh watch has no history to judge growth by
  rrr::State later = s;
  later.t = 60.0;
  later.step = 60000;
  later.wrench = forceOf(c);
  RrrLessonWatch w(c);
  const LessonCheck fresh = w.update(m, later);
  checkText(fresh);
  CHECK_FALSE(fresh.holds);
  CHECK(fresh.text.find("growth is judged from t = 90") != std::string::npos);
  const LessonCheck rewound = w.update(m, s);  // t = 0 after t = 60: restarted
  checkText(rewound);
  CHECK_FALSE(rewound.holds);
  CHECK(rewound.text.rfind("no force yet", 0) == 0);
  rrr::State bad = s;
  bad.tau = Vec3(std::nan(""), 0.0, 0.0);
  const LessonCheck nan = w.update(m, bad);
  checkText(nan);
  CHECK_FALSE(nan.holds);
  // the two watches refuse each other's lessons
  LessonWatch five(c);
  const LessonCheck byFive = five.update(Model{}, State{});
  checkText(byFive);
  CHECK_FALSE(byFive.holds);
  RrrLessonWatch three(*findLesson("fig6-serial-force"));
  const LessonCheck byThree = three.update(m, s);
  checkText(byThree);
  CHECK_FALSE(byThree.holds);
}

TEST_CASE("simulate --lesson for a 3-RRR lesson: the 23-column CSV and its check on standard error") {
  std::ostringstream out, err;
  CHECK(runSimulateCommand({"simulate", "--lesson", "rrr-a-serial-force", "--csv", "-"}, out, err) == 0);
  const std::string csv = out.str();
  CHECK(csv.rfind(std::string(kRrrCsvHeader) + "\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1002);  // 10 s every 10 ms, + header
  const std::string firstRow = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n') - 1);
  CHECK(std::count(firstRow.begin(), firstRow.end(), ',') == 22);
  INFO(err.str());
  CHECK(err.str().rfind("lesson rrr-a-serial-force: holds: τ → 0", 0) == 0);
  std::ostringstream out2, err2;
  CHECK(runSimulateCommand({"simulate", "--lesson", "nope"}, out2, err2) == 2);
  CHECK(err2.str().find("rrr-b-parallel-held") != std::string::npos);  // lists every id
  CHECK(err2.str().find("fig6-serial-force") != std::string::npos);
  // --until / --save on a 3-RRR lesson: the saved session keeps the lesson attached and its
  // run at the stop; simulating it continues with the uninterrupted run's rows
  const std::string saved = "rrr_lesson_until_test.json";
  std::ostringstream out3, err3;
  CHECK(runSimulateCommand({"simulate", "--lesson", "rrr-a-serial-force", "--until", "4", "--save", saved}, out3,
                           err3) == 0);
  ScenarioParse back = loadScenarioFile(saved);
  REQUIRE(back.ok);
  REQUIRE(back.scenario.run);
  CHECK(back.scenario.run->rrr.state.t == Approx(4.0));
  CHECK(back.scenario.lab.find("rrr-a-serial-force") != std::string::npos);
  std::ostringstream out4, err4;
  CHECK(runSimulateCommand({"simulate", "--scenario", saved}, out4, err4) == 0);
  std::remove(saved.c_str());
  const std::string tail = out4.str().substr(out4.str().find('\n') + 1);
  REQUIRE(tail.size() > 100);
  CHECK(csv.size() >= tail.size());
  CHECK(csv.compare(csv.size() - tail.size(), tail.size(), tail) == 0);
}
