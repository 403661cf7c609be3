// The lesson catalogue (src/io/lessons.hpp): every lesson is a valid scenario that round-trips,
// its setpoints are exactly singular where the paper says so, and its live check holds
// numerically where the paper says it does — at t = 0 for the kinematic lessons, at the end of
// the run (fed every output sample, as the UI would every frame) for the others.
#include "io/lessons.hpp"

#include "fivebar/kinetostatics.hpp"
#include "fivebar/statics.hpp"
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"
#include "io/simulate_command.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <set>
#include <string>
#include <vector>

using namespace fivebar;

namespace {

constexpr double kExactSingularDet = 1e-15;  // |det| at a setpoint computed by the core
constexpr double kPhiPaper = 2.2967;         // rad, eq. (12) as printed
constexpr double kPhiPrintTol = 5e-5;        // rad, the paper's 4 decimals
constexpr double kSlopePaper = 1.2126;       // eq. (16) as printed
constexpr double kSlopePrintTol = 1e-3;
constexpr double kInterceptPaper = 1.97;     // N·m
constexpr double kInterceptPrintTol = 5e-3;

struct RunResult {
  LessonCheck first, last;
  std::vector<std::pair<double, LessonCheck>> checks;  // (t, check) every output sample
  State end;
  Model model;
};

RunResult runLesson(const Lesson& l) {
  RunResult r;
  LessonWatch w(l);
  bool any = false;
  const Check c = runScenario(l.scenario, [&](const Model& m, const State& s) {
    const LessonCheck k = w.update(m, s);
    if (!any) r.first = k;
    any = true;
    r.last = k;
    r.checks.emplace_back(s.t, k);
    r.end = s;
    r.model = m;
  });
  INFO(l.id << ": " << c.message);
  REQUIRE(c.ok);
  REQUIRE(any);
  return r;
}

bool endsWithTick(const std::string& s) {
  const std::string tick = " ✓";
  return s.size() >= tick.size() && s.compare(s.size() - tick.size(), tick.size(), tick) == 0;
}

void checkText(const LessonCheck& k) {
  INFO(k.text);
  CHECK(!k.text.empty());
  CHECK(k.text.find("nan") == std::string::npos);
  CHECK(k.text.find("inf") == std::string::npos);
  CHECK(endsWithTick(k.text) == k.holds);
}

}  // namespace

TEST_CASE("lessons: ids unique, texts present, every scenario valid and round-tripping exactly") {
  const std::vector<Lesson>& all = lessons();
  REQUIRE(all.size() == 8);
  std::set<std::string> ids;
  for (const Lesson& l : all) {
    INFO(l.id);
    CHECK(ids.insert(l.id).second);
    CHECK(l.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos);
    CHECK(l.title.size() > 10);
    CHECK(l.text.size() > 100);
    CHECK(!l.watch.empty());
    CHECK(findLesson(l.id) == &l);
    const ScenarioParse p = parseScenario(serialiseScenario(l.scenario));
    INFO(p.message);
    REQUIRE(p.ok);
    CHECK(p.scenario == l.scenario);
    const nlohmann::json lab = nlohmann::json::parse(l.scenario.lab);
    CHECK((lab["mode"] == "forward" || lab["mode"] == "inverse"));
    CHECK(lab["running"].get<bool>() == !l.kinematic);
    const std::string tab = lab["tab"];
    CHECK((tab == "Kinematics" || tab == "Design" || tab == "Dynamics" || tab == "Control" || tab == "Jacobian"));
  }
  CHECK(findLesson("no-such-lesson") == nullptr);
  CHECK(lessonIds().find("fig6-serial-force") != std::string::npos);
}

