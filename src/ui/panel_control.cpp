// Control panel with the tabs of the paper (Section III): Kinematics, Design, Dynamics,
// Control, Jacobian. Widgets edit copies; the Lab validates and applies (or refuses with
// a message, keeping the last valid value).
#include "ui/app.hpp"
#include "ui/grid.hpp"
#include "ui/help_text.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar::ui {

namespace {

const char* signLabel(Sign s) { return s == Sign::Plus ? "+" : s == Sign::Minus ? "−" : "0"; }

constexpr const char* kEntryFormat = "%+.5f";  // a matrix entry

// One or two 2×2 matrices side by side, each with a title, in fixed-width columns; the
// number of cells wider than their column.
int matrixPair(const char* nameA, const Mat2* a, const char* nameB, const Mat2* b, const char* missingB = nullptr) {
  constexpr float kLeastEm = 5.2f;  // "+0.12345" and room
  float cw = 0.0f;
  for (const Mat2* m : {a, b}) cw = std::max(cw, numberColumnWidth(kEntryFormat, m ? m->data() : nullptr, m ? 4 : 0, kLeastEm));
  // A narrow panel (a phone): one matrix under the other instead of side by side.
  const float pairW = cw * 4.25f + 10.0f * ImGui::GetStyle().CellPadding.x;
  if (nameB && pairW > ImGui::GetContentRegionAvail().x) {
    int over = matrixPair(nameA, a, nullptr, nullptr);
    if (b) {
      over += matrixPair(nameB, b, nullptr, nullptr);
    } else {
      ImGui::TextUnformatted(nameB);
      if (missingB) ImGui::TextDisabled("%s", missingB);
    }
    return over;
  }
  const float x0 = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(nameA);
  if (nameB) {
    ImGui::SameLine(x0 + cw * 2.25f + 3.0f * ImGui::GetStyle().CellPadding.x * 2.0f);
    ImGui::TextUnformatted(nameB);
  }
  Grid grid = nameB ? Grid({cw, cw, cw * 0.25f, cw, cw}) : Grid({cw, cw});
  for (int i = 0; i < 2; ++i) {
    grid.nextRow();
    for (int j = 0; j < 2; ++j) {
      grid.column(j);
      if (a) ImGui::Text(kEntryFormat, (*a)(i, j));
      if (!nameB) continue;
      if (b) {
        grid.column(3 + j);
        ImGui::Text(kEntryFormat, (*b)(i, j));
      } else if (missingB && i == 0 && j == 0) {
        grid.column(3, 2);  // the message across both columns of the missing matrix
        ImGui::TextDisabled("%s", missingB);
      }
    }
  }
  return grid.overflowed();
}

ImVec4 col4(ImU32 c) { return ImGui::ColorConvertU32ToFloat4(c); }

// Design drags: relative rate per pixel (100 px = 10 %).
// compounded over 100 px (the rate follows the value): 1.00095^100 = 1.0996, ≤ 10 %.
constexpr double kDesignDragPerPx = 0.00095;

}  // namespace

namespace {
// A tab's label; on touch padded with spaces to a finger's width ("Ctrl" alone is 31 CSS px).
std::string tabText(Tab t, bool shortName) {
  std::string text = tabLabel(t, shortName);
  const float least = minItemHeight() - 2.0f * ImGui::GetStyle().FramePadding.x;
  const float space = ImGui::CalcTextSize(" ").x;
  if (space > 0.0f)
    while (ImGui::CalcTextSize(text.c_str()).x < least) text = " " + text + " ";
  return text;
}
}  // namespace

