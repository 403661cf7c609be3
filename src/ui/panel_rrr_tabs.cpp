// The 3-RRR's tabs of the control panel (issue 15) and the robot selector: Kinematics
// (forward / inverse, θ1..3 and x, y, φ as numbers, the assembly modes and the 8 working
// modes to pick from), Design (every A_i, c_i, l1_i, l2_i; an impossible design is refused
// with the reason and the last valid one stays), Jacobian (A, B, J, J_inv, det A, det B,
// the singular values with their units and how they change with L, the L slider, the
// classification, live statics), and one line for Dynamics and Control (issue 16).
// Widgets edit copies; the session validates and applies. Every visible text of this file is
// a plain English literal (the string table of issue 12 takes them at merge).
#include "ui/app.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

const char* signLabel(Sign s) { return s == Sign::Plus ? "+" : s == Sign::Minus ? "−" : "0"; }

constexpr float kLSliderMin = 0.005f;  // m
constexpr float kLSliderMax = 1.0f;    // m

// A 3×3 matrix with a title, "—" when undefined.
void matrix3(const char* id, const char* title, const rrr::Mat3* m, const char* missing) {
  ImGui::TextUnformatted(title);
  if (!m) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", missing);
    return;
  }
  const float cw = ImGui::GetFontSize() * 5.2f;
  if (!ImGui::BeginTable(id, 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoHostExtendX)) return;
  for (int c = 0; c < 3; ++c) ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthFixed, cw);
  for (int i = 0; i < 3; ++i) {
    ImGui::TableNextRow();
    for (int j = 0; j < 3; ++j) {
      ImGui::TableSetColumnIndex(j);
      ImGui::Text("%+.5f", (*m)(i, j));
    }
  }
  ImGui::EndTable();
}

void sigmaText(const rrr::Vec3& s, int unbounded) {
  for (int i = 0; i < 3; ++i) {
    if (i < unbounded) ImGui::Text("  σ%d = ∞", i + 1);
    else ImGui::Text("  σ%d = %.5g", i + 1, s(i));
    if (i < 2) ImGui::SameLine();
  }
}

}  // namespace

void App::drawRobotSelector() {
  int robot = lab_.robot() == Robot::Rrr ? 1 : 0;
  ImGui::TextUnformatted("Robot");
  ImGui::SameLine();
  if (ImGui::RadioButton("five-bar", &robot, 0)) lab_.setRobot(Robot::FiveBar);
  mark("robot.fivebar");
  ImGui::SameLine();
  if (ImGui::RadioButton("3-RRR", &robot, 1)) lab_.setRobot(Robot::Rrr);
  mark("robot.rrr");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The planar 3-RRR: the platform translates and rotates (x, y, φ), which mixes m with rad");
}

void App::drawRrrNoDynamics() { ImGui::TextWrapped("%s", kRrrNoDynamicsNote); }

