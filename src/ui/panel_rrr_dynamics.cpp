// The 3-RRR's Dynamics and Control tabs (issue 16, parts 1, 2 and 5), as the five-bar's
// (panel_control.cpp, panel_setpoint_force.cpp):
//   Dynamics: the masses of the six bars (l1_i, l2_i: uniform rods) and of the platform (a
//             uniform triangular plate), its inertia about the centroid (computed, or given
//             with "override"), viscous friction at A_i, B_i, C_i; the integrator the run uses
//             (from the scenario file, read only); the run's kinetic energy and loop residual.
//   Control:  Start / Pause / Reset and speed, the setpoint θd (three typed values, or a click in
//             the joint slice: panel_rrr_planes.cpp), the law (PI-D, eq. 11 per actuator, or
//             computed torque) with three-element gains and torque limits, the external wrench
//             (f_x, f_y, m_z) at p as a draft applied with Apply / Enter, with one-click helper
//             wrenches (rrr_wrench_helpers.hpp: along a leg; at a parallel singularity the
//             resisted one and the one across it), the live torques and whether the run's wrench
//             is resisted at this pose (the session's statics).
// Every edit goes through the session, which validates it and refuses bad input with a message
// (nothing changes). Texts from the string table (rrrdyn.*, shared words from ctrl.*, force.*).
#include "ui/app.hpp"
#include "ui/rrr_wrench_helpers.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include "fivebar/rrr/dynamics.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar::ui {

namespace {

std::array<double, 3> arr(const rrr::Vec3& v) { return {{v(0), v(1), v(2)}}; }
rrr::Vec3 vec(const std::array<double, 3>& a) { return rrr::Vec3(a[0], a[1], a[2]); }

}  // namespace

void App::drawRrrDynamicsTab() {
  const Palette& pal = palette(opt_.theme);
  rrr::DynamicsParams p = lab_.rrrSetup().dynamics;
  textWrappedF("%s", tr("rrrdyn.intro"));
  bool changed = false;
  auto marker = [&](const char* prefix) { return [this, prefix](int i) { mark(prefix + std::to_string(i + 1)); }; };
  static const char* const kL1[3] = {"A1B1", "A2B2", "A3B3"};
  static const char* const kL2[3] = {"B1C1", "B2C2", "B3C3"};
  changed |= numberFields3(tr("rrrdyn.l1_mass"), "rrr_m1", p.l1Mass, kL1, "%.4g", 5.0f, marker("field.rrr_l1_mass"));
  changed |= numberFields3(tr("rrrdyn.l2_mass"), "rrr_m2", p.l2Mass, kL2, "%.4g", 5.0f, marker("field.rrr_l2_mass"));
  changed |= numberField(trLabel("rrrdyn.platform_mass", "rrr_mp").c_str(), p.platformMass, "%.4g", 5.0f);
  mark("field.rrr_platform_mass");
  bool override = p.platformInertia.has_value();
  const double computed = rrr::platformInertia(lab_.rrrDesign(), rrr::DynamicsParams{p.l1Mass, p.l2Mass, p.platformMass, std::nullopt, p.friction});
  if (ImGui::Checkbox(trLabel("rrrdyn.inertia_override", "rrr_inertia_override").c_str(), &override)) {
    if (override) p.platformInertia = computed;  // starts from the computed value
    else p.platformInertia.reset();
    changed = true;
  }
  mark("field.rrr_inertia_override");
  helpMarker(tr("rrrdyn.inertia_tip"));
  if (p.platformInertia) {
    double inertia = *p.platformInertia;
    if (numberField(trLabel("rrrdyn.inertia", "rrr_inertia").c_str(), inertia, "%.4g", 6.0f)) {
      p.platformInertia = inertia;
      changed = true;
    }
    mark("field.rrr_inertia");
  } else {
    textWrappedDisabledF(tr("rrrdyn.inertia_computed"), computed);
    mark("rrr.inertia_computed");
  }
  ImGui::Separator();
  ImGui::TextUnformatted(tr("rrrdyn.friction"));
  static const char* const kA[3] = {"A1", "A2", "A3"};
  static const char* const kB[3] = {"B1", "B2", "B3"};
  static const char* const kC[3] = {"C1", "C2", "C3"};
  changed |= numberFields3(tr("rrrdyn.friction_a"), "rrr_fa", p.friction.A, kA, "%.4g", 5.0f, marker("field.rrr_friction_a"));
  changed |= numberFields3(tr("rrrdyn.friction_b"), "rrr_fb", p.friction.B, kB, "%.4g", 5.0f, marker("field.rrr_friction_b"));
  changed |= numberFields3(tr("rrrdyn.friction_c"), "rrr_fc", p.friction.C, kC, "%.4g", 5.0f, marker("field.rrr_friction_c"));
  if (changed) lab_.setRrrDynamics(p);
  if (ImGui::Button(trLabel("rrrdyn.defaults", "rrr_dyn_defaults").c_str())) lab_.setRrrDynamics(rrr::DynamicsParams{});
  mark("rrr.dynamics_defaults");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrrdyn.defaults_tip"));
  if (const Message* m = refusalShown("dynamics not applied"))
    textWrappedColoredF(pal.error, "%s", trText(m->text).c_str());
  ImGui::Separator();
  const RrrScenario& sc = lab_.rrrSetup();
  textWrappedDisabledF(tr("rrrdyn.integrator"),
                       tr(sc.integrator == Integrator::Adaptive ? "rrrdyn.integrator_adaptive" : "rrrdyn.integrator_fixed"),
                       sc.dt, sc.tolerance);
  const rrr::Outputs& o = lab_.rrrSimOutputs();
  textWrappedF(tr("rrrdyn.energy"), o.t, o.energy);
  mark("rrr.energy");
  textWrappedF(tr("rrrdyn.constraint"), o.constraintError);
  mark("rrr.constraint_error");
}

