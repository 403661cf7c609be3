// fivebar-headless fuzz: the whole UI driven by random input for N frames, without GL
// (ImGui builds its draw lists; nothing is rasterised), with random window sizes and frame
// times. After every frame the lab must hold a finite, closed configuration (of the 3-RRR too,
// and a valid 3-RRR run state); every --check-every frames the exported state JSON must parse
// and hold only finite numbers. On the 3-RRR the fuzzer also starts, stops and resets its run
// and gives it random setpoints and wrenches (issue 16), some out of reach or out of range, as
// its Control tab will.
// Meant to run under ASan + UBSan (scripts/sanitize.sh builds it so).
#include "platform/headless_fuzz.hpp"

#include "fivebar/rrr/simulation.hpp"
#include "io/json_value.hpp"
#include "io/rrr_scenario.hpp"
#include "ui/app.hpp"
#include "ui/ui_fuzzer.hpp"

#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace fivebar::platform {

namespace {
constexpr double kClosureTol = 1e-9;  // m: the drawn robot never "breaks"

bool allFinite(const json::Value& j, std::string& where, const std::string& path) {
  if (j.type() == json::Value::Type::Float) {
    if (!std::isfinite(j.get<double>())) { where = path; return false; }
  } else if (j.is_null() && path != "$.lesson") {  // "lesson": null means no lesson, by contract
    where = path + " (null: a NaN or infinity was exported)";
    return false;
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (!allFinite(j[i], where, path + "[" + std::to_string(i) + "]")) return false;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!allFinite(it.value(), where, path + "." + it.key())) return false;
  }
  return true;
}

bool finitePose(const Pose& p) {
  return p.q.allFinite() && p.p.allFinite() && p.b1.allFinite() && p.b2.allFinite();
}

// The 3-RRR's run as a student drives it: Start/Pause (as the space key does), Reset, a
// setpoint near the current one (sometimes far, sometimes NaN), a wrench (sometimes too big).
template <class Uni>
void driveRrrRun(Session& lab, Uni& uni) {
  const double r = uni(0.0, 1.0);
  if (r < 0.010) lab.togglePause();
  else if (r < 0.012) lab.reset();
  else if (r < 0.017) {
    const double far = uni(0.0, 1.0) < 0.1 ? 5.0 : 0.2;
    rrr::Vec3 sp = lab.rrrSimState().setpoint + far * rrr::Vec3(uni(-1, 1), uni(-1, 1), uni(-1, 1));
    if (uni(0.0, 1.0) < 0.02) sp.x() = std::nan("");
    lab.setRrrSetpoint(sp);
  } else if (r < 0.020) {
    const double big = uni(0.0, 1.0) < 0.1 ? 5e3 : 0.5;
    lab.setRrrWrench(big * rrr::Vec3(uni(-1, 1), uni(-1, 1), 0.05 * uni(-1, 1)));
  }
}
}  // namespace