void App::drawOptionsRow() {
  // Top row: display options that every tab shares.
  bool dark = opt_.theme == ThemeKind::Dark;
  if (ImGui::Checkbox(trLabel("opt.dark", "dark").c_str(), &dark)) {
    opt_.theme = dark ? ThemeKind::Dark : ThemeKind::Light;
    applyImGuiStyle(opt_.theme, scale_);
  }
  sameLineIfFits(checkboxWidth(tr("opt.degrees")));
  ImGui::Checkbox(trLabel("opt.degrees", "degrees").c_str(), &opt_.degrees);
  sameLineIfFits(checkboxWidth(tr("opt.plots")));
  ImGui::Checkbox(trLabel("opt.plots", "plots").c_str(), &opt_.showPlots);
  sameLineIfFits(checkboxWidth(tr("opt.legend")));
  ImGui::Checkbox(trLabel("opt.legend", "legend").c_str(), &opt_.showLegend);
  sameLineIfFits(checkboxWidth(tr("opt.map")));
  ImGui::Checkbox(trLabel("opt.map", "map").c_str(), &opt_.showMap);
  mark("options.map");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("opt.map_tip"));
  sameLineIfFits(smallButtonWidth(tr("opt.help")));
  if (smallButton(trLabel("opt.help", "help").c_str())) welcomeOpen_ = true;
  mark("options.help");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("opt.help_tip"));
  sameLineIfFits(smallButtonWidth("?"));
  if (smallButton("?###keys")) keysHelpAppearing_ = keysHelpOpen_ = true;  // issue 12: every key
  mark("options.keys");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("keys.button_tip"));
}