void App::drawRrrKinematicsTab() {
  int mode = lab_.mode() == KinematicsMode::Forward ? 0 : 1;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine();
  if (ImGui::RadioButton("forward", &mode, 0)) lab_.setMode(KinematicsMode::Forward);
  mark("mode.forward");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Forward kinematics: set θ1, θ2, θ3 (drag a leg's first bar); the platform follows");
  ImGui::SameLine();
  if (ImGui::RadioButton("inverse", &mode, 1)) lab_.setMode(KinematicsMode::Inverse);
  mark("mode.inverse");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Inverse kinematics: set the pose (x, y, φ); the inputs follow");
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Drag the platform to move it, its round handle or the wheel over it to turn it.");
  ImGui::PopStyleColor();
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
  ImGui::Text("Working modes (%s, %s, %s)", signLabel(pl[0]), signLabel(pl[1]), signLabel(pl[2]));
  mark("rrr.labels");
  helpMarker("Working mode of leg i: + when cross(B_i − A_i, C_i − B_i) > 0, − when < 0, 0 on its serial "
             "singularity (the leg stretched or folded); the 8 solutions of the inverse kinematics. The "
             "forward kinematics has up to 6 assembly modes (the platform's poses for the same θ).");
  if (pl[0] == Sign::Zero || pl[1] == Sign::Zero || pl[2] == Sign::Zero)
    ImGui::TextDisabled("0 = on a serial singularity; continuing on (%s, %s, %s)", signLabel(w[0]), signLabel(w[1]),
                        signLabel(w[2]));
  if (lab_.mode() == KinematicsMode::Forward) {
    const rrr::ForwardSolutions& fk = lab_.rrrForward();
    ImGui::Text("Assembly modes for these θ: %d", fk.count);
    for (int i = 0; i < fk.count; ++i) {
      char label[160];
      const rrr::Vec3& xx = fk.pose[i].x;
      std::snprintf(label, sizeof label, "mode %d: (%.4f, %.4f) m, φ %.4f %s, det A %s##rfk%d", i + 1, xx(0), xx(1),
                    xx(2) * k, u, fk.detA[i] > 0 ? "> 0" : fk.detA[i] < 0 ? "< 0" : "= 0", i);
      const bool sel = i == lab_.rrrAssembly();
      if (ImGui::Selectable(label, sel) && !sel) lab_.selectRrrAssembly(i);
      mark("rrr.fk" + std::to_string(i));
    }
  } else {
    const rrr::InverseSolutions& ik = lab_.rrrInverse();
    ImGui::Text("Working modes for this pose: %d", ik.count);
    if (ik.count == 0) ImGui::TextDisabled("%s", rrr::describe(ik.reach).c_str());
    for (int i = 0; i < ik.count; ++i) {
      char label[160];
      const rrr::Working& iw = ik.working[i];
      std::snprintf(label, sizeof label, "(%s, %s, %s):  θ = (%.3f, %.3f, %.3f) %s##rik%d", signLabel(iw[0]),
                    signLabel(iw[1]), signLabel(iw[2]), ik.pose[i].q(0) * k, ik.pose[i].q(1) * k, ik.pose[i].q(2) * k, u, i);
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
  ImGui::TextUnformatted("Show");
  ImGui::Checkbox("ellipses", &opt_.showEllipses); ImGui::SameLine();
  ImGui::Checkbox("curves", &opt_.showLoci); ImGui::SameLine();
  ImGui::Checkbox("other solutions", &opt_.showGhosts);
  float sx = static_cast<float>(opt_.ellipseScaleX), sq = static_cast<float>(opt_.ellipseScaleQ);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat("ellipse size (x, y)", &sx, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic)) opt_.ellipseScaleX = sx;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  if (ImGui::SliderFloat("ellipse size (θ1, θ2)", &sq, 0.1f, 10.0f, "%.2f×", ImGuiSliderFlags_Logarithmic)) opt_.ellipseScaleQ = sq;
}

void App::drawRrrDesignTab() {
  rrr::Design d = lab_.rrrDesign();
  bool changed = false;
  ImGui::TextWrapped("Leg i: base joint A_i, bars l1_i = |A_iB_i| and l2_i = |B_iC_i|, platform joint c_i "
                     "(in the platform frame). All in m.");
  for (std::size_t i = 0; i < 3; ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("Leg %zu", i + 1);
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
  if (ImGui::Button("Default design##rrr")) {
    lab_.resetRrrDesign();
    rrrMechFitted_ = false;
  }
  mark("rrr.design.reset");
  ImGui::SameLine();
  ImGui::TextDisabled("platform circumradius %.4g m", rrr::platformCircumradius(lab_.rrrDesign()));
  const Message* m = lab_.lastMessage();
  if (m && m->severity == Severity::Error && m->text.rfind("design not applied", 0) == 0)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette(opt_.theme).error), "%s", m->text.c_str());
}

void App::drawRrrJacobianTab() {
  const Palette& pal = palette(opt_.theme);
  const rrr::Kinetostatics& K = lab_.rrrKinetostatics();
  const SingularityKind kind = K.h.kind;
  const ImU32 kindCol = kind == SingularityKind::Regular ? pal.ok : kind == SingularityKind::Parallel ? pal.parallel : pal.serial;
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kindCol), "Configuration: %s", singularityName(kind));
  mark("rrr.classification");
  ImGui::Text("det A %+.4e m⁴/rad   det B %+.4e m⁶/rad³", K.m.detA, K.m.detB);
  ImGui::TextWrapped("proximity: parallel %.3g (σmin/σmax of A_h, depends on L), serial %.3g", K.h.parallelProximity,
                     K.h.serialProximity);
  // L
  ImGui::Separator();
  float L = static_cast<float>(lab_.rrrL());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11);
  if (ImGui::SliderFloat("L [m]##rrrL", &L, kLSliderMin, kLSliderMax, "%.4f", ImGuiSliderFlags_Logarithmic))
    lab_.setCharacteristicLength(static_cast<double>(L));
  mark("rrr.L");
  helpMarker("The characteristic length L mixes the units: φ̇ → L·φ̇ (m/s) and m_z → m_z / L (N), so that "
             "A_h = A·diag(1, 1, 1/L) has one unit and its singular values can be compared. det A_h = det A / L: "
             "where det A = 0 does not depend on L; the ellipsoids, the condition number and every "
             "\"distance to a singularity\" do.");
  ImGui::SameLine();
  if (ImGui::SmallButton("circumradius##rrrL")) lab_.resetCharacteristicLength();
  mark("rrr.L.reset");
  ImGui::Text("det A_h = det A / L = %+.4e m³", K.detAh);
  ImGui::TextWrapped("Singular values of J_h = diag(1, 1, L)·J, in m/rad (m/s per rad/s):");
  sigmaText(K.sigma, K.sigmaUnbounded);
  mark("rrr.sigma");
  if (K.sigmaUnbounded == 0 && K.sigma(2) > 0.0) ImGui::Text("  condition number σ1/σ3 = %.4g", K.sigma(0) / K.sigma(2));
  else ImGui::TextDisabled("  condition number: ∞ (singular)");
  ImGui::TextUnformatted("…and how they change with L:");
  if (ImGui::BeginTable("##sigmaL", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoHostExtendX)) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0); ImGui::TextUnformatted("L [m]");
    ImGui::TableSetColumnIndex(1); ImGui::TextUnformatted("σ1");
    ImGui::TableSetColumnIndex(2); ImGui::TextUnformatted("σ2");
    ImGui::TableSetColumnIndex(3); ImGui::TextUnformatted("σ3");
    for (std::size_t i = 0; i < Session::kRrrLScan.size(); ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%.4g", Session::kRrrLScan[i] * K.L);
      for (int j = 0; j < 3; ++j) {
        ImGui::TableSetColumnIndex(j + 1);
        const double v = lab_.rrrSigmaScan()[i](j);
        if (j < K.sigmaUnbounded) ImGui::TextUnformatted("∞");
        else ImGui::Text("%.4g", v);
      }
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("σ_i are non-decreasing in L; σ1·σ2·σ3 = L·|det J|.");
  // matrices
  ImGui::Separator();
  matrix3("##rA", "A = ∂C/∂x (columns m, m, m²/rad)", &K.m.A, "");
  matrix3("##rB", "B = ∂C/∂θ (m²/rad)", &K.m.B, "");
  matrix3("##rJ", "J = −A⁻¹B (rows m/rad, m/rad, rad/rad)", K.J ? &*K.J : nullptr, "undefined: det A = 0 (parallel)");
  matrix3("##rJi", "J_inv = −B⁻¹A", K.Jinv ? &*K.Jinv : nullptr, "undefined: det B = 0 (serial)");
  // L-free answer
  ImGui::Separator();
  const rrr::TranslationalEllipses& T = lab_.rrrTranslational();
  ImGui::TextUnformatted("Without L: translation at fixed orientation");
  if (T.velocityDefined)
    ImGui::Text("  E_v semi-axes %.4g, %.4g m/s per rad/s", T.velocity.major.length, T.velocity.minor.length);
  else
    ImGui::TextDisabled("  E_v undefined (serial)");
  if (T.forceDefined)
    ImGui::Text("  E_f semi-axes %.4g, %.4g N per N·m", T.force.major.length, T.force.minor.length);
  else
    ImGui::TextDisabled("  E_f undefined (parallel)");
  // statics
  ImGui::Separator();
  ImGui::TextUnformatted("Statics: wrench at p");
  rrr::Vec3 w = lab_.rrrSetup().wrench;
  double fx = w(0), fy = w(1), mz = w(2);
  const bool a = numberField("f_x N##rw", fx, "%.4g", 5.0f);
  mark("rrr.wrench.fx");
  ImGui::SameLine();
  const bool b = numberField("f_y N##rw", fy, "%.4g", 5.0f);
  ImGui::SameLine();
  const bool c = numberField("m_z N·m##rw", mz, "%.4g", 5.0f);
  if (a || b || c) lab_.setRrrWrench(rrr::Vec3(fx, fy, mz));
  const rrr::Statics& st = lab_.rrrStatics();
  if (!st.parallel) {
    ImGui::Text("τ = (%.4g, %.4g, %.4g) N·m balances it", st.s.tau(0), st.s.tau(1), st.s.tau(2));
  } else {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.parallel), "Parallel singularity (rank A = %d):", st.rankA);
    if (st.concurrent)
      ImGui::TextWrapped("resisted: the wrenches whose force line passes through the instant centre O = (%.4f, %.4f) m, "
                         "where the three distal bars meet", st.centre.x(), st.centre.y());
    else
      ImGui::TextWrapped("resisted: the forces along (%.3f, %.3f) (perpendicular to the free translation)",
                         st.forceDir.x(), st.forceDir.y());
    if (st.s.result == StaticsCase::NotResistible) {
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.error), "this wrench is NOT resisted: it works on the free twist (%.3g)",
                         st.work);
    } else {
      ImGui::Text("resisted by τ = (%.4g, %.4g, %.4g) N·m + s·(%.3f, %.3f, %.3f)", st.s.tau(0), st.s.tau(1), st.s.tau(2),
                  st.s.basis(0, 0), st.s.basis(1, 0), st.s.basis(2, 0));
      ImGui::TextDisabled("a whole line of torques (any s): the inputs can push against each other");
    }
  }
  mark("rrr.statics");
}

}  // namespace fivebar::ui
