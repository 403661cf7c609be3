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
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {
ImVec4 col4(ImU32 c) { return ImGui::ColorConvertU32ToFloat4(c); }
// The shown word (messages are posted in English: the status line translates them).
const char* kindText(SetpointSource s) { return tr(s == SetpointSource::Serial ? "word.serial" : "word.parallel"); }
void wrappedColored(ImU32 c, const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, col4(c));
  textWrappedF("%s", text);
  ImGui::PopStyleColor();
}
}  // namespace

void App::drawSetpointEntry() {
  const Palette& pal = palette(opt_.theme);
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const Vec2 sp = lab_.setpoint();
  const SetpointPlace place = locateSetpoint(lab_.design(), sp, lab_.branch().assembly);
  textWrappedF("%s", tr("sp.title"));
  double t1 = sp.x() * k, t2 = sp.y() * k;
  const bool e1 = numberField("θ1d##c", t1, "%.6f");
  mark("setpoint.theta1");
  sameLineIfFits(numberFieldWidth("θ2d##c"));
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
        std::snprintf(buf, sizeof buf,
                      place.source == SetpointSource::Serial
                          ? "setpoint not applied: the serial locus branch does not reach θ1d = %.6g %s"
                          : "setpoint not applied: the parallel locus branch does not reach θ1d = %.6g %s",
                      t1, opt_.degrees ? "°" : "rad");
        lab_.post(buf, Severity::Warning);
        ok = false;
      }
    } else if (e2) {
      opt_.keepOnLocus = false;  // a typed θ2d is the student's own: a free setpoint
    }
    if (ok && lab_.setSetpoint(next) && e1 && opt_.keepOnLocus) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    place.source == SetpointSource::Serial ? "setpoint kept on the serial locus: θ2d = %.10g %s solved for θ1d"
                                                           : "setpoint kept on the parallel locus: θ2d = %.10g %s solved for θ1d",
                    next.y() * k, opt_.degrees ? "°" : "rad");
      lab_.post(buf);
    }
  }
  ImGui::BeginDisabled(place.source == SetpointSource::Free && !opt_.keepOnLocus);
  ImGui::Checkbox(trLabel("sp.keep", "keep").c_str(), &opt_.keepOnLocus);
  mark("setpoint.keep_on_locus");
  ImGui::EndDisabled();
  helpMarker(tr("sp.keep_tip"));
  sameLineIfFits(checkboxWidth(tr("sp.snap")) + helpMarkerWidth() + 2.0f * ImGui::GetStyle().ItemSpacing.x);
  ImGui::Checkbox(trLabel("sp.snap", "snap").c_str(), &opt_.snapSetpoint);
  helpMarker(tr("sp.snap_tip"));
  char buf[256];
  if (place.source == SetpointSource::Free) {
    std::snprintf(buf, sizeof buf, tr("sp.free"), std::fabs(place.offset));
    wrappedColored(pal.textDim, buf);
  } else {
    const bool serial = place.source == SetpointSource::Serial;
    std::snprintf(buf, sizeof buf, tr("sp.on_locus"), kindText(place.source), serial ? "det B" : "det A",
                  serial ? place.detB : place.detA);
    wrappedColored(serial ? pal.serial : pal.parallel, buf);
    wrappedColored(pal.textDim, tr(serial ? "sp.fig6" : "sp.fig78"));
  }
}