// Touch screens (issue 12): every target in the panel is finger-sized, so the rarely used rows
// (options, language, robot, exports, file) fold into a menu, leaving one row above the tabs
// on a phone — undo and redo, the menu button and a recording's progress.
void App::drawControlPanel() {
  const TouchTargets fingerSized(touch_, scale_);
  headerFolded_ = touch_;
  if (headerFolded_) {
    drawFoldedHeader();
  } else {
    menuOpen_ = requestMenu_ = false;  // (a touch screen's only)
    if (pngAfterMenu_ && services_) services_->requestPng(*pngAfterMenu_);
    pngAfterMenu_.reset();
    drawOptionsRow();
    drawLanguageMenu();
    drawRobotSelector();
    drawUndoRedo();
    drawExportsAndFile(true);
    drawRecordProgress();  // issue 17
  }
  drawLessonBanner();
  if (!ImGui::BeginTabBar("tabs")) return;
  // Narrow windows (a phone): shorter labels, so that every tab — Lessons above all — is
  // readable instead of cut off.
  float full = 0.0f;
  for (int i = 0; i < kTabCount; ++i)
    full += ImGui::CalcTextSize(tabText(static_cast<Tab>(i), false).c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x +
            ImGui::GetStyle().ItemInnerSpacing.x;
  const bool narrow = full > ImGui::GetContentRegionAvail().x;
  if (narrow) {  // even the short labels cut off: ImGui would shrink the tabs to "Le…"
    float shortW = 0.0f;
    for (int i = 0; i < kTabCount; ++i)
      shortW += ImGui::CalcTextSize(tabText(static_cast<Tab>(i), true).c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x +
                ImGui::GetStyle().ItemInnerSpacing.x;
    if (shortW > ImGui::GetContentRegionAvail().x) {
      ++clippedTexts_;
      clippedWhere_.push_back("tabs");
    }
  }
  for (int i = 0; i < kTabCount; ++i) {
    ImGuiTabItemFlags flags = requestTab_ == i ? ImGuiTabItemFlags_SetSelected : 0;
    const std::string label = tabText(static_cast<Tab>(i), narrow) + "###tab" + std::to_string(i);
    const bool open = ImGui::BeginTabItem(label.c_str(), nullptr, flags);
    mark(std::string("tab.") + tabName(static_cast<Tab>(i)));
    if (open) {
      tab_ = static_cast<Tab>(i);
      // Flattened: the keyboard tabs from the tab bar into the tab's controls and back.
      ImGui::BeginChild("##tab", ImVec2(0, 0), false, ImGuiWindowFlags_NavFlattened);
      const bool rrrRobot = lab_.robot() == Robot::Rrr;
      switch (tab_) {
        case Tab::Kinematics: rrrRobot ? drawRrrKinematicsTab() : drawKinematicsTab(); break;
        case Tab::Design: rrrRobot ? drawRrrDesignTab() : drawDesignTab(); break;
        case Tab::Dynamics: rrrRobot ? drawRrrDynamicsTab() : drawDynamicsTab(); break;
        case Tab::Control: rrrRobot ? drawRrrControlTab() : drawControlTab(); break;
        case Tab::Jacobian: rrrRobot ? drawRrrJacobianTab() : drawJacobianTab(); break;
        case Tab::Lessons: drawLessonsTab(); break;
      }
      countOverflow();
      ImGui::EndChild();
      mark("control.tab_area");  // the tab's scrolling region: tests scroll a widget into it
      ImGui::EndTabItem();
    }
  }
  requestTab_ = -1;
  ImGui::EndTabBar();
}

void App::drawKinematicsTab() {
  const bool running = lab_.running();
  int mode = lab_.mode() == KinematicsMode::Forward ? 0 : 1;
  ImGui::AlignTextToFramePadding();  // level with the radio buttons (40 px high on touch)
  ImGui::TextUnformatted(tr("kin.mode"));
  ImGui::SameLine();
  if (ImGui::RadioButton(trLabel("kin.forward", "forward").c_str(), &mode, 0)) lab_.setMode(KinematicsMode::Forward);
  mark("mode.forward");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("kin.forward_tip"));
  ImGui::SameLine();
  if (ImGui::RadioButton(trLabel("kin.inverse", "inverse").c_str(), &mode, 1)) lab_.setMode(KinematicsMode::Inverse);
  mark("mode.inverse");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("kin.inverse_tip"));
  if (running) {
    ImGui::PushStyleColor(ImGuiCol_Text, col4(palette(opt_.theme).warning));
    textWrappedF("%s", tr("kin.running"));
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  const Pose& s = lab_.pose();
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const char* u = opt_.degrees ? "°" : "rad";
  double t1 = s.q.x() * k, t2 = s.q.y() * k, x = s.p.x(), y = s.p.y();
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Forward || running);
  // each field with its unit; the second one wraps on a narrow panel (360 CSS px phones)
  const bool e1 = numberField("θ1##k", t1, "%.6f");
  mark("field.theta1");
  ImGui::SameLine(); ImGui::Text("%s", u);
  sameLineIfFits(numberFieldWidth("θ2##k") + sameLineTextWidth(u));
  const bool e2 = numberField("θ2##k", t2, "%.6f");
  mark("field.theta2");
  ImGui::SameLine(); ImGui::Text("%s", u);
  if (e1 || e2) lab_.moveInputs(Vec2(t1 / k, t2 / k));
  ImGui::EndDisabled();
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Inverse || running);
  const bool ex = numberField("x##k", x, "%.6f");
  mark("field.x");
  ImGui::SameLine(); ImGui::TextUnformatted("m");
  sameLineIfFits(numberFieldWidth("y##k") + sameLineTextWidth("m"));
  const bool ey = numberField("y##k", y, "%.6f");
  mark("field.y");
  ImGui::SameLine(); ImGui::TextUnformatted("m");
  if (ex || ey) lab_.moveOutput(Vec2(x, y));
  ImGui::EndDisabled();
  ImGui::Separator();
  const Branch& b = lab_.branch();
  // One notation: the labels of the pose itself, as the solution lists below show them
  // (0 exactly on a singularity), with the branch the robot continues on named next to a 0.
  const Branch& pl = lab_.poseLabels();
  textWrappedF(tr("kin.labels"), signLabel(pl.assembly), signLabel(pl.working1), signLabel(pl.working2));
  mark("kinematics.labels");
  helpMarker(tr("kin.labels_tip"));
  if (pl.assembly == Sign::Zero || pl.working1 == Sign::Zero || pl.working2 == Sign::Zero)
    textWrappedDisabledF(tr("kin.continuing"), signLabel(b.assembly), signLabel(b.working1), signLabel(b.working2));
  if (lab_.mode() == KinematicsMode::Forward) {
    ImGui::TextUnformatted(tr("kin.fk_solutions"));
    const ForwardSolutions& fk = lab_.forwardSolutions();
    if (fk.count == 0) textWrappedDisabledF("%s", trText(describe(fk.reach, true)).c_str());
    for (int i = 0; i < fk.count; ++i) {
      char label[128];
      std::snprintf(label, sizeof label, tr("kin.fk_row"), signLabel(fk.assembly[i]),
                    fk.pose[i].p.x(), fk.pose[i].p.y(), i);
      const bool sel = fk.assembly[i] == b.assembly || fk.count == 1;
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectAssembly(fk.assembly[i]);
    }
  } else {
    ImGui::TextUnformatted(tr("kin.ik_solutions"));
    const InverseSolutions& ik = lab_.inverseSolutions();
    if (ik.count == 0) textWrappedDisabledF("%s", trText(describe(ik.reach, false)).c_str());
    for (int i = 0; i < ik.count; ++i) {
      char label[160];
      const double kk = opt_.degrees ? 180.0 / kPi : 1.0;
      std::snprintf(label, sizeof label, tr("kin.ik_row"), signLabel(ik.working1[i]),
                    signLabel(ik.working2[i]), ik.pose[i].q.x() * kk, ik.pose[i].q.y() * kk, u, i);
      const bool sel = ik.working1[i] == b.working1 && ik.working2[i] == b.working2;
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectWorking(ik.working1[i], ik.working2[i]);
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted(tr("kin.show"));
  sameLineIfFits(checkboxWidth(tr("kin.show_ellipses")));
  ImGui::Checkbox(trLabel("kin.show_ellipses", "ellipses").c_str(), &opt_.showEllipses);
  sameLineIfFits(checkboxWidth(tr("kin.show_loci")));
  ImGui::Checkbox(trLabel("kin.show_loci", "loci").c_str(), &opt_.showLoci);
  sameLineIfFits(checkboxWidth(tr("kin.show_workspace")));
  ImGui::Checkbox(trLabel("kin.show_workspace", "workspace").c_str(), &opt_.showWorkspace);
  sameLineIfFits(checkboxWidth(tr("kin.show_ghosts")));
  ImGui::Checkbox(trLabel("kin.show_ghosts", "ghosts").c_str(), &opt_.showGhosts);
  float sx = static_cast<float>(opt_.ellipseScaleX), sq = static_cast<float>(opt_.ellipseScaleQ);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat(trLabel("kin.size_xy", "size_xy").c_str(), &sx, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleX = sx;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat(trLabel("kin.size_q", "size_q").c_str(), &sq, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleQ = sq;
  ImGui::Separator();
  textWrappedF("%s", tr("kin.ellipses_note"));
}

void App::drawDesignTab() {
  Design d = lab_.design();
  textWrappedF("%s", tr("design.intro"));
  double* len[5] = {&d.l1, &d.l2, &d.l3, &d.l4, &d.l5};
  const char* names[5] = {"l1 (A1B1)", "l2 (B1P)", "l3 (B2P)", "l4 (A2B2)", "design.l5"};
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
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("design.drag_tip"));
    double t = *len[i];
    const std::string label = i == 4 ? trLabel(names[i], "l5") : std::string(names[i]);
    sameLineIfFits(numberFieldWidth(label.c_str()));
    if (numberField(label.c_str(), t, "%.6g")) { *len[i] = t; changed = true; }
    mark("field.l" + std::to_string(i + 1));
    ImGui::PopID();
  }
  if (changed) lab_.setDesign(d);
  if (ImGui::Button(trLabel("design.reset", "design_reset").c_str())) lab_.resetDesign();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("design.reset_tip"));
  mark("design.reset");
  if (const Message* m = refusalShown("design not applied"))
    textWrappedColoredF(palette(opt_.theme).error, "%s", trText(m->text).c_str());
  ImGui::Separator();
  const LociSet& L = lab_.loci();
  textWrappedF(tr("design.loci_count"), L.curves.size(), L.points.size());
}

