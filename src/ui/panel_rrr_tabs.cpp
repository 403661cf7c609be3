// The 3-RRR's tabs of the control panel (issue 15) and the robot selector: Kinematics
// (forward / inverse, θ1..3 and x, y, φ as numbers, the assembly modes and the 8 working
// modes to pick from), Design (every A_i, c_i, l1_i, l2_i; an impossible design is refused
// with the reason and the last valid one stays), Jacobian (A, B, J, J_inv, det A, det B,
// the singular values with their units and how they change with L, the L slider, the
// classification, live statics), and one line for Dynamics and Control (issue 16).
// Widgets edit copies; the session validates and applies. Texts from the string table (rrr.*,
// shared words from kin.*); the session's and the core's messages through trText.
#include "ui/app.hpp"
#include "ui/grid.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

const char* signLabel(Sign s) { return s == Sign::Plus ? "+" : s == Sign::Minus ? "−" : "0"; }

// A Selectable's label fits the rest of the line (it does not wrap).
bool fitsLine(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x <= ImGui::GetContentRegionAvail().x;
}

constexpr float kLSliderMin = 0.005f;  // m
constexpr float kLSliderMax = 1.0f;    // m

// A 3×3 matrix with a title, "—" when undefined; the number of cells wider than their column.
int matrix3(const char* title, const rrr::Mat3* m, const char* missing) {
  textWrappedF("%s", title);
  if (!m) {
    textWrappedDisabledF("%s", missing);
    return 0;
  }
  constexpr const char* kEntryFormat = "%+.5f";
  constexpr float kLeastEm = 5.2f;  // "+0.12345" and room
  const float cw = numberColumnWidth(kEntryFormat, m->data(), 9, kLeastEm);
  Grid grid({cw, cw, cw});
  for (int i = 0; i < 3; ++i) {
    grid.nextRow();
    for (int j = 0; j < 3; ++j) {
      grid.column(j);
      ImGui::Text(kEntryFormat, (*m)(i, j));
    }
  }
  return grid.overflowed();
}

void sigmaText(const rrr::Vec3& s, int unbounded) {
  for (int i = 0; i < 3; ++i) {
    char buf[48];
    if (i < unbounded) std::snprintf(buf, sizeof buf, "  σ%d = ∞", i + 1);
    else std::snprintf(buf, sizeof buf, "  σ%d = %.5g", i + 1, s(i));
    if (i > 0) sameLineIfFits(ImGui::CalcTextSize(buf).x);
    ImGui::TextUnformatted(buf);
  }
}

}  // namespace

void App::drawRobotSelector() {
  int robot = lab_.robot() == Robot::Rrr ? 1 : 0;
  ImGui::AlignTextToFramePadding();  // level with the radio buttons (40 px high on touch)
  ImGui::TextUnformatted(tr("rrr.robot"));
  sameLineIfFits(checkboxWidth(tr("rrr.fivebar")));
  if (ImGui::RadioButton(trLabel("rrr.fivebar", "robot_fivebar").c_str(), &robot, 0)) lab_.setRobot(Robot::FiveBar);
  mark("robot.fivebar");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.fivebar_tip"));
  sameLineIfFits(checkboxWidth("3-RRR"));
  if (ImGui::RadioButton("3-RRR", &robot, 1)) lab_.setRobot(Robot::Rrr);
  mark("robot.rrr");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.rrr_tip"));
}