TEST_CASE("lessons: singular setpoints and forces come out of the core exactly") {
  const Design d;
  const Lesson* fig3 = findLesson("fig3-parallel-inverse");
  const Lesson* fig4 = findLesson("fig4-serial-forward");
  const Lesson* fig6 = findLesson("fig6-serial-force");
  const Lesson* fig7 = findLesson("fig7-parallel-force");
  const Lesson* fig8 = findLesson("fig8-parallel-unbalanced");
  REQUIRE((fig3 && fig4 && fig6 && fig7 && fig8));
  // the same points as the dynamics engineer's scenario files (found there by bisection)
  CHECK(fig6->scenario.events[0].setpoint.y() == Approx(3.2636421918936573).margin(1e-14));
  CHECK(fig7->scenario.events[0].setpoint.y() == Approx(3.688379128033911).margin(1e-14));
  CHECK(fig3->scenario.initial.theta == fig7->scenario.events[0].setpoint);
  CHECK(fig4->scenario.initial.theta == fig6->scenario.events[0].setpoint);
  const ForwardSolutions p = solveForward(d, fig7->scenario.events[0].setpoint);
  REQUIRE(p.count == 1);
  CHECK(std::fabs(computeVelocityMatrices(d, p.pose[0]).detA) < kExactSingularDet);
  const ForwardSolutions s = solveForward(d, fig6->scenario.events[0].setpoint);
  REQUIRE(s.count >= 1);
  CHECK(std::fabs(computeVelocityMatrices(d, s.pose[0]).detB) < kExactSingularDet);
  // forces: Fig. 6 −10(cos 0.4, sin 0.4); Fig. 7 10 N at φ; Fig. 8 fx = −3.6381, same fy
  CHECK(fig6->scenario.events[1].force.x() == Approx(-10.0 * std::cos(0.4)).epsilon(1e-15));
  CHECK(fig6->scenario.events[1].force.y() == Approx(-10.0 * std::sin(0.4)).epsilon(1e-15));
  const Vec2 f7 = fig7->scenario.events[1].force;
  const double phi = std::atan2(f7.y(), f7.x());
  CHECK(phi == Approx(kPhiPaper).margin(kPhiPrintTol));
  CHECK(f7.norm() == Approx(10.0).epsilon(1e-15));
  CHECK(fig8->scenario.events[1].force.x() == -3.6381);
  CHECK(fig8->scenario.events[1].force.y() == f7.y());
  // the torque line of eq. (16) at that setpoint, vs the paper's printed one
  Kinetostatics k;
  computeKinetostatics(d, p.pose[0], k);
  StaticsResult st;
  solveStatics(k, f7, st);
  REQUIRE(st.result == StaticsCase::Line);
  REQUIRE(st.hasSlope);
  CHECK(st.slope == Approx(kSlopePaper).margin(kSlopePrintTol));
  CHECK(st.intercept == Approx(kInterceptPaper).margin(kInterceptPrintTol));
}

TEST_CASE("lessons: the kinematic checks hold at t = 0 and fail away from their configuration") {
  for (const char* id : {"fig2a-regular", "fig3-parallel-inverse", "fig4-serial-forward"}) {
    const Lesson* l = findLesson(id);
    REQUIRE(l);
    REQUIRE(l->kinematic);
    Model m = l->scenario.model;
    State s;
    REQUIRE(initStateFromAngles(m, l->scenario.initial.theta, l->scenario.initial.assembly,
                                l->scenario.initial.omega, s).ok);
    LessonWatch w(*l);
    const LessonCheck c = w.update(m, s);
    INFO(id << ": " << c.text);
    checkText(c);
    CHECK(c.holds);
    // the same lesson judging a pose the student dragged elsewhere (the regular one is
    // judged at the parallel singularity, the singular ones at the regular pose)
    const Vec2 other = std::string(id) == "fig2a-regular" ? findLesson("fig3-parallel-inverse")->scenario.initial.theta
                                                          : Vec2(1.2, 2.0);
    const ForwardSolutions fk = solveForward(m.design, other);
    REQUIRE(fk.count >= 1);
    const LessonCheck away = w.update(m, s, &fk.pose[0]);
    INFO(away.text);
    checkText(away);
    CHECK_FALSE(away.holds);
  }
}

TEST_CASE("lesson fig6-serial-force: tau -> 0 after the force") {
  const Lesson& l = *findLesson("fig6-serial-force");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.first);
  checkText(r.last);
  CHECK_FALSE(r.first.holds);
  CHECK(r.last.holds);
  CHECK(r.end.tau.norm() < kLessonZeroTorque);
  CHECK(r.end.force.norm() == Approx(10.0));
  // false just after the force arrives (the disturbance), true at the end
  bool falseAfterForce = false;
  for (const auto& [t, k] : r.checks)
    if (t > l.forceTime && t < l.forceTime + 1.0) falseAfterForce = falseAfterForce || !k.holds;
  CHECK(falseAfterForce);
  WARN("fig6 end: " << r.last.text);
}

TEST_CASE("lesson fig7-parallel-force: tau settles on the torque line") {
  const Lesson& l = *findLesson("fig7-parallel-force");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.last);
  CHECK(r.last.holds);
  // independent distance to the line
  const ForwardSolutions fk = solveForward(r.model.design, r.end.setpoint);
  REQUIRE(fk.count == 1);
  Kinetostatics k;
  computeKinetostatics(r.model.design, fk.pose[0], k);
  StaticsResult st;
  solveStatics(k, r.end.force, st);
  REQUIRE(st.result == StaticsCase::Line);
  const Vec2 d = r.end.tau - st.tau;
  CHECK((d - d.dot(st.lineDir) * st.lineDir).norm() < kLessonTorqueLineTol);
  CHECK(r.end.tau.norm() > 0.5);  // unlike Fig. 6 it does take torque
  WARN("fig7 end: " << r.last.text);
}