void App::drawDynamicsTab() {
  DynamicsParams p = lab_.model().dynamics;
  textWrappedF("%s", tr("dyn.intro"));
  bool changed = false;
  for (int i = 0; i < 4; ++i) {
    char label[96];
    std::snprintf(label, sizeof label, tr("dyn.mass"), i + 1);
    char id[24];  // "###mass" and any int: g++ -O1 checks the worst case
    std::snprintf(id, sizeof id, "###mass%d", i + 1);
    changed |= numberField((std::string(label) + id).c_str(), p.mass[static_cast<size_t>(i)], "%.6g");
    mark("field.mass" + std::to_string(i + 1));
  }
  ImGui::Separator();
  ImGui::TextUnformatted(tr("dyn.friction"));
  changed |= numberField("B1 (l1–l2)", p.friction.B1, "%.6g");
  changed |= numberField("B2 (l4–l3)", p.friction.B2, "%.6g");
  changed |= numberField("P (l2–l3)", p.friction.P, "%.6g");
  changed |= numberField(trLabel("dyn.a1", "A1").c_str(), p.friction.A1, "%.6g");
  changed |= numberField(trLabel("dyn.a2", "A2").c_str(), p.friction.A2, "%.6g");
  if (changed) lab_.setDynamics(p);
  if (ImGui::Button(trLabel("dyn.paper", "dyn_paper").c_str())) lab_.setDynamics(DynamicsParams{});
}