void App::drawRrrKinematicsTab() {
  int mode = lab_.mode() == KinematicsMode::Forward ? 0 : 1;
  ImGui::AlignTextToFramePadding();  // level with the radio buttons (40 px high on touch)
  ImGui::TextUnformatted(tr("kin.mode"));
  sameLineIfFits(checkboxWidth(tr("kin.forward")));
  if (ImGui::RadioButton(trLabel("kin.forward", "rrr_forward").c_str(), &mode, 0)) lab_.setMode(KinematicsMode::Forward);
  mark("mode.forward");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.forward_tip"));
  sameLineIfFits(checkboxWidth(tr("kin.inverse")));
  if (ImGui::RadioButton(trLabel("kin.inverse", "rrr_inverse").c_str(), &mode, 1)) lab_.setMode(KinematicsMode::Inverse);
  mark("mode.inverse");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.inverse_tip"));
  textWrappedDisabledF("%s", tr("rrr.drag_hint"));
  ImGui::Separator();
  const rrr::Pose& s = lab_.rrrPose();
  const double k = opt_.degrees ? 180.0 / kPi : 1.0;
  const char* u = opt_.degrees ? "°" : "rad";
  double t[3] = {s.q(0) * k, s.q(1) * k, s.q(2) * k};
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Forward);
  bool et = false;
  for (int i = 0; i < 3; ++i) {
    char label[32];  // "θ" is 2 bytes in UTF-8; %d of an int up to 11
    std::snprintf(label, sizeof label, "θ%d##rk", i + 1);
    et = numberField(label, t[i], "%.6f") || et;
    mark(std::string("rrr.theta") + std::to_string(i + 1));
    ImGui::SameLine();
    ImGui::Text("%s", u);
  }
  if (et) lab_.rrrMoveInputs(rrr::Vec3(t[0] / k, t[1] / k, t[2] / k));
  ImGui::EndDisabled();
  double x = s.x(0), y = s.x(1), phi = s.x(2) * k;
  ImGui::BeginDisabled(lab_.mode() != KinematicsMode::Inverse);
  const bool ex = numberField("x##rk", x, "%.6f");
  mark("rrr.x");
  ImGui::SameLine(); ImGui::TextUnformatted("m");
  const bool ey = numberField("y##rk", y, "%.6f");
  mark("rrr.y");
  ImGui::SameLine(); ImGui::TextUnformatted("m");
  const bool ep = numberField("φ##rk", phi, "%.6f");
  mark("rrr.phi");
  ImGui::SameLine(); ImGui::Text("%s", u);
  if (ex || ey || ep) lab_.rrrMovePose(rrr::Vec3(x, y, phi / k));
  ImGui::EndDisabled();
  ImGui::Separator();
  const rrr::Working& pl = lab_.rrrPoseLabels();
  const rrr::Working& w = lab_.rrrWorking();
  ImGui::Text(tr("rrr.working"), signLabel(pl[0]), signLabel(pl[1]), signLabel(pl[2]));
  mark("rrr.labels");
  helpMarker(tr("rrr.working_tip"));
  if (pl[0] == Sign::Zero || pl[1] == Sign::Zero || pl[2] == Sign::Zero)
    textWrappedDisabledF(tr("rrr.continuing"), signLabel(w[0]), signLabel(w[1]), signLabel(w[2]));
  if (lab_.mode() == KinematicsMode::Forward) {
    const rrr::ForwardSolutions& fk = lab_.rrrForward();
    ImGui::Text(tr("rrr.fk_count"), fk.count);
    for (int i = 0; i < fk.count; ++i) {
      char label[160];
      const rrr::Vec3& xx = fk.pose[i].x;
      const char* detSign = fk.detA[i] > 0 ? "> 0" : fk.detA[i] < 0 ? "< 0" : "= 0";
      std::snprintf(label, sizeof label, tr("rrr.fk_row"), i + 1, xx(0), xx(1), xx(2) * k, u, detSign, i);
      if (!fitsLine(label))  // a narrow panel: fewer digits, no units
        std::snprintf(label, sizeof label, tr("rrr.fk_row_short"), i + 1, xx(0), xx(1), xx(2) * k, detSign, i);
      const bool sel = i == lab_.rrrAssembly();
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectRrrAssembly(i);
      mark("rrr.fk" + std::to_string(i));
    }
  } else {
    const rrr::InverseSolutions& ik = lab_.rrrInverse();
    ImGui::Text(tr("rrr.ik_count"), ik.count);
    if (ik.count == 0) textWrappedDisabledF("%s", trText(rrr::describe(ik.reach)).c_str());
    for (int i = 0; i < ik.count; ++i) {
      char label[160];
      const rrr::Working& iw = ik.working[i];
      std::snprintf(label, sizeof label, "(%s, %s, %s):  θ = (%.3f, %.3f, %.3f) %s##rik%d", signLabel(iw[0]),
                    signLabel(iw[1]), signLabel(iw[2]), ik.pose[i].q(0) * k, ik.pose[i].q(1) * k, ik.pose[i].q(2) * k, u, i);
      if (!fitsLine(label))
        std::snprintf(label, sizeof label, "(%s, %s, %s): (%.2f, %.2f, %.2f)##rik%d", signLabel(iw[0]), signLabel(iw[1]),
                      signLabel(iw[2]), ik.pose[i].q(0) * k, ik.pose[i].q(1) * k, ik.pose[i].q(2) * k, i);
      bool sel = true;
      for (int j = 0; j < 3; ++j) sel = sel && (iw[j] == Sign::Zero || iw[j] == w[j]);
      if (ImGui::Selectable(label, sel) && !sel) {
        rrr::Working pick = iw;
        for (int j = 0; j < 3; ++j)
          if (pick[j] == Sign::Zero) pick[j] = w[j];
        lab_.selectRrrWorking(pick);
      }
      mark("rrr.ik" + std::to_string(i));
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted(tr("kin.show"));
  sameLineIfFits(checkboxWidth(tr("kin.show_ellipses")));
  ImGui::Checkbox(trLabel("kin.show_ellipses", "rrr_ellipses").c_str(), &opt_.showEllipses);
  sameLineIfFits(checkboxWidth(tr("rrr.show_curves")));
  ImGui::Checkbox(trLabel("rrr.show_curves", "rrr_curves").c_str(), &opt_.showLoci);
  sameLineIfFits(checkboxWidth(tr("kin.show_ghosts")));
  ImGui::Checkbox(trLabel("kin.show_ghosts", "rrr_ghosts").c_str(), &opt_.showGhosts);
  float sx = static_cast<float>(opt_.ellipseScaleX), sq = static_cast<float>(opt_.ellipseScaleQ);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat(trLabel("kin.size_xy", "rrr_size_xy").c_str(), &sx, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleX = sx;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat(trLabel("kin.size_q", "rrr_size_q").c_str(), &sq, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic))
    opt_.ellipseScaleQ = sq;
}

void App::drawRrrDesignTab() {
  rrr::Design d = lab_.rrrDesign();
  bool changed = false;
  textWrappedF("%s", tr("rrr.design_intro"));
  for (std::size_t i = 0; i < 3; ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text(tr("rrr.leg"), i + 1);
    double ax = d.base[i].x(), ay = d.base[i].y(), cx = d.platform[i].x(), cy = d.platform[i].y();
    double l1 = d.l1[i], l2 = d.l2[i];
    const bool e0 = numberField("A x", ax, "%.5f", 5.5f);
    mark("rrr.design.A" + std::to_string(i + 1) + "x");
    ImGui::SameLine();
    const bool e1 = numberField("A y", ay, "%.5f", 5.5f);
    const bool e2 = numberField("c x", cx, "%.5f", 5.5f);
    ImGui::SameLine();
    const bool e3 = numberField("c y", cy, "%.5f", 5.5f);
    const bool e4 = numberField("l1", l1, "%.5f", 5.5f);
    mark("rrr.design.l1_" + std::to_string(i + 1));
    ImGui::SameLine();
    const bool e5 = numberField("l2", l2, "%.5f", 5.5f);
    mark("rrr.design.l2_" + std::to_string(i + 1));
    if (e0 || e1 || e2 || e3 || e4 || e5) {
      d.base[i] = Vec2(ax, ay);
      d.platform[i] = Vec2(cx, cy);
      d.l1[i] = l1;
      d.l2[i] = l2;
      changed = true;
    }
    ImGui::PopID();
  }
  if (changed && lab_.setRrrDesign(d)) rrrMechFitted_ = false;
  if (ImGui::Button(trLabel("rrr.design_reset", "rrr_design_reset").c_str())) {
    lab_.resetRrrDesign();
    rrrMechFitted_ = false;
  }
  mark("rrr.design.reset");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.design_reset_tip"));
  char radius[96];
  std::snprintf(radius, sizeof radius, tr("rrr.circumradius"), rrr::platformCircumradius(lab_.rrrDesign()));
  sameLineIfFits(ImGui::CalcTextSize(radius).x);
  ImGui::TextDisabled("%s", radius);
  const Message* m = lab_.lastMessage();
  if (m && m->severity == Severity::Error && m->text.rfind("design not applied", 0) == 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(palette(opt_.theme).error));
    textWrappedF("%s", trText(m->text).c_str());
    ImGui::PopStyleColor();
  }
}