TEST_CASE("lesson fig8-parallel-unbalanced: |tau| keeps growing") {
  const Lesson& l = *findLesson("fig8-parallel-unbalanced");
  const RunResult r = runLesson(l);
  INFO(r.last.text);
  checkText(r.last);
  CHECK(r.last.holds);
  // |τ| grows between two times, independently of the watch
  double at300 = 0.0, at400 = 0.0;
  {
    const Check c = runScenario(l.scenario, [&](const Model&, const State& s) {
      if (std::fabs(s.t - 300.0) < 1e-9) at300 = s.tau.norm();
      if (std::fabs(s.t - 400.0) < 1e-9) at400 = s.tau.norm();
    });
    REQUIRE(c.ok);
  }
  CHECK(at400 > at300);
  CHECK(r.end.tau.norm() > at400);
  CHECK((r.end.setpoint - Vec2(r.end.q[kTheta1], r.end.q[kTheta2])).norm() > kLessonNeverReachedTol);
  WARN("fig8 end: " << r.last.text);
}

TEST_CASE("lessons cross-parallel and cross-serial: the branch changes exactly once") {
  for (const char* id : {"cross-parallel", "cross-serial"}) {
    const Lesson& l = *findLesson(id);
    const RunResult r = runLesson(l);
    INFO(id << ": " << r.last.text);
    checkText(r.first);
    checkText(r.last);
    CHECK_FALSE(r.first.holds);
    CHECK(r.last.holds);
    CHECK(r.last.text.find("crossings") == std::string::npos);  // exactly one
    const Outputs o = observe(r.model, r.end);
    const Outputs o0 = observe(r.model, [&] {
      State s;
      REQUIRE(initStateFromAngles(r.model, l.scenario.initial.theta, l.scenario.initial.assembly,
                                  l.scenario.initial.omega, s).ok);
      return s;
    }());
    if (std::string(id) == "cross-parallel") {
      CHECK(o.branch.assembly != o0.branch.assembly);
    } else {
      CHECK((o.branch.working1 != o0.branch.working1 || o.branch.working2 != o0.branch.working2));
      CHECK(o.branch.assembly == o0.branch.assembly);
    }
    WARN(id << " end: " << r.last.text);
  }
}

TEST_CASE("lesson watch restarts when time goes back (reload) and never prints nan") {
  const Lesson& l = *findLesson("cross-parallel");
  LessonWatch w(l);
  Model m = l.scenario.model;
  State s;
  REQUIRE(initStateFromAngles(m, l.scenario.initial.theta, Sign::Plus, l.scenario.initial.omega, s).ok);
  const State start = s;
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(step(m, s).ok);
    w.update(m, s);
  }
  CHECK(w.update(m, s).holds);
  CHECK_FALSE(w.update(m, start).holds);  // rewound: history restarted
  State bad = start;
  bad.tau = Vec2(std::nan(""), 0.0);
  const Lesson& fig6 = *findLesson("fig6-serial-force");
  LessonWatch w6(fig6);
  const LessonCheck c = w6.update(m, bad);
  checkText(c);
  CHECK_FALSE(c.holds);
  CHECK(formatLessonNumber(std::nan("")) == "not finite");
  CHECK(formatLessonNumber(3.2e-5, 2) == "3.2·10⁻⁵");
  CHECK(formatLessonNumber(-1.5e7, 2) == "-1.5·10⁷");
  CHECK(formatLessonNumber(1.2133) == "1.213");
  CHECK(formatLessonNumber(0.0) == "0");
}

TEST_CASE("simulate --lesson: the CSV of a lesson and its check on standard error") {
  std::ostringstream out, err;
  CHECK(runSimulateCommand({"simulate", "--lesson", "cross-serial", "--csv", "-"}, out, err) == 0);
  const std::string csv = out.str();
  CHECK(csv.rfind(std::string(kCsvHeader) + "\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5002);  // 5 s every 1 ms, + header
  INFO(err.str());
  CHECK(err.str().find("lesson cross-serial: holds: working modes changed") != std::string::npos);
  std::ostringstream out2, err2;
  CHECK(runSimulateCommand({"simulate", "--lesson", "nope"}, out2, err2) == 2);
  CHECK(err2.str().find("fig6-serial-force") != std::string::npos);  // lists the ids
  CHECK(runSimulateCommand({"simulate", "--lesson", "cross-serial", "--scenario", "x.json"}, out2, err2) == 2);
}
