// Control panel with the tabs of the paper (Section III): Kinematics, Design, Dynamics,
// Control, Jacobian. Widgets edit copies; the Lab validates and applies (or refuses with
// a message, keeping the last valid value).
#include "ui/app.hpp"
#include "ui/help_text.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

const char* signLabel(Sign s) { return s == Sign::Plus ? "+" : s == Sign::Minus ? "−" : "0"; }

// One or two 2×2 matrices side by side, each with a title, in fixed-width columns.
void matrixPair(const char* id, const char* nameA, const Mat2* a, const char* nameB, const Mat2* b,
                const char* missingB = nullptr) {
  const float cw = ImGui::GetFontSize() * 5.2f;
  const float x0 = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(nameA);
  if (nameB) {
    ImGui::SameLine(x0 + cw * 2.25f + 3.0f * ImGui::GetStyle().CellPadding.x * 2.0f);
    ImGui::TextUnformatted(nameB);
  }
  if (!ImGui::BeginTable(id, 5, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoHostExtendX)) return;
  for (int c = 0; c < 5; ++c) ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthFixed, c == 2 ? cw * 0.25f : cw);
  for (int i = 0; i < 2; ++i) {
    ImGui::TableNextRow();
    for (int j = 0; j < 2; ++j) {
      ImGui::TableSetColumnIndex(j);
      if (a) ImGui::Text("%+.5f", (*a)(i, j));
      ImGui::TableSetColumnIndex(3 + j);
      if (b) ImGui::Text("%+.5f", (*b)(i, j));
      else if (missingB && i == 0 && j == 0) ImGui::TextDisabled("%s", missingB);
    }
  }
  ImGui::EndTable();
}

ImVec4 col4(ImU32 c) { return ImGui::ColorConvertU32ToFloat4(c); }

// Design drags: relative rate per pixel (100 px = 10 %).
// compounded over 100 px (the rate follows the value): 1.00095^100 = 1.0996, ≤ 10 %.
constexpr double kDesignDragPerPx = 0.00095;

}  // namespace

void App::drawControlPanel() {
  // Top row: display options that every tab shares.
  bool dark = opt_.theme == ThemeKind::Dark;
  if (ImGui::Checkbox("Dark", &dark)) {
    opt_.theme = dark ? ThemeKind::Dark : ThemeKind::Light;
    applyImGuiStyle(opt_.theme, scale_);
  }
  sameLineIfFits(checkboxWidth("Degrees"));
  ImGui::Checkbox("Degrees", &opt_.degrees);
  sameLineIfFits(checkboxWidth("Plots"));
  ImGui::Checkbox("Plots", &opt_.showPlots);
  sameLineIfFits(checkboxWidth("Legend"));
  ImGui::Checkbox("Legend", &opt_.showLegend);
  sameLineIfFits(checkboxWidth("Map"));
  ImGui::Checkbox("Map", &opt_.showMap);
  mark("options.map");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Proximity map: shade the workspace and the assemblable inputs by the distance to the "
                      "nearest singularity (the meter's measure)");
  sameLineIfFits(smallButtonWidth("Help"));
  if (ImGui::SmallButton("Help")) welcomeOpen_ = true;
  mark("options.help");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("What the lab is, where to start, gestures and keys (H or ?)");
  drawRobotSelector();
  drawFileSection();
  drawLessonBanner();
  if (!ImGui::BeginTabBar("tabs")) return;
  // Narrow windows (a phone): shorter labels, so that every tab — Lessons above all — is
  // readable instead of cut off.
  static const char* kShort[kTabCount] = {"Kin.", "Design", "Dyn.", "Ctrl", "Jac.", "Lessons"};
  float full = 0.0f;
  for (int i = 0; i < kTabCount; ++i)
    full += ImGui::CalcTextSize(tabName(static_cast<Tab>(i))).x + 2.0f * ImGui::GetStyle().FramePadding.x +
            ImGui::GetStyle().ItemInnerSpacing.x;
  const bool narrow = full > ImGui::GetContentRegionAvail().x;
  for (int i = 0; i < kTabCount; ++i) {
    ImGuiTabItemFlags flags = requestTab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
    char label[48];
    std::snprintf(label, sizeof label, "%s###tab%d", narrow ? kShort[i] : tabName(static_cast<Tab>(i)), i);
    const bool open = ImGui::BeginTabItem(label, nullptr, flags);
    mark(std::string("tab.") + tabName(static_cast<Tab>(i)));
    if (open) {
      tab_ = static_cast<Tab>(i);
      ImGui::BeginChild("##tab", ImVec2(0, 0), false);
      const bool rrrRobot = lab_.robot() == Robot::Rrr;
      switch (tab_) {
        case Tab::Kinematics: rrrRobot ? drawRrrKinematicsTab() : drawKinematicsTab(); break;
        case Tab::Design: rrrRobot ? drawRrrDesignTab() : drawDesignTab(); break;
        case Tab::Dynamics: rrrRobot ? drawRrrNoDynamics() : drawDynamicsTab(); break;
        case Tab::Control: rrrRobot ? drawRrrNoDynamics() : drawControlTab(); break;
        case Tab::Jacobian: rrrRobot ? drawRrrJacobianTab() : drawJacobianTab(); break;
        case Tab::Lessons: drawLessonsTab(); break;
      }
      ImGui::EndChild();
      ImGui::EndTabItem();
    }
  }
  requestTab_ = -1;
  ImGui::EndTabBar();
}