void App::drawRrrJacobianTab() {
  const Palette& pal = palette(opt_.theme);
  const rrr::Kinetostatics& K = lab_.rrrKinetostatics();
  const SingularityKind kind = K.h.kind;
  const ImU32 kindCol = kind == SingularityKind::Regular ? pal.ok : kind == SingularityKind::Parallel ? pal.parallel : pal.serial;
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kindCol), tr("jac.configuration"), classificationText(kind), "");
  mark("rrr.classification");
  ImGui::Text("det A %+.4e m⁴/rad", K.m.detA);
  sameLineIfFits(ImGui::CalcTextSize("det B +0.0000e+00 m⁶/rad³").x + ImGui::GetFontSize());
  ImGui::Text("det B %+.4e m⁶/rad³", K.m.detB);
  textWrappedF(tr("rrr.proximity"), K.h.parallelProximity, K.h.serialProximity);
  // L
  ImGui::Separator();
  float L = static_cast<float>(lab_.rrrL());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11);
  if (ImGui::SliderFloat("L [m]###rrrL", &L, kLSliderMin, kLSliderMax, "%.4f", ImGuiSliderFlags_Logarithmic))
    lab_.setCharacteristicLength(static_cast<double>(L));
  mark("rrr.L");
  helpMarker(tr("rrr.L_tip"));
  sameLineIfFits(smallButtonWidth(tr("rrr.L_reset")));
  if (smallButton(trLabel("rrr.L_reset", "rrrL_reset").c_str())) lab_.resetCharacteristicLength();
  mark("rrr.L.reset");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.L_reset_tip"));
  ImGui::Text("det A_h = det A / L = %+.4e m³", K.detAh);
  textWrappedF("%s", tr("rrr.sigma_title"));
  sigmaText(K.sigma, K.sigmaUnbounded);
  mark("rrr.sigma");
  if (K.sigmaUnbounded == 0 && K.sigma(2) > 0.0) ImGui::Text(tr("rrr.condition"), K.sigma(0) / K.sigma(2));
  else ImGui::TextDisabled("%s", tr("rrr.condition_inf"));
  ImGui::TextUnformatted(tr("rrr.sigma_L"));
  {
    const float cw = ImGui::CalcTextSize("-0.0000e-00").x;  // the widest "%.4g"
    Grid grid({cw, cw, cw, cw});
    grid.nextRow();
    grid.column(0); ImGui::TextUnformatted("L [m]");
    grid.column(1); ImGui::TextUnformatted("σ1");
    grid.column(2); ImGui::TextUnformatted("σ2");
    grid.column(3); ImGui::TextUnformatted("σ3");
    for (std::size_t i = 0; i < Session::kRrrLScan.size(); ++i) {
      grid.nextRow();
      grid.column(0);
      ImGui::Text("%.4g", Session::kRrrLScan[i] * K.L);
      for (int j = 0; j < 3; ++j) {
        grid.column(j + 1);
        const double v = lab_.rrrSigmaScan()[i](j);
        if (j < K.sigmaUnbounded) ImGui::TextUnformatted("∞");
        else ImGui::Text("%.4g", v);
      }
    }
    countGridOverflow(grid.overflowed(), "sigma L");
  }
  textWrappedDisabledF("%s", tr("rrr.sigma_monotone"));
  // matrices
  ImGui::Separator();
  int over = matrix3(tr("rrr.matrix_a"), &K.m.A, "");  // one statement each: drawn in this order
  over += matrix3(tr("rrr.matrix_b"), &K.m.B, "");
  over += matrix3(tr("rrr.matrix_j"), K.J ? &*K.J : nullptr, tr("rrr.no_j"));
  over += matrix3("J_inv = −B⁻¹A", K.Jinv ? &*K.Jinv : nullptr, tr("rrr.no_jinv"));
  countGridOverflow(over, "3-RRR matrices");
  // L-free answer
  ImGui::Separator();
  const rrr::TranslationalEllipses& T = lab_.rrrTranslational();
  textWrappedF("%s", tr("rrr.without_L"));
  if (T.velocityDefined)
    textWrappedF(tr("rrr.ev_axes"), T.velocity.major.length, T.velocity.minor.length);
  else
    ImGui::TextDisabled("%s", tr("rrr.ev_undefined"));
  if (T.forceDefined)
    textWrappedF(tr("rrr.ef_axes"), T.force.major.length, T.force.minor.length);
  else
    ImGui::TextDisabled("%s", tr("rrr.ef_undefined"));
  // statics
  ImGui::Separator();
  ImGui::TextUnformatted(tr("rrr.statics"));
  rrr::Vec3 w = lab_.rrrSimState().wrench;  // the run's (the document's at t = 0), as the statics use
  double fx = w(0), fy = w(1), mz = w(2);
  const float fieldW = ImGui::GetFontSize() * 5.0f + ImGui::GetStyle().ItemInnerSpacing.x;
  const bool a = numberField("f_x N##rw", fx, "%.4g", 5.0f);
  mark("rrr.wrench.fx");
  sameLineIfFits(fieldW + ImGui::CalcTextSize("f_y N").x);
  const bool b = numberField("f_y N##rw", fy, "%.4g", 5.0f);
  mark("rrr.wrench.fy");
  sameLineIfFits(fieldW + ImGui::CalcTextSize("m_z N·m").x);
  const bool c = numberField("m_z N·m##rw", mz, "%.4g", 5.0f);
  mark("rrr.wrench.mz");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.wrench_tip"));
  if (a || b || c) lab_.setRrrWrench(rrr::Vec3(fx, fy, mz));
  const rrr::Statics& st = lab_.rrrStatics();
  if (!st.parallel) {
    textWrappedF(tr("rrr.tau_balances"), st.s.tau(0), st.s.tau(1), st.s.tau(2));
  } else {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.parallel), tr("rrr.parallel_rank"), st.rankA);
    if (st.concurrent)
      textWrappedF(tr("rrr.resisted_centre"), st.centre.x(), st.centre.y());
    else
      textWrappedF(tr("rrr.resisted_dir"), st.forceDir.x(), st.forceDir.y());
    if (st.s.result == StaticsCase::NotResistible) {
      textWrappedColoredF(pal.error, tr("rrr.not_resisted"), st.work);
    } else {
      textWrappedF(tr("rrr.tau_line"), st.s.tau(0), st.s.tau(1), st.s.tau(2), st.s.basis(0, 0), st.s.basis(1, 0),
                   st.s.basis(2, 0));
      textWrappedDisabledF("%s", tr("rrr.tau_line_note"));
    }
  }
  mark("rrr.statics");
}

}  // namespace fivebar::ui