void App::drawRrrControlTab() {
  const Palette& pal = palette(opt_.theme);
  drawRunControls();
  ImGui::Separator();
  drawRrrSetpointEntry();
  ImGui::Separator();
  drawRrrWrenchEntry();
  ImGui::Separator();
  // the run, live
  const rrr::State& st = lab_.rrrSimState();
  textWrappedF("τ = (%+.4g, %+.4g, %+.4g) N·m   |τ| = %.3g", st.tau(0), st.tau(1), st.tau(2), st.tau.norm());
  mark("rrr.torques");
  const rrr::Outputs& o = lab_.rrrSimOutputs();
  if (o.control.saturated) textWrappedColoredF(pal.warning, "%s", tr("rrrdyn.saturated"));
  if (o.control.regularised) textWrappedColoredF(pal.warning, "%s", tr("rrrdyn.regularised"));
  const rrr::Vec3 err = st.q.head<3>() - st.setpoint;
  textWrappedColoredF(pal.textDim, tr("rrrdyn.error"), err(0), err(1), err(2));
  const rrr::Statics& sx = lab_.rrrStatics();
  if (st.wrench.norm() == 0.0)
    textWrappedDisabledF("%s", tr("rrrdyn.no_wrench"));
  else if (sx.s.result == StaticsCase::NotResistible)
    textWrappedColoredF(pal.error, tr("rrrdyn.not_resisted"), sx.work);
  else if (sx.s.result == StaticsCase::Line)
    textWrappedColoredF(pal.ok, "%s", tr("rrrdyn.resisted_line"));
  else
    textWrappedColoredF(pal.ok, tr("rrrdyn.resisted"), sx.s.tau(0), sx.s.tau(1), sx.s.tau(2));
  mark("rrr.resisted");
  ImGui::Separator();
  rrr::ControlParams c = lab_.rrrSetup().control;
  int type = static_cast<int>(c.type);
  const char* types[] = {tr("ctrl.type_none"), tr("ctrl.type_pid"), tr("ctrl.type_ct")};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  bool ce = ImGui::Combo(trLabel("ctrl.controller", "rrr_controller").c_str(), &type, types, 3);
  mark("rrr.controller");
  if (ce) c.type = static_cast<ControlType>(type);
  helpMarker(tr("rrrdyn.controller_tip"));
  auto marker = [&](const char* prefix) { return [this, prefix](int i) { mark(prefix + std::to_string(i + 1)); }; };
  static const char* const kJ[3] = {"1", "2", "3"};
  ce |= numberFields3(tr("rrrdyn.gain_p"), "rrr_p", c.P, kJ, "%.4g", 5.0f, marker("field.rrr_p"));
  ce |= numberFields3(tr("rrrdyn.gain_i"), "rrr_i", c.I, kJ, "%.4g", 5.0f, marker("field.rrr_i"));
  ce |= numberFields3(tr("rrrdyn.gain_d"), "rrr_d", c.D, kJ, "%.4g", 5.0f, marker("field.rrr_d"));
  ce |= numberFields3(tr("rrrdyn.limits"), "rrr_lim", c.torqueLimit, kJ, "%.4g", 5.0f, marker("field.rrr_limit"));
  if (ce) lab_.setRrrControl(c);
  if (const Message* m = refusalShown("control not applied"))
    textWrappedColoredF(pal.error, "%s", trText(m->text).c_str());
}