void App::drawKinematicsTab() {
  const bool running = lab_.running();
  int mode = lab_.mode() == KinematicsMode::Forward ? 0 : 1;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine();
  if (ImGui::RadioButton("forward", &mode, 0)) lab_.setMode(KinematicsMode::Forward);
  mark("mode.forward");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Forward kinematics: set θ1, θ2 (drag ROBOT or the bars l1, l4); P follows");
  ImGui::SameLine();
  if (ImGui::RadioButton("inverse", &mode, 1)) lab_.setMode(KinematicsMode::Inverse);
  mark("mode.inverse");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Inverse kinematics: set P = (x, y) (drag P); θ1, θ2 follow");
  if (running) ImGui::TextColored(col4(palette(opt_.theme).warning), "The control simulation is running: pause it to move the robot by hand.");
  ImGui::Separator();
  const Pose& s = lab_.pose();
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const char* u = opt_.degrees ? "°" : "rad";
  double t1 = s.q.x() * k, t2 = s.q.y() * k, x = s.p.x(), y = s.p.y();
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Forward || running);
  const bool e1 = numberField("θ1##k", t1, "%.6f");
  ImGui::SameLine(); ImGui::Text("%s", u); ImGui::SameLine();
  const bool e2 = numberField("θ2##k", t2, "%.6f");
  ImGui::SameLine(); ImGui::Text("%s", u);
  if (e1 || e2) lab_.moveInputs(Vec2(t1 / k, t2 / k));
  ImGui::EndDisabled();
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Inverse || running);
  const bool ex = numberField("x##k", x, "%.6f");
  ImGui::SameLine(); ImGui::TextUnformatted("m"); ImGui::SameLine();
  const bool ey = numberField("y##k", y, "%.6f");
  ImGui::SameLine(); ImGui::TextUnformatted("m");
  if (ex || ey) lab_.moveOutput(Vec2(x, y));
  ImGui::EndDisabled();
  ImGui::Separator();
  const Branch& b = lab_.branch();
  // One notation: the labels of the pose itself, as the solution lists below show them
  // (0 exactly on a singularity), with the branch the robot continues on named next to a 0.
  const Branch& pl = lab_.poseLabels();
  ImGui::Text("Assembly mode %s    working modes (%s, %s)", signLabel(pl.assembly), signLabel(pl.working1),
              signLabel(pl.working2));
  mark("kinematics.labels");
  helpMarker("Assembly mode: which side of the line B1→B2 the point P lies (+ left, − right); the two "
             "solutions of the forward kinematics. Working mode of leg i: the elbow sign, + when "
             "cross(Bi−Ai, P−Bi) > 0; the four solutions of the inverse kinematics. 0 = exactly on a "
             "singularity, where two solutions coincide (parallel: assembly 0; serial, leg i: working "
             "mode i is 0); the lab then remembers the branch it came from and continues on it.");
  if (pl.assembly == Sign::Zero || pl.working1 == Sign::Zero || pl.working2 == Sign::Zero)
    ImGui::TextDisabled("0 = on a singularity; continuing on assembly %s, working (%s, %s)", signLabel(b.assembly),
                        signLabel(b.working1), signLabel(b.working2));
  if (lab_.mode() == KinematicsMode::Forward) {
    ImGui::TextUnformatted("Forward solutions for these θ:");
    const ForwardSolutions& fk = lab_.forwardSolutions();
    if (fk.count == 0) ImGui::TextDisabled("%s", describe(fk.reach, true).c_str());
    for (int i = 0; i < fk.count; ++i) {
      char label[96];
      std::snprintf(label, sizeof label, "assembly %s:  P = (%.4f, %.4f)##fk%d", signLabel(fk.assembly[i]),
                    fk.pose[i].p.x(), fk.pose[i].p.y(), i);
      const bool sel = fk.assembly[i] == b.assembly || fk.count == 1;
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectAssembly(fk.assembly[i]);
    }
  } else {
    ImGui::TextUnformatted("Inverse solutions for this P:");
    const InverseSolutions& ik = lab_.inverseSolutions();
    if (ik.count == 0) ImGui::TextDisabled("%s", describe(ik.reach, false).c_str());
    for (int i = 0; i < ik.count; ++i) {
      char label[112];
      const double kk = opt_.degrees ? 180.0 / kPi : 1.0;
      std::snprintf(label, sizeof label, "working (%s, %s):  θ = (%.4f, %.4f) %s##ik%d", signLabel(ik.working1[i]),
                    signLabel(ik.working2[i]), ik.pose[i].q.x() * kk, ik.pose[i].q.y() * kk, u, i);
      const bool sel = ik.working1[i] == b.working1 && ik.working2[i] == b.working2;
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectWorking(ik.working1[i], ik.working2[i]);
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Show");
  ImGui::Checkbox("ellipses", &opt_.showEllipses); ImGui::SameLine();
  ImGui::Checkbox("loci", &opt_.showLoci); ImGui::SameLine();
  ImGui::Checkbox("workspace", &opt_.showWorkspace); ImGui::SameLine();
  ImGui::Checkbox("other solutions", &opt_.showGhosts);
  float sx = static_cast<float>(opt_.ellipseScaleX), sq = static_cast<float>(opt_.ellipseScaleQ);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat("ellipse size (x, y)", &sx, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleX = sx;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat("ellipse size (θ1, θ2)", &sq, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleQ = sq;
  ImGui::Separator();
  ImGui::TextWrapped("Ellipses: E_ẋ and E_q̇ (purple, solid) are velocity ellipses, E_f and E_τ (green, "
                     "dashed) force ellipses. Hover the legend in each panel for what they mean.");
}

void App::drawDesignTab() {
  Design d = lab_.design();
  ImGui::TextWrapped("Link lengths in m: drag a value (100 px = 10 %%) or type it. The loci, the workspace and "
                     "the view follow while you drag.");
  double* len[5] = {&d.l1, &d.l2, &d.l3, &d.l4, &d.l5};
  const char* names[5] = {"l1 (A1B1)", "l2 (B1P)", "l3 (B2P)", "l4 (A2B2)", "l5 (A1A2, base)"};
  bool changed = false;
  for (int i = 0; i < 5; ++i) {
    ImGui::PushID(i);
    // A drag at a rate proportional to the length: 100 px change it by kDesignDragPerPx × 100
    // = 10 % at most (Shift ×10 faster is ImGui's own; Alt ÷10 slower), never the whole range.
    double v = *len[i];
    const double lo = kMinLength, hi = kMaxLength;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
    if (ImGui::DragScalar("##s", ImGuiDataType_Double, &v, static_cast<float>(kDesignDragPerPx * *len[i]), &lo, &hi,
                          "%.4f m", ImGuiSliderFlags_AlwaysClamp) && v != *len[i]) {
      *len[i] = v;
      changed = true;
    }
    mark("design.l" + std::to_string(i + 1));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Drag: 100 px change the length by at most 10 %%; double-click to type a value");
    ImGui::SameLine();
    double t = *len[i];
    if (numberField(names[i], t, "%.6g")) { *len[i] = t; changed = true; }
    ImGui::PopID();
  }
  if (changed) lab_.setDesign(d);
  if (ImGui::Button("Reset to the paper's design (0.2, 0.2, 0.2, 0.2, 0.48 m)")) lab_.resetDesign();
  mark("design.reset");
  const Message* m = lab_.lastMessage();
  if (m && m->severity == Severity::Error && m->text.rfind("design not applied", 0) == 0 &&
      lab_.wallClock() - m->wallTime < 6.0)
    ImGui::TextColored(col4(palette(opt_.theme).error), "%s", m->text.c_str());
  ImGui::Separator();
  const LociSet& L = lab_.loci();
  ImGui::Text("Loci: %zu curves, %zu points", L.curves.size(), L.points.size());
}

void App::drawDynamicsTab() {
  DynamicsParams p = lab_.model().dynamics;
  ImGui::TextWrapped("Uniform bars; viscous friction at the joints is proportional to the relative angular "
                     "velocity of the two bars joined there. No gravity (horizontal plane).");
  bool changed = false;
  const char* massNames[4] = {"mass l1 [kg]", "mass l2 [kg]", "mass l3 [kg]", "mass l4 [kg]"};
  for (int i = 0; i < 4; ++i) changed |= numberField(massNames[i], p.mass[static_cast<size_t>(i)], "%.6g");
  ImGui::Separator();
  ImGui::TextUnformatted("Friction [N·m·s/rad]");
  changed |= numberField("B1 (l1–l2)", p.friction.B1, "%.6g");
  changed |= numberField("B2 (l4–l3)", p.friction.B2, "%.6g");
  changed |= numberField("P (l2–l3)", p.friction.P, "%.6g");
  changed |= numberField("A1 (l1–base)", p.friction.A1, "%.6g");
  changed |= numberField("A2 (l4–base)", p.friction.A2, "%.6g");
  if (changed) lab_.setDynamics(p);
  if (ImGui::Button("Paper's values (0.5 kg, 0.0005 N·m·s/rad)")) lab_.setDynamics(DynamicsParams{});
}

void App::drawControlTab() {
  const Palette& pal = palette(opt_.theme);
  if (lab_.running()) {
    if (ImGui::Button("Pause (space)")) lab_.pause();
  } else {
    if (ImGui::Button(lab_.simulationActive() ? "Resume (space)" : "Start control simulation (space)")) lab_.start();
  }
  mark("control.start_pause");
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) lab_.reset();
  mark("control.reset");
  ImGui::SameLine();
  ImGui::Text("t = %.3f s", lab_.simTime());
  float speed = static_cast<float>(lab_.speed());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat("speed", &speed, static_cast<float>(kMinSpeed), static_cast<float>(kMaxSpeed), "%.2f×",
                         ImGuiSliderFlags_Logarithmic))
    lab_.setSpeed(speed);
  mark("control.speed");
  ImGui::Separator();
  drawSetpointEntry();
  ImGui::Separator();
  // Controller
  ControlParams c = lab_.model().control;
  int type = static_cast<int>(c.type);
  const char* types[] = {"none (passive)", "PI-D, eq. (11)", "computed torque"};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  bool ce = ImGui::Combo("controller", &type, types, 3);
  if (ce) c.type = static_cast<ControlType>(type);
  helpMarker("PI-D, eq. (11): τi = Pi(θdi − θi) + Ii∫(θdi − θi)dt − Di·θ̇i, one per actuator. Computed torque "
             "cancels the robot's dynamics through the model (regularised at parallel singularities).");
  for (int i = 0; i < 2; ++i) {
    ImGui::PushID(i);
    ImGui::Text("joint %d", i + 1);
    ImGui::SameLine();
    ce |= numberField("P", c.P[static_cast<size_t>(i)], "%.4g", 3.6f);
    ImGui::SameLine();
    ce |= numberField("I", c.I[static_cast<size_t>(i)], "%.4g", 3.6f);
    ImGui::SameLine();
    ce |= numberField("D", c.D[static_cast<size_t>(i)], "%.4g", 3.6f);
    ImGui::PopID();
  }
  ce |= numberField("torque limit 1 [N·m] (0 = none)", c.torqueLimit[0], "%.4g");
  ce |= numberField("torque limit 2 [N·m] (0 = none)", c.torqueLimit[1], "%.4g");
  if (ce) lab_.setControl(c);
  ImGui::Separator();
  drawForceEntry();
  ImGui::Separator();
  const State& st = lab_.simState();
  ImGui::Text("τ = (%+.3e, %+.3e) N·m  |τ| = %.2e", st.tau.x(), st.tau.y(), st.tau.norm());
  ImGui::TextColored(col4(pal.textDim), "θ1 − θ1d = %+.3e   θ2 − θ2d = %+.3e rad", lab_.pose().q.x() - st.setpoint.x(),
                     lab_.pose().q.y() - st.setpoint.y());
}

void App::drawJacobianTab() {
  const Palette& pal = palette(opt_.theme);
  const Kinetostatics& k = lab_.kinetostatics();
  ImGui::Text("Configuration: %s%s", singularityName(status_.kind),
              status_.kind == SingularityKind::Regular ? "" : status_.exact ? " (exactly: det = 0)" : " (within tolerance)");
  ImGui::Text("proximity to parallel %.3g, to serial %.3g / %.3g", k.parallelProximity, k.serialProximity[0],
              k.serialProximity[1]);
  helpMarker("Scale-free nearness: the sine of the angle between bars l2 and l3 (parallel), and between "
             "the two bars of each leg (serial). 0 = on the singularity, 1 = perpendicular bars. The status "
             "line, the meter and this tab call a configuration singular when the sine is at most 0.01 "
             "(and keep the label until it exceeds 0.02, so it does not flicker); J or J_inv stop existing "
             "only when the determinant is 0 to round-off.");
  matrixPair("##AB", "A = ∂C/∂x [m]", &k.m.A, "B = ∂C/∂q [m²/rad]", &k.m.B);
  ImGui::Text("det A = %+.6e    det B = %+.6e", k.m.detA, k.m.detB);
  matrixPair("##J", "J = −A⁻¹B [m/rad]", k.J ? &*k.J : nullptr, "J_inv = −B⁻¹A [rad/m]", k.Jinv ? &*k.Jinv : nullptr,
             "does not exist");
  if (!k.J) ImGui::TextColored(col4(pal.parallel), "J does not exist (det A = 0): E_ẋ and E_τ unbounded");
  if (!k.Jinv) ImGui::TextColored(col4(pal.serial), "J_inv does not exist (det B = 0): E_q̇ and E_f unbounded");
  const Ellipses& E = lab_.ellipses();
  if (E.defined) {
    if (E.jUnbounded) ImGui::Text("singular values of J: ∞, %.6g", E.svdJ.s.y());
    else ImGui::Text("singular values of J: %.6g, %.6g", E.svdJ.s.x(), E.svdJ.s.y());
  }
  ImGui::Separator();
  // Statics for the current force.
  const Vec2 f = lab_.force();
  const StaticsResult& st = lab_.statics();
  ImGui::Text("Statics for f = (%.4f, %.4f) N", f.x(), f.y());
  if (f.norm() == 0.0) {
    ImGui::TextDisabled("no external force: τ = 0 holds the robot (set f in the Control tab)");
  } else if (st.result == StaticsCase::Unique) {
    ImGui::Text("τ = −Jᵀf = (%+.6f, %+.6f) N·m   (eq. 4)", st.tau.x(), st.tau.y());
  } else if (st.result == StaticsCase::Line) {
    ImGui::TextColored(col4(pal.ok), "resisted by a whole line of torques (eq. 8, 15):");
    if (st.hasSlope) ImGui::Text("τ2 = %.4f·τ1 %+.4f N·m   (eq. 16)", st.slope, st.intercept);
    ImGui::Text("τ = (%+.4f, %+.4f) + s·(%+.4f, %+.4f)", st.tau.x(), st.tau.y(), st.lineDir.x(), st.lineDir.y());
    ImGui::Text("residual %.2e of |f| (tolerance %.0e)", st.residual, kResistTol);
  } else {
    ImGui::TextColored(col4(pal.error), "cannot be resisted with finite torques here (eq. 8 inconsistent)");
    ImGui::Text("residual %.3g of |f| across the bars (tolerance %.0e)", st.residual, kResistTol);
  }
  drawSetpointStatics();
  ImGui::Separator();
  ImGui::TextUnformatted("Properties at singularities (hover for meaning; bright = holds now)");
  const bool serial = status_.kind == SingularityKind::Serial || status_.kind == SingularityKind::Both;
  const bool parallel = status_.kind == SingularityKind::Parallel || status_.kind == SingularityKind::Both;
  for (int i = 0; i < 8; ++i) {
    const bool holds = i < 4 ? serial : parallel;
    if (i % 4) ImGui::SameLine();
    ImGui::TextColored(holds ? col4(i < 4 ? pal.serial : pal.parallel) : col4(pal.textDim), "%s %s",
                       help::kProperties[i].name, holds ? "✓" : "·");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help::kProperties[i].text);
  }
}

}  // namespace fivebar::ui