// Start / Pause, Reset, the simulated time and the speed: the robot in use's run.
void App::drawRunControls() {
  if (lab_.running()) {
    if (ImGui::Button(trLabel("ctrl.pause", "start_pause").c_str())) lab_.pause();
  } else {
    if (ImGui::Button(trLabel(lab_.simulationActive() ? "ctrl.resume" : "ctrl.start", "start_pause").c_str()))
      lab_.start();
  }
  mark("control.start_pause");
  sameLineIfFits(ImGui::CalcTextSize(tr("ctrl.reset")).x + 2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::Button(trLabel("ctrl.reset", "reset").c_str())) lab_.reset();
  mark("control.reset");
  char now[48];
  std::snprintf(now, sizeof now, "t = %.3f s", lab_.simTime());
  sameLineIfFits(ImGui::CalcTextSize(now).x);
  ImGui::TextUnformatted(now);
  float speed = static_cast<float>(lab_.speed());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat(trLabel("ctrl.speed", "speed").c_str(), &speed, static_cast<float>(kMinSpeed), static_cast<float>(kMaxSpeed), "%.2f×",
                         ImGuiSliderFlags_Logarithmic))
    lab_.setSpeed(speed);
  mark("control.speed");
}

void App::drawControlTab() {
  const Palette& pal = palette(opt_.theme);
  drawRunControls();
  ImGui::Separator();
  drawSetpointEntry();
  ImGui::Separator();
  // Controller
  ControlParams c = lab_.model().control;
  int type = static_cast<int>(c.type);
  const char* types[] = {tr("ctrl.type_none"), tr("ctrl.type_pid"), tr("ctrl.type_ct")};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  bool ce = ImGui::Combo(trLabel("ctrl.controller", "controller").c_str(), &type, types, 3);
  if (ce) c.type = static_cast<ControlType>(type);
  helpMarker(tr("ctrl.controller_tip"));
  for (int i = 0; i < 2; ++i) {
    ImGui::PushID(i);
    ImGui::Text(tr("ctrl.joint"), i + 1);
    sameLineIfFits(numberFieldWidth("P", 3.6f));
    ce |= numberField("P", c.P[static_cast<size_t>(i)], "%.4g", 3.6f);
    sameLineIfFits(numberFieldWidth("I", 3.6f));
    ce |= numberField("I", c.I[static_cast<size_t>(i)], "%.4g", 3.6f);
    sameLineIfFits(numberFieldWidth("D", 3.6f));
    ce |= numberField("D", c.D[static_cast<size_t>(i)], "%.4g", 3.6f);
    ImGui::PopID();
  }
  ce |= numberField(trLabel("ctrl.limit1", "limit1").c_str(), c.torqueLimit[0], "%.4g");
  ce |= numberField(trLabel("ctrl.limit2", "limit2").c_str(), c.torqueLimit[1], "%.4g");
  if (ce) lab_.setControl(c);
  ImGui::Separator();
  drawForceEntry();
  ImGui::Separator();
  const State& st = lab_.simState();
  textWrappedF("τ = (%+.3e, %+.3e) N·m  |τ| = %.2e", st.tau.x(), st.tau.y(), st.tau.norm());
  textWrappedColoredF(pal.textDim, "θ1 − θ1d = %+.3e   θ2 − θ2d = %+.3e rad", lab_.pose().q.x() - st.setpoint.x(),
                     lab_.pose().q.y() - st.setpoint.y());
}