void App::drawRrrSetpointEntry() {
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const rrr::Vec3 sp = lab_.rrrSimState().setpoint;  // the run's (the document's at t = 0)
  textWrappedF("%s", tr(opt_.degrees ? "rrrdyn.setpoint_deg" : "rrrdyn.setpoint_rad"));
  std::array<double, 3> t = arr(sp * k);
  static const char* const kNames[3] = {"θ1d", "θ2d", "θ3d"};
  const bool e = numberFields3(nullptr, "rrr_sp", t, kNames, "%.6g", 6.0f,
                               [this](int i) { mark("field.rrr_theta" + std::to_string(i + 1) + "d"); });
  if (e) lab_.setRrrSetpoint(vec(t) / k);  // FK-reachable, else refused with the session's message
  sameLineIfFits(checkboxWidth(tr("sp.snap")));
  ImGui::Checkbox(trLabel("sp.snap", "rrr_snap").c_str(), &opt_.snapSetpoint);
  mark("rrr.snap");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrrdyn.snap_tip"));
  if (const Message* m = refusalShown("setpoint not applied"))
    textWrappedColoredF(palette(opt_.theme).error, "%s", trText(m->text).c_str());
  // where θd lies: det A and det B of its assembly nearest the robot (the ghost in the mechanism)
  const rrr::ForwardSolutions fk = rrr::solveForward(lab_.rrrDesign(), sp);
  int best = -1;
  for (int i = 0; i < fk.count; ++i)
    if (best < 0 || (fk.pose[i].x - lab_.rrrPose().x).norm() < (fk.pose[best].x - lab_.rrrPose().x).norm()) best = i;
  if (best >= 0) {
    const rrr::VelocityMatrices vm = rrr::computeVelocityMatrices(lab_.rrrDesign(), fk.pose[best]);
    textWrappedDisabledF(tr("rrrdyn.setpoint_dets"), vm.detA, vm.detB);
    mark("rrr.setpoint_dets");
  }
}