void App::drawForceEntry() {
  const Palette& pal = palette(opt_.theme);
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  ImGui::TextUnformatted(tr("force.title"));
  sameLineIfFits(checkboxWidth(tr("force.polar")));
  ImGui::Checkbox(trLabel("force.polar", "polar").c_str(), &opt_.forcePolar);
  const Vec2 applied = lab_.force();
  if (!forceDraftEdited_) forceDraft_ = applied;
  Vec2 f = forceDraft_;
  bool committed = false;
  if (opt_.forcePolar) {
    double mag = f.norm(), ang = std::atan2(f.y(), f.x()) * k;
    const bool em = numberField("|f| [N]", mag, "%.6g");
    mark("force.magnitude");
    mark("field.f_magnitude");
    ImGui::SameLine();
    const bool ea = numberField(trLabel(opt_.degrees ? "force.angle_deg" : "force.angle_rad", "angle").c_str(), ang, "%.6g");
    mark("force.angle");
    mark("field.f_angle");
    if (em || ea) { f = mag * unit(ang / k); committed = true; }
  } else {
    committed |= numberField("fx [N]", f.x(), "%.6g");
    mark("force.fx");
    mark("field.fx");
    ImGui::SameLine();
    committed |= numberField("fy [N]", f.y(), "%.6g");
    mark("force.fy");
    mark("field.fy");
  }
  bool apply = false;
  if (committed) {
    forceDraft_ = f;
    forceDraftEdited_ = forceDraft_ != applied;
    apply = forceDraftEdited_ && enterPressed();  // Enter in a field applies the whole draft
  }
  ImGui::BeginDisabled(!forceDraftEdited_);
  if (ImGui::Button(trLabel("force.apply", "apply").c_str())) apply = true;
  mark("force.apply");
  ImGui::SameLine();
  if (ImGui::Button(trLabel("force.revert", "revert").c_str())) forceDraftEdited_ = false;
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
    char draft[96];
    std::snprintf(draft, sizeof draft, tr("force.not_applied"), forceDraft_.x(), forceDraft_.y());
    sameLineIfFits(ImGui::CalcTextSize(draft).x);
    ImGui::TextColored(col4(pal.warning), "%s", draft);
  }
  const double mag = applied.norm() > 0.0 ? applied.norm() : forceDraft_.norm() > 0.0 ? forceDraft_.norm() : 10.0;
  const Ellipses& E = lab_.ellipses();
  auto setNow = [&](const Vec2& v) { if (lab_.setForce(v)) forceDraftEdited_ = false; };
  ImGui::BeginDisabled(!E.defined);
  const float pad = 2.0f * ImGui::GetStyle().FramePadding.x;
  if (ImGui::Button(trLabel("force.along_f", "along_f").c_str())) setNow(mag * E.f.major.dir);
  mark("force.along_Ef");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("force.along_f_tip"));
  sameLineIfFits(ImGui::CalcTextSize(tr("force.along_xdot")).x + pad);
  if (ImGui::Button(trLabel("force.along_xdot", "along_xdot").c_str())) setNow(mag * E.xdot.minor.dir);
  mark("force.along_Exdot_zero");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("force.along_xdot_tip"));
  ImGui::EndDisabled();
  sameLineIfFits(ImGui::CalcTextSize("−f").x + pad);
  if (ImGui::Button("−f")) setNow(-applied);
  sameLineIfFits(ImGui::CalcTextSize(tr("force.remove")).x + pad);
  if (ImGui::Button(trLabel("force.remove", "remove").c_str())) setNow(Vec2::Zero());
  mark("force.remove");
}

void App::drawSetpointStatics() {
  const Palette& pal = palette(opt_.theme);
  const SetpointPlace place = locateSetpoint(lab_.design(), lab_.setpoint(), lab_.branch().assembly);
  ImGui::Separator();
  if (place.source == SetpointSource::Free || !place.assemblable) {
    wrappedColored(ImGui::GetColorU32(ImGuiCol_TextDisabled), tr("sps.free"));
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
  char buf[256];
  std::snprintf(buf, sizeof buf, tr("sps.title"), kindText(place.source));
  wrappedColored(serial ? pal.serial : pal.parallel, buf);
  mark("jacobian.setpoint_statics");
  if (f.norm() == 0.0) {
    wrappedColored(ImGui::GetColorU32(ImGuiCol_TextDisabled), tr("sps.no_force"));
  } else if (st.result == StaticsCase::Unique) {
    std::snprintf(buf, sizeof buf, tr("sps.unique"), st.tau.x(), st.tau.y());
    wrappedColored(ImGui::GetColorU32(ImGuiCol_Text), buf);
    if (serial && st.zeroTorqueForceDir.norm() > 0.0) {
      std::snprintf(buf, sizeof buf, tr("sps.zero_torque"), st.zeroTorqueForceDir.x(), st.zeroTorqueForceDir.y());
      wrappedColored(pal.textDim, buf);
    }
  } else if (st.result == StaticsCase::Line) {
    wrappedColored(pal.ok, tr("sps.line"));
    if (st.hasSlope) textWrappedF("τ2 = %.4f·τ1 %+.4f N·m", st.slope, st.intercept);
    textWrappedF("τ = (%+.4f, %+.4f) + s·(%+.4f, %+.4f) N·m", st.tau.x(), st.tau.y(), st.lineDir.x(), st.lineDir.y());
  } else {
    std::snprintf(buf, sizeof buf, tr("sps.not_resisted"), st.residual);
    wrappedColored(pal.error, buf);
  }
}

}  // namespace fivebar::ui