int runUiFuzz(const FuzzOptions& opt) {
  IMGUI_CHECKVERSION();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  // Give the keys the fuzzer presses somewhere to land (no platform backend here).
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;
  std::mt19937 rng(opt.seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  int failures = 0;
  {
    ui::App app;
    app.setScale(1.0f);
    ui::UiFuzzer fuzzer(opt.seed);
    io.DisplaySize = ImVec2(1280, 800);
    const auto t0 = std::chrono::steady_clock::now();
    long checks = 0, rrrRunning = 0;  // frames the 3-RRR ran
    long rrrDynTabs = 0;              // frames in the 3-RRR's Dynamics or Control tab (issue 16)
    for (long f = 0; f < opt.frames && failures < 5; ++f) {
      if (f % 500 == 0 && f > 0) {  // a random resize, sometimes tiny, sometimes portrait
        io.DisplaySize = ImVec2(static_cast<float>(uni(120, 2400)), static_cast<float>(uni(90, 1600)));
      }
      const double dt = uni(0.0, 1.0) < 0.02 ? uni(0.1, 2.0) : 1.0 / 60.0;
      io.DeltaTime = static_cast<float>(dt);
      for (auto& k : io.KeysDown) k = false;
      fuzzer.inject(io, app);
      if (app.lab().robot() == Robot::Rrr) driveRrrRun(app.lab(), uni);
      ImGui::NewFrame();
      app.frame(dt);
      ImGui::Render();
      const Session& lab = app.lab();
      if (!finitePose(lab.pose()) || closureError(lab.design(), lab.pose()) > kClosureTol) {
        const Message* m = lab.lastMessage();
        std::fprintf(stderr, "fuzz: frame %ld: the robot broke (closure %.3g m); tab %s, running %d, active %d, "
                     "last message: %s\n", f, closureError(lab.design(), lab.pose()), ui::tabName(app.tab()),
                     lab.running(), lab.simulationActive(), m ? m->text.c_str() : "-");
        const Model& md = lab.model();
        std::fprintf(stderr, "  sim residual %.3g m, step %lld, masses %g %g %g %g, P %g %g D %g %g, f %g %g, "
                     "design %g %g %g %g %g\n", lab.simOutputs().constraintError,
                     static_cast<long long>(lab.simState().step), md.dynamics.mass[0], md.dynamics.mass[1],
                     md.dynamics.mass[2], md.dynamics.mass[3], md.control.P[0], md.control.P[1], md.control.D[0],
                     md.control.D[1], lab.force().x(), lab.force().y(), md.design.l1, md.design.l2, md.design.l3,
                     md.design.l4, md.design.l5);
        ++failures;
      }
      if (lab.robot() == Robot::Rrr) {
        rrrRunning += lab.running();
        rrrDynTabs += app.tab() == ui::Tab::Dynamics || app.tab() == ui::Tab::Control;
        const rrr::Pose& rp = lab.rrrPose();
        const double gap = rrr::closureError(lab.rrrDesign(), rp);
        const Check st = rrr::checkState(rrrModel(lab.rrrSetup()), lab.rrrSimState());
        if (!rp.q.allFinite() || !rp.x.allFinite() || !(gap <= kClosureTol) || !st.ok) {
          const Message* m = lab.lastMessage();
          std::fprintf(stderr, "fuzz: frame %ld: the 3-RRR broke (closure %.3g m, state: %s); t = %.6g s, running %d, "
                       "last message: %s\n", f, gap, st.ok ? "valid" : st.message.c_str(), lab.simTime(),
                       lab.running(), m ? m->text.c_str() : "-");
          ++failures;
        }
      }
      if (opt.checkEvery > 0 && f % opt.checkEvery == 0) {
        ++checks;
        json::Value j;
        const json::ParseResult parsed = json::parse(app.stateJson(), 64, j);
        std::string where;
        if (!parsed.ok()) {
          std::fprintf(stderr, "fuzz: frame %ld: the state is not valid JSON (%s)\n", f, parsed.message.c_str());
          ++failures;
        } else if (!allFinite(j, where, "$")) {
          std::fprintf(stderr, "fuzz: frame %ld: non-finite number at %s\n", f, where.c_str());
          ++failures;
        }
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("fuzz: %ld frames, %ld input events, %ld state checks, %ld sim steps, %ld frames of a running "
                "3-RRR, %ld frames in its Dynamics or Control tab, %zu messages, %d failures, %.1f s (%.3f ms/frame)\n",
                opt.frames, fuzzer.events(), checks, app.lab().stepsTaken(), rrrRunning, rrrDynTabs,
                app.lab().messages().size(),
                failures, s, 1e3 * s / static_cast<double>(std::max(1L, opt.frames)));
  }
  ImGui::DestroyContext(ctx);
  return failures == 0 ? 0 : 1;
}

}  // namespace fivebar::platform