void App::drawRrrWrenchEntry() {
  const Palette& pal = palette(opt_.theme);
  textWrappedF("%s", tr("rrrdyn.wrench_title"));
  const rrr::Vec3 applied = lab_.rrrSimState().wrench;  // the run's, as the statics use
  if (!rrrWrenchDraftEdited_) rrrWrenchDraft_ = applied;
  std::array<double, 3> w = arr(rrrWrenchDraft_);
  static const char* const kNames[3] = {"f_x N", "f_y N", "m_z N·m"};
  static const char* const kMarks[3] = {"field.rrr_fx", "field.rrr_fy", "field.rrr_mz"};
  const bool committed = numberFields3(nullptr, "rrr_w", w, kNames, "%.6g", 5.0f, [this](int i) { mark(kMarks[i]); });
  bool apply = false;
  if (committed) {
    rrrWrenchDraft_ = vec(w);
    rrrWrenchDraftEdited_ = rrrWrenchDraft_ != applied;
    apply = rrrWrenchDraftEdited_ && enterPressed();  // Enter in a field applies the whole draft
  }
  auto setNow = [&](const rrr::Vec3& v) {
    if (lab_.setRrrWrench(v)) {
      rrrWrenchDraftEdited_ = false;
      char buf[128];
      std::snprintf(buf, sizeof buf, "force applied: f = (%.6g, %.6g) N, m_z = %.6g N·m", v(0), v(1), v(2));
      lab_.post(buf);
    }
  };
  ImGui::BeginDisabled(!rrrWrenchDraftEdited_);
  if (ImGui::Button(trLabel("force.apply", "rrr_apply").c_str())) apply = true;
  mark("rrr.wrench.apply");
  ImGui::SameLine();
  if (ImGui::Button(trLabel("force.revert", "rrr_revert").c_str())) rrrWrenchDraftEdited_ = false;
  mark("rrr.wrench.revert");
  ImGui::EndDisabled();
  if (apply) {
    setNow(rrrWrenchDraft_);
    rrrWrenchDraftEdited_ = false;  // refused: the draft is dropped, the message says why
  }
  if (rrrWrenchDraftEdited_) {
    char draft[128];
    std::snprintf(draft, sizeof draft, tr("rrrdyn.not_applied"), rrrWrenchDraft_(0), rrrWrenchDraft_(1), rrrWrenchDraft_(2));
    textWrappedColoredF(pal.warning, "%s", draft);
  }
  // helper directions, with the magnitude of the applied force (or 10 N)
  const double mag = rrrHelperMagnitude(applied);
  const rrr::Pose& pose = lab_.rrrPose();
  const float pad = 2.0f * ImGui::GetStyle().FramePadding.x;
  for (int leg = 1; leg <= 3; ++leg) {
    char label[64];
    std::snprintf(label, sizeof label, tr("rrrdyn.along_leg"), leg);
    const std::string id = std::string(label) + "###rrr_along" + std::to_string(leg);
    if (leg > 1) sameLineIfFits(ImGui::CalcTextSize(label).x + pad);
    const bool stretched = lab_.rrrPoseLabels()[static_cast<std::size_t>(leg - 1)] == Sign::Zero;  // leg singular
    if (stretched) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(pal.serial));
    if (ImGui::Button(id.c_str()))
      if (const auto v = rrrWrenchAlongLeg(pose, leg, mag)) setNow(*v);
    if (stretched) ImGui::PopStyleColor();
    mark("rrr.wrench.along_leg" + std::to_string(leg));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrrdyn.along_leg_tip"));
  }
  const rrr::Kinetostatics& K = lab_.rrrKinetostatics();
  const std::optional<rrr::Vec3> resisted = rrrResistedWrench(K, pose, mag), across = rrrAcrossWrench(K, pose, mag);
  ImGui::BeginDisabled(!resisted);
  if (ImGui::Button(trLabel("rrrdyn.resisted_dir", "rrr_resisted").c_str()) && resisted) setNow(*resisted);
  mark("rrr.wrench.resisted");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tr("rrrdyn.resisted_dir_tip"));
  sameLineIfFits(ImGui::CalcTextSize(tr("rrrdyn.across")).x + pad);
  if (ImGui::Button(trLabel("rrrdyn.across", "rrr_across").c_str()) && across) setNow(*across);
  mark("rrr.wrench.across");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tr("rrrdyn.across_tip"));
  ImGui::EndDisabled();
  if (!resisted) textWrappedDisabledF("%s", tr("rrrdyn.parallel_only"));
  sameLineIfFits(ImGui::CalcTextSize("−w").x + pad);
  if (ImGui::Button("−w###rrr_negate")) setNow(-applied);
  mark("rrr.wrench.negate");
  sameLineIfFits(ImGui::CalcTextSize(tr("force.remove")).x + pad);
  if (ImGui::Button(trLabel("force.remove", "rrr_remove").c_str())) setNow(rrr::Vec3::Zero());
  mark("rrr.wrench.remove");
}

}  // namespace fivebar::ui
