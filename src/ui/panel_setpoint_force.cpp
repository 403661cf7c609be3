// The Control tab's setpoint and force entry, and the Jacobian tab's statics at the setpoint:
//   setpoint: θ1d, θ2d typed, with a "keep on the locus" lock (on when the setpoint came from a
//             locus click) that solves θ2d on the same locus branch for a typed θ1d
//             (fivebar/locus_point.hpp), and where the setpoint lies (free / serial / parallel);
//   force:    (fx, fy) or (|f|, angle) edited together as a draft, drawn as a dashed preview
//             arrow, applied at once with Apply or Enter — never one component at a time;
//   statics:  at the exact singular setpoint, whether the applied force is resisted and by which
//             torque (eq. 4) or torque line (eqs. 15, 16).
#include "fivebar/locus_point.hpp"
#include "ui/app.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {
ImVec4 col4(ImU32 c) { return ImGui::ColorConvertU32ToFloat4(c); }
const char* kindWord(SetpointSource s) { return s == SetpointSource::Serial ? "serial" : "parallel"; }
}  // namespace

void App::drawSetpointEntry() {
  const Palette& pal = palette(opt_.theme);
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const Vec2 sp = lab_.setpoint();
  const SetpointPlace place = locateSetpoint(lab_.design(), sp, lab_.branch().assembly);
  ImGui::TextUnformatted("Setpoint θd (or click in the joint plane)");
  double t1 = sp.x() * k, t2 = sp.y() * k;
  const bool e1 = numberField("θ1d##c", t1, "%.6f");
  mark("setpoint.theta1");
  ImGui::SameLine();
  const bool e2 = numberField("θ2d##c", t2, "%.6f");
  mark("setpoint.theta2");
  if (e1 || e2) {
    Vec2 next(t1 / k, t2 / k);
    bool ok = true;
    if (e1 && !e2 && opt_.keepOnLocus && place.source != SetpointSource::Free) {
      double th2 = 0.0;
      if (locusPointAt(lab_.design(), next.x(), place.branch, th2)) {
        next.y() = unwrapNear(th2, sp.y());
      } else {
        char buf[160];
        std::snprintf(buf, sizeof buf, "setpoint not applied: the %s locus branch does not reach θ1d = %.6g %s",
                      kindWord(place.source), t1, opt_.degrees ? "°" : "rad");
        lab_.post(buf, Severity::Warning);
        ok = false;
      }
    } else if (e2) {
      opt_.keepOnLocus = false;  // a typed θ2d is the student's own: a free setpoint
    }
    if (ok && lab_.setSetpoint(next) && e1 && opt_.keepOnLocus) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "setpoint kept on the %s locus: θ2d = %.10g %s solved for θ1d",
                    kindWord(place.source), next.y() * k, opt_.degrees ? "°" : "rad");
      lab_.post(buf);
    }
  }
  ImGui::BeginDisabled(place.source == SetpointSource::Free && !opt_.keepOnLocus);
  ImGui::Checkbox("keep on the locus", &opt_.keepOnLocus);
  mark("setpoint.keep_on_locus");
  ImGui::EndDisabled();
  helpMarker("On (after a click on a locus): a typed θ1d moves the setpoint along its locus — θ2d is solved "
             "on the same branch, exact to round-off. Typing θ2d makes the setpoint free.");
  ImGui::SameLine();
  ImGui::Checkbox("snap clicks", &opt_.snapSetpoint);
  helpMarker("A click near a locus picks that locus' exact point: θ1 rounded to 0.05 rad (1° in degrees), θ2 "
             "solved on the clicked branch. Alt-click: θ1 not rounded.");
  if (place.source == SetpointSource::Free) {
    ImGui::TextColored(col4(pal.textDim), "θd is free: %.3g rad from the nearest locus point at this θ1d",
                       std::fabs(place.offset));
  } else {
    const bool serial = place.source == SetpointSource::Serial;
    ImGui::TextColored(col4(serial ? pal.serial : pal.parallel), "θd is on the %s locus: %s = %.1e at θd",
                       kindWord(place.source), serial ? "det B" : "det A", serial ? place.detB : place.detA);
    ImGui::PushStyleColor(ImGuiCol_Text, col4(pal.textDim));
    ImGui::TextWrapped("%s", serial ? "Fig. 6: a force along the zero axis of E_ẋ is held with τ → 0"
                                    : "Figs. 7, 8: a force along E_f is held by a torque line; off it, not at all");
    ImGui::PopStyleColor();
  }
}