void App::drawJacobianTab() {
  const Palette& pal = palette(opt_.theme);
  const Kinetostatics& k = lab_.kinetostatics();
  textWrappedF(tr("jac.configuration"), classificationText(status_.kind),
              status_.kind == SingularityKind::Regular ? "" : status_.exact ? tr("jac.exactly") : tr("jac.within"));
  textWrappedF(tr("jac.proximity"), k.parallelProximity, k.serialProximity[0], k.serialProximity[1]);
  helpMarker(tr("jac.proximity_tip"));
  countGridOverflow(matrixPair("A = ∂C/∂x [m]", &k.m.A, "B = ∂C/∂q [m²/rad]", &k.m.B), "jacobian A B");
  textWrappedF("det A = %+.6e    det B = %+.6e", k.m.detA, k.m.detB);
  countGridOverflow(matrixPair("J = −A⁻¹B [m/rad]", k.J ? &*k.J : nullptr, "J_inv = −B⁻¹A [rad/m]",
                               k.Jinv ? &*k.Jinv : nullptr, tr("jac.missing")),
                    "jacobian J");
  auto wrapped = [](ImU32 c, const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, col4(c));
    textWrappedF("%s", text);
    ImGui::PopStyleColor();
  };
  if (!k.J) wrapped(pal.parallel, tr("jac.no_j"));
  if (!k.Jinv) wrapped(pal.serial, tr("jac.no_jinv"));
  const Ellipses& E = lab_.ellipses();
  if (E.defined) {
    if (E.jUnbounded) textWrappedF(tr("jac.sv_inf"), E.svdJ.s.y());
    else textWrappedF(tr("jac.sv"), E.svdJ.s.x(), E.svdJ.s.y());
  }
  ImGui::Separator();
  // Statics for the current force.
  const Vec2 f = lab_.force();
  const StaticsResult& st = lab_.statics();
  textWrappedF(tr("jac.statics"), f.x(), f.y());
  if (f.norm() == 0.0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    textWrappedF("%s", tr("jac.no_force"));
    ImGui::PopStyleColor();
  } else if (st.result == StaticsCase::Unique) {
    textWrappedF("τ = −Jᵀf = (%+.6f, %+.6f) N·m   (eq. 4)", st.tau.x(), st.tau.y());
  } else if (st.result == StaticsCase::Line) {
    wrapped(pal.ok, tr("jac.line"));
    if (st.hasSlope) textWrappedF("τ2 = %.4f·τ1 %+.4f N·m   (eq. 16)", st.slope, st.intercept);
    textWrappedF("τ = (%+.4f, %+.4f) + s·(%+.4f, %+.4f)", st.tau.x(), st.tau.y(), st.lineDir.x(), st.lineDir.y());
    textWrappedF(tr("jac.residual"), st.residual, kResistTol);
  } else {
    wrapped(pal.error, tr("jac.not_resisted"));
    textWrappedF(tr("jac.residual_across"), st.residual, kResistTol);
  }
  drawSetpointStatics();
  ImGui::Separator();
  textWrappedF("%s", tr("jac.properties"));
  const bool serial = status_.kind == SingularityKind::Serial || status_.kind == SingularityKind::Both;
  const bool parallel = status_.kind == SingularityKind::Parallel || status_.kind == SingularityKind::Both;
  for (int i = 0; i < 8; ++i) {
    const bool holds = i < 4 ? serial : parallel;
    if (i % 4) ImGui::SameLine();
    ImGui::TextColored(holds ? col4(i < 4 ? pal.serial : pal.parallel) : col4(pal.textDim), "%s %s",
                       help::kProperties[i].name, holds ? "✓" : "·");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(help::kProperties[i].text));
  }
}

}  // namespace fivebar::ui