void App::drawForceEntry() {
  const Palette& pal = palette(opt_.theme);
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  ImGui::TextUnformatted("External force f at P");
  ImGui::SameLine();
  ImGui::Checkbox("as |f|, angle", &opt_.forcePolar);
  const Vec2 applied = lab_.force();
  if (!forceDraftEdited_) forceDraft_ = applied;
  Vec2 f = forceDraft_;
  bool committed = false;
  if (opt_.forcePolar) {
    double mag = f.norm(), ang = std::atan2(f.y(), f.x()) * k;
    const bool em = numberField("|f| [N]", mag, "%.6g");
    mark("force.magnitude");
    ImGui::SameLine();
    const bool ea = numberField(opt_.degrees ? "angle [°]" : "angle [rad]", ang, "%.6g");
    mark("force.angle");
    if (em || ea) { f = mag * unit(ang / k); committed = true; }
  } else {
    committed |= numberField("fx [N]", f.x(), "%.6g");
    mark("force.fx");
    ImGui::SameLine();
    committed |= numberField("fy [N]", f.y(), "%.6g");
    mark("force.fy");
  }
  bool apply = false;
  if (committed) {
    forceDraft_ = f;
    forceDraftEdited_ = forceDraft_ != applied;
    apply = forceDraftEdited_ && enterPressed();  // Enter in a field applies the whole draft
  }
  ImGui::BeginDisabled(!forceDraftEdited_);
  if (ImGui::Button("Apply (Enter)")) apply = true;
  mark("force.apply");
  ImGui::SameLine();
  if (ImGui::Button("Revert")) forceDraftEdited_ = false;
  ImGui::EndDisabled();
  if (apply) {
    if (lab_.setForce(forceDraft_)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "force applied: f = (%.6g, %.6g) N", lab_.force().x(), lab_.force().y());
      lab_.post(buf);
    }
    forceDraftEdited_ = false;
  }
  if (forceDraftEdited_) {
    ImGui::SameLine();
    ImGui::TextColored(col4(pal.warning), "not applied: (%.4g, %.4g) N", forceDraft_.x(), forceDraft_.y());
  }
  const double mag = applied.norm() > 0.0 ? applied.norm() : forceDraft_.norm() > 0.0 ? forceDraft_.norm() : 10.0;
  const Ellipses& E = lab_.ellipses();
  auto setNow = [&](const Vec2& v) { if (lab_.setForce(v)) forceDraftEdited_ = false; };
  ImGui::BeginDisabled(!E.defined);
  if (ImGui::Button("along E_f")) setNow(mag * E.f.major.dir);
  mark("force.along_Ef");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Applies |f| along the long axis of E_f, at once. The paper's Fig. 7: at the parallel "
                      "singularity of Fig. 3 E_f is a segment along the aligned bars l2–l3 (angle φ, eq. 12); a "
                      "force along it is resisted, by a whole line of torques (eqs. 15, 16). Fig. 8: a force off "
                      "this direction cannot be resisted.");
  ImGui::SameLine();
  if (ImGui::Button("along the zero axis of E_ẋ")) setNow(mag * E.xdot.minor.dir);
  mark("force.along_Exdot_zero");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Applies |f| along the short axis of E_ẋ, at once. The paper's Fig. 6: at the serial "
                      "singularity of Fig. 4 (chain A1B1P extended) P cannot move along the chain, and a force "
                      "that way is resisted with zero torques (S2f): τ ≈ 5·10⁻⁷ N·m at an exact singular "
                      "setpoint.");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("−f")) setNow(-applied);
  ImGui::SameLine();
  if (ImGui::Button("remove")) setNow(Vec2::Zero());
  mark("force.remove");
}

void App::drawSetpointStatics() {
  const Palette& pal = palette(opt_.theme);
  const SetpointPlace place = locateSetpoint(lab_.design(), lab_.setpoint(), lab_.branch().assembly);
  ImGui::Separator();
  if (place.source == SetpointSource::Free || !place.assemblable) {
    ImGui::TextDisabled("The setpoint is free (not on a locus): no statics at a singular setpoint to show.");
    return;
  }
  const ForwardSolutions fk = solveForward(lab_.design(), lab_.setpoint());
  int idx = 0;
  for (int i = 0; i < fk.count; ++i)
    if (fk.assembly[i] == lab_.branch().assembly) idx = i;
  Kinetostatics kin;
  computeKinetostatics(lab_.design(), fk.pose[idx], kin);
  const Vec2 f = lab_.force();
  StaticsResult st;
  solveStatics(kin, f, st);
  const bool serial = place.source == SetpointSource::Serial;
  ImGui::TextColored(col4(serial ? pal.serial : pal.parallel), "At the setpoint θd (exactly on the %s locus):",
                     kindWord(place.source));
  mark("jacobian.setpoint_statics");
  if (f.norm() == 0.0) {
    ImGui::TextDisabled("apply a force in the Control tab to see how θd resists it");
  } else if (st.result == StaticsCase::Unique) {
    ImGui::Text("f is resisted with τ = −Jᵀf = (%+.3e, %+.3e) N·m (eq. 4)", st.tau.x(), st.tau.y());
    if (serial && st.zeroTorqueForceDir.norm() > 0.0)
      ImGui::TextColored(col4(pal.textDim), "zero torque for f along (%+.4f, %+.4f) — the zero axis of E_ẋ (S2f)",
                         st.zeroTorqueForceDir.x(), st.zeroTorqueForceDir.y());
  } else if (st.result == StaticsCase::Line) {
    ImGui::TextColored(col4(pal.ok), "f is resisted by the torque line (eqs. 15, 16):");
    if (st.hasSlope) ImGui::Text("τ2 = %.4f·τ1 %+.4f N·m", st.slope, st.intercept);
    ImGui::Text("τ = (%+.4f, %+.4f) + s·(%+.4f, %+.4f) N·m", st.tau.x(), st.tau.y(), st.lineDir.x(), st.lineDir.y());
  } else {
    ImGui::TextColored(col4(pal.error), "f is not resisted with finite torques (eq. 8 inconsistent): residual %.3g",
                       st.residual);
  }
}

}  // namespace fivebar::ui
