// The 3-RRR's two plane panels (issue 15):
// Mechanism panel, (x, y) plane: the constant-orientation workspace at the current φ — its
// serial curves (red, solid: a leg stretched or folded) and parallel curves (blue, dashed:
// det A = 0; the current working modes strong, the other seven faint) — the base, the legs,
// the platform triangle and its rotation handle, the other solutions, and at p the
// ellipsoids seen in the plane: the L-homogenised E_ẋ and E_f as projections (solid) and
// sections (dotted) with the third semi-axis as a number, beside the L-free translational
// ellipses at fixed orientation. Drag the platform (translate), the handle or the wheel over
// the platform (rotate), or in forward mode a leg's input bar; a drag that would leave the
// reachable set stops at its edge and the status line says why.
// Joint panel: the slice (θ1, θ2) at the current θ3 with the ROBOT point, E_q̇ and E_τ
// projected on it; drag ROBOT (forward mode) to move θ1, θ2 with θ3 kept. In the Control tab a
// click sets the setpoint θd = (θ1, θ2, θ3 of the robot), on a curve's exact vertex when the
// click is near one (rrr_wrench_helpers.hpp); θd is a cross here and a ghost robot (its
// assembly nearest the robot) in the mechanism panel, with the wrench being typed as a dashed arrow.
// Texts from the string table (rrr.*); the numbers' lines at the top wrap to the panel's width,
// and the legend (App::drawLegend) takes a corner free of the joints, p, the handle, ROBOT and
// those lines.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/interaction.hpp"
#include "ui/rrr_interaction.hpp"
#include "ui/rrr_wrench_helpers.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fivebar::ui {

namespace {

// Display scales (world units per ellipse unit), about the size of a bar at the default design.
constexpr double kRrrXdotToMetres = 0.5;   // m per (m/s per rad/s)
constexpr double kRrrFToMetres = 0.004;    // m per (N per N·m)
constexpr double kRrrQdotToRad = 0.04;     // rad per (rad/s per m/s)
constexpr double kRrrTauToRad = 4.0;       // rad per (N·m per N)
constexpr double kRrrWrenchMetresPerNewton = 0.01;
constexpr double kRrrMaxArrowMetres = 0.15;
constexpr double kRrrSetpointShownRad = 1e-6;  // the setpoint ghost shows once θd differs from θ by this
constexpr float kRrrInfoMaxShare = 0.25f;      // of the panel's height: a taller info block folds

ImU32 faint(ImU32 c, unsigned alpha) { return (c & 0x00FFFFFFu) | (alpha << 24); }

// `text` drawn from `at` in lines no wider than `maxW` px (broken between words); returns the
// height it took (with `c` null: only measured). A word longer than a line stays whole.
float drawWrappedLabel(const Canvas* c, Vec2 at, ImU32 col, const std::string& text, float maxW) {
  const float lineH = ImGui::GetTextLineHeight();
  float y = 0.0f;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i + 1);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);  // with its leading space, but the first
    const std::string next = line + (line.empty() && word[0] == ' ' ? word.substr(1) : word);
    if (!line.empty() && ImGui::CalcTextSize(next.c_str()).x > maxW) {
      if (c) drawLabel(*c, at + Vec2(0, y), col, line.c_str(), LabelPlace::Fixed);
      y += lineH;
      line = word[0] == ' ' ? word.substr(1) : word;
    } else {
      line = next;
    }
    i = j;
  }
  if (!line.empty()) {
    if (c) drawLabel(*c, at + Vec2(0, y), col, line.c_str(), LabelPlace::Fixed);
    y += lineH;
  }
  return y;
}

bool sameWorking(const rrr::Working& a, const rrr::Working& b) {
  for (int i = 0; i < 3; ++i)
    if (!(a[i] == Sign::Zero || b[i] == Sign::Zero || a[i] == b[i])) return false;
  return true;
}

void drawRrrRobot(const Canvas& c, const rrr::Design& d, const rrr::Pose& s, ImU32 link, ImU32 joint, ImU32 outline,
                  ImU32 plate, float width, bool labels, ImU32 text) {
  ImVec2 pc[3];
  for (int i = 0; i < 3; ++i) pc[i] = toIm(c.toScreen(s.c[static_cast<std::size_t>(i)]));
  if (plate) c.dl->AddTriangleFilled(pc[0], pc[1], pc[2], plate);
  for (int k = 0; k < 3; ++k) c.dl->AddLine(pc[k], pc[(k + 1) % 3], link, width * 0.8f);
  for (std::size_t i = 0; i < 3; ++i) {
    const ImVec2 pa = toIm(c.toScreen(d.base[i])), pb = toIm(c.toScreen(s.b[i]));
    c.dl->AddLine(pa, pb, link, width);
    c.dl->AddLine(pb, pc[i], link, width);
  }
  if (!labels) return;
  static const char* kNames[3][3] = {{"A1", "B1", "C1"}, {"A2", "B2", "C2"}, {"A3", "B3", "C3"}};
  for (std::size_t i = 0; i < 3; ++i) {
    const ImVec2 at[3] = {toIm(c.toScreen(d.base[i])), toIm(c.toScreen(s.b[i])), pc[i]};
    for (int k = 0; k < 3; ++k) {
      c.dl->AddCircleFilled(at[k], 4.0f * c.scale, joint);
      c.dl->AddCircle(at[k], 4.0f * c.scale, outline, 0, 1.2f * c.scale);
      drawLabel(c, Vec2(at[k].x + 6 * c.scale, at[k].y - 18 * c.scale), text, kNames[i][k]);
    }
  }
}

void drawSlice(const Canvas& c, const rrr::SliceSet& set, const Palette& pal, const rrr::Working* current, float scale) {
  for (const rrr::SliceCurve& cv : set.curves) {
    if (cv.count < 2) continue;
    const bool serial = cv.kind == LocusKind::Serial;
    const bool strong = serial || !current || sameWorking(cv.working, *current);
    const ImU32 col = strong ? (serial ? pal.serial : pal.parallel) : faint(serial ? pal.serial : pal.parallel, 60u);
    drawPolyline(c, &set.points[cv.begin], static_cast<int>(cv.count), col, (strong ? 2.2f : 1.1f) * scale,
                 serial ? kSerialStyle : kParallelStyle, false);
  }
}

}  // namespace

void App::fitRrrMechanism(const Rect& r) {
  const rrr::Design& d = lab_.rrrDesign();
  Vec2 lo = d.base[0], hi = d.base[0];
  for (std::size_t i = 0; i < 3; ++i) {
    const double reach = 0.6 * (d.l1[i] + d.l2[i]);
    lo = lo.cwiseMin(d.base[i] - Vec2(reach, reach));
    hi = hi.cwiseMax(d.base[i] + Vec2(reach, reach));
  }
  rrrMechView_.fit(Box{lo, hi}, r, 0.04);
  rrrMechFitted_ = true;
}

void App::drawRrrMechanismPanel() {
  const Palette& pal = palette(opt_.theme);
  const Rect r = reserveCanvas("##mechanism");
  mechRect_ = r;
  if (!rrrMechFitted_) fitRrrMechanism(r);
  const bool hovered = ImGui::IsItemHovered();
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool forward = lab_.mode() == KinematicsMode::Forward;
  const double grab = kHandleRadiusPx * scale_;
  const rrr::Design& d = lab_.rrrDesign();
  const RrrHandle hit = hitRrr(d, lab_.rrrPose(), forward, rrrMechView_, r, mouse, grab);
  // The wheel over the platform rotates it; elsewhere it zooms.
  const bool wheelRotates = hovered && io.MouseWheel != 0.0f && hit == RrrHandle::Platform;
  if (wheelRotates) lab_.rrrRotate(lab_.rrrPose().x.z() + kRrrWheelRadians * io.MouseWheel);  // one undo step a notch
  panAndZoom(rrrMechView_, r, hovered, Drag::PanMechanism, !wheelRotates);
  // ---- input: grab and drag (acts on the session before drawing, so the picture is current)
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_ == Drag::None) {
    switch (hit) {
      case RrrHandle::Rotate: drag_ = Drag::RrrRotate; break;
      case RrrHandle::Platform:
        drag_ = Drag::RrrPlatform;
        rrrGrabOffset_ = lab_.rrrPose().x.head<2>() - rrrMechView_.toWorld(mouse, r);
        break;
      case RrrHandle::Input1: case RrrHandle::Input2: case RrrHandle::Input3:
        drag_ = Drag::RrrInput;
        rrrDragLeg_ = static_cast<int>(hit) - static_cast<int>(RrrHandle::Input1) + 1;
        break;
      case RrrHandle::None:
        lab_.post(forward ? "drag the platform (move), its round handle (turn) or a leg's first bar A_iB_i (forward)"
                          : "drag the platform (move) or its round handle (turn); the wheel over it turns it too",
                  Severity::Info);
        break;
    }
  }
  const bool dragging = drag_ == Drag::RrrPlatform || drag_ == Drag::RrrRotate || drag_ == Drag::RrrInput;
  if (dragging) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_ = Drag::None;
    } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      const Vec2 w = rrrMechView_.toWorld(mouse, r);
      if (drag_ == Drag::RrrPlatform) lab_.rrrTranslate(w + rrrGrabOffset_);
      else if (drag_ == Drag::RrrRotate) lab_.rrrRotate(rotationForHandleDrag(lab_.rrrPose(), w));
      else lab_.rrrTurnInput(rrrDragLeg_, inputForBarDrag(d, lab_.rrrPose(), rrrDragLeg_, w));
    }
  }
  if ((hit != RrrHandle::None && hovered) || dragging) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

  // ---- drawing
  Canvas c{panelSink(FigurePanel::Mechanism, r), r, &rrrMechView_, scale_, (pal.canvas & 0x00FFFFFFu) | 0xB4000000u};
  c.labels = &planeLabels_[0];
  planeSink_ = c.dl;
  c.dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  c.dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  drawGrid(c, pal, 1.0, "");
  const rrr::Pose& s = lab_.rrrPose();
  if (opt_.showLoci) drawSlice(c, lab_.rrrWorkspaceSlice(), pal, &lab_.rrrWorking(), scale_);
  // base triangle
  for (std::size_t i = 0; i < 3; ++i)
    c.dl->AddLine(toIm(c.toScreen(d.base[i])), toIm(c.toScreen(d.base[(i + 1) % 3])), faint(pal.base, 120u), 2.0f * scale_);
  if (opt_.showGhosts) {
    auto same = [&](const rrr::Pose& g) { return (g.x - s.x).norm() < 1e-9 && (g.q - s.q).norm() < 1e-9; };
    if (forward) {
      const rrr::ForwardSolutions& fk = lab_.rrrForward();
      for (int k = 0; k < fk.count; ++k)
        if (!same(fk.pose[k])) drawRrrRobot(c, d, fk.pose[k], pal.ghost, pal.ghost, pal.ghost, 0, 1.6f * scale_, false, 0);
    } else {
      const rrr::InverseSolutions& ik = lab_.rrrInverse();
      for (int k = 0; k < ik.count; ++k)
        if (!same(ik.pose[k])) drawRrrRobot(c, d, ik.pose[k], pal.ghost, pal.ghost, pal.ghost, 0, 1.6f * scale_, false, 0);
    }
  }
  // the pose at the setpoint θd (its assembly nearest the robot), once it differs from the robot's
  std::optional<Vec2> setpointP;
  {
    const rrr::Vec3& spq = lab_.rrrSimState().setpoint;
    const rrr::ForwardSolutions fk = rrr::solveForward(d, spq);
    int best = -1;
    for (int k = 0; k < fk.count; ++k)
      if (best < 0 || (fk.pose[k].x - s.x).norm() < (fk.pose[best].x - s.x).norm()) best = k;
    if (best >= 0 && (lab_.simulationActive() || tab_ == Tab::Control) && (spq - s.q).norm() > kRrrSetpointShownRad) {
      drawRrrRobot(c, d, fk.pose[best], faint(pal.setpoint, 170u), pal.setpoint, pal.setpoint, 0, 1.6f * scale_, false, 0);
      setpointP = fk.pose[best].x.head<2>();
      const ImVec2 sp = toIm(c.toScreen(*setpointP));
      const float k = 5.0f * scale_;
      c.dl->AddLine(ImVec2(sp.x - k, sp.y - k), ImVec2(sp.x + k, sp.y + k), pal.setpoint, 2.0f * scale_);
      c.dl->AddLine(ImVec2(sp.x - k, sp.y + k), ImVec2(sp.x + k, sp.y - k), pal.setpoint, 2.0f * scale_);
    }
  }
  const Vec2 p = s.x.head<2>();
  if (opt_.showEllipses) {
    const EllipsoidsN<3>& E = lab_.rrrEllipsoids();
    if (E.defined) {
      const rrr::PlaneView vx = rrr::viewInPlane(E.xdot, 0, 1), vf = rrr::viewInPlane(E.f, 0, 1);
      const double sx = kRrrXdotToMetres * opt_.ellipseScaleX, sf = kRrrFToMetres * opt_.ellipseScaleX;
      drawEllipse(c, p, vx.projection, sx, pal.velocity, 2.0f * scale_, kVelocityStyle, "E_ẋ(L)");
      drawEllipse(c, p, vx.section, sx, faint(pal.velocity, 200u), 1.4f * scale_, LineStyle::Dotted, nullptr);
      drawEllipse(c, p, vf.projection, sf, pal.forceEll, 2.0f * scale_, kForceStyle, "E_f(L)");
      drawEllipse(c, p, vf.section, sf, faint(pal.forceEll, 200u), 1.4f * scale_, LineStyle::Dotted, nullptr);
    }
    const rrr::TranslationalEllipses& T = lab_.rrrTranslational();
    if (T.velocityDefined)
      drawEllipse(c, p, T.velocity, kRrrXdotToMetres * opt_.ellipseScaleX, pal.highlight, 1.6f * scale_,
                  LineStyle::Solid, tr("rrr.ev_label"));
  }
  drawRrrRobot(c, d, s, pal.link, pal.joint, pal.jointOutline, faint(pal.link, 50u), 3.5f * scale_, true, pal.text);
  // platform frame origin p and the rotation handle
  const Vec2 h = rrrRotateHandle(d, s);
  drawSegment(c, p, h, faint(pal.robot, 200u), 1.5f * scale_, LineStyle::Dotted);
  c.dl->AddCircleFilled(toIm(c.toScreen(p)), 4.0f * scale_, pal.robot);
  c.dl->AddCircle(toIm(c.toScreen(h)), 6.5f * scale_, pal.robot, 0, 2.0f * scale_);
  drawLabel(c, c.toScreen(p) + Vec2(6 * scale_, 4 * scale_), pal.text, "p");
  drawLabel(c, c.toScreen(h) + Vec2(8 * scale_, -8 * scale_), pal.text, tr("rrr.turn"), LabelPlace::Optional);
  // the wrench's force at p, and at a parallel singularity where the resisted forces pass
  const rrr::Vec3& wr = lab_.rrrSimState().wrench;  // the run's, as the statics use
  const Vec2 f = wr.head<2>();
  if (f.norm() > 0.0) {
    const double len = std::min(kRrrMaxArrowMetres, f.norm() * kRrrWrenchMetresPerNewton);
    drawArrow(c, p, p + len * f.normalized(), pal.forceArrow, 3.0f * scale_);
  }
  // the wrench being typed (Control tab, not applied yet): a dashed arrow
  if (rrrWrenchDraftEdited_ && rrrWrenchDraft_.head<2>().norm() > 0.0 && rrrWrenchDraft_.allFinite()) {
    const Vec2 fd = rrrWrenchDraft_.head<2>();
    const double len = std::min(kRrrMaxArrowMetres, fd.norm() * kRrrWrenchMetresPerNewton);
    drawSegment(c, p, p + len * fd.normalized(), pal.forceArrow, 2.0f * scale_, LineStyle::Dashed);
  }
  const rrr::Statics& st = lab_.rrrStatics();
  if (st.parallel && st.concurrent && st.centre.allFinite()) {
    c.dl->AddCircle(toIm(c.toScreen(st.centre)), 7.0f * scale_, pal.parallel, 0, 2.0f * scale_);
    drawLabel(c, c.toScreen(st.centre) + Vec2(9 * scale_, -9 * scale_), pal.parallel, tr("rrr.centre_label"));
  }
  // the numbers the picture cannot show: the third semi-axes, φ of this slice
  // (top left, wrapped left of Fit)
  const float fitW = smallButtonWidth(tr("btn.fit"));
  Rect info{r.min, r.min};
  {
    const EllipsoidsN<3>& E = lab_.rrrEllipsoids();
    char buf[240];
    const double k = opt_.degrees ? 180.0 / kPi : 1.0;
    const float maxW = std::max(40.0f * scale_, static_cast<float>(r.size().x()) - fitW - 16.0f * scale_);
    const Vec2 at(r.min.x() + 6 * scale_, r.min.y() + 4 * scale_);
    std::vector<std::pair<std::string, ImU32>> lines;
    std::snprintf(buf, sizeof buf, tr("rrr.slice_phi"), s.x.z() * k, opt_.degrees ? "°" : "rad", lab_.rrrL());
    lines.emplace_back(buf, pal.text);
    if (opt_.showEllipses && E.defined) {
      const rrr::PlaneView vx = rrr::viewInPlane(E.xdot, 0, 1), vf = rrr::viewInPlane(E.f, 0, 1);
      if (vx.normalUnbounded) std::snprintf(buf, sizeof buf, "%s", tr("rrr.third_xdot_inf"));
      else std::snprintf(buf, sizeof buf, tr("rrr.third_xdot"), vx.normalHalfExtent, vx.normalHalfExtent / lab_.rrrL());
      lines.emplace_back(buf, pal.velocity);
      if (vf.normalUnbounded) std::snprintf(buf, sizeof buf, "%s", tr("rrr.third_f_inf"));
      else std::snprintf(buf, sizeof buf, tr("rrr.third_f"), vf.normalHalfExtent, vf.normalHalfExtent * lab_.rrrL());
      lines.emplace_back(buf, pal.forceEll);
    } else if (opt_.showEllipses) {
      lines.emplace_back(tr("rrr.ellipsoids_undefined"), pal.warning);
    }
    // On a small panel (a phone) the whole block would lie over the robot: the first line
    // alone, marked "…", and the rest as its tooltip (hover, or a finger held on it).
    float whole = 0.0f;
    for (const auto& [text, col] : lines) whole += drawWrappedLabel(nullptr, at, col, text, maxW);
    const bool folded = lines.size() > 1 && whole > kRrrInfoMaxShare * static_cast<float>(r.size().y());
    if (folded) lines[0].first += "  …";
    float y = 0.0f;
    for (std::size_t i = 0; i < (folded ? 1 : lines.size()); ++i)
      y += drawWrappedLabel(&c, at + Vec2(0, y), lines[i].second, lines[i].first, maxW);
    info = Rect{at, at + Vec2(maxW, y)};
    const Vec2 pointer(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
    if (folded && info.contains(pointer) && ImGui::IsWindowHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
      for (std::size_t i = 1; i < lines.size(); ++i) {
        ImGui::PushStyleColor(ImGuiCol_Text, lines[i].second);
        ImGui::TextUnformatted(lines[i].first.c_str());
        ImGui::PopStyleColor();
      }
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
  placeLabels(c);
  if (opt_.showLegend) {
    std::vector<Vec2> markers;
    for (std::size_t i = 0; i < 3; ++i)
      for (const Vec2& m : {d.base[i], s.b[i], s.c[i]}) markers.push_back(c.toScreen(m));
    markers.push_back(c.toScreen(p));
    markers.push_back(c.toScreen(h));
    if (setpointP) markers.push_back(c.toScreen(*setpointP));
    drawLegend(true, r, markers, {info});
  }
  c.dl->PopClipRect();
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x()) - fitW - 4.0f * scale_, static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton(trLabel("btn.fit", "fit_mech").c_str())) fitRrrMechanism(r);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("mech.fit_tip"));
  if (opt_.showLegend) drawLegendButton(true);
}

void App::drawRrrJointPanel() {
  const Palette& pal = palette(opt_.theme);
  const Rect r = reserveCanvas("##joint");
  jointRect_ = r;
  if (!rrrJointFitted_) {
    rrrJointView_.fit(Box{Vec2(-kPi, -kPi), Vec2(kPi, kPi)}, r, 0.06);
    rrrJointFitted_ = true;
  }
  const bool hovered = ImGui::IsItemHovered();
  panAndZoom(rrrJointView_, r, hovered, Drag::PanJoint);
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  const rrr::Pose& s = lab_.rrrPose();
  const Vec2 robotW(rrr::wrapPi(s.q.x()), rrr::wrapPi(s.q.y()));
  const bool forward = lab_.mode() == KinematicsMode::Forward;
  const bool nearRobot = (rrrJointView_.toScreen(robotW, r) - mouse).norm() <= kHandleRadiusPx * scale_;
  const bool settingSetpoint = tab_ == Tab::Control;
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_ == Drag::None) {
    if (settingSetpoint) {
      RrrSnappedSetpoint sp = snapRrrSetpoint(lab_.rrrJointSlice(), s.q, rrrJointView_, r, mouse,
                                              opt_.snapSetpoint ? kSnapRadiusPx * scale_ : 0.0);
      if (lab_.setRrrSetpoint(sp.q)) {
        const double k = opt_.degrees ? 180.0 / kPi : 1.0;
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      !sp.onCurve ? "setpoint (%.6f, %.6f, %.6f) %s, free (not on a locus)"
                      : sp.kind == LocusKind::Serial ? "setpoint (%.6f, %.6f, %.6f) %s on the serial locus (exact)"
                                                     : "setpoint (%.6f, %.6f, %.6f) %s on the parallel locus (exact)",
                      sp.q.x() * k, sp.q.y() * k, sp.q.z() * k, opt_.degrees ? "°" : "rad");
        lab_.post(buf);
      }
    } else if (nearRobot && forward) {
      drag_ = Drag::Robot;
    } else {
      lab_.post(forward ? "drag ROBOT to move θ1, θ2 (θ3 kept)" : "forward mode moves ROBOT here (press M)", Severity::Info);
    }
  }
  if (drag_ == Drag::Robot) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_ = Drag::None;
    } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      const Vec2 w = rrrJointView_.toWorld(mouse, r);
      lab_.rrrMoveInputs(rrr::Vec3(unwrapNear(w.x(), s.q.x()), unwrapNear(w.y(), s.q.y()), s.q.z()));
    }
  }
  if ((nearRobot && forward && hovered) || drag_ == Drag::Robot || (hovered && settingSetpoint))
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

  Canvas c{panelSink(FigurePanel::Joint, r), r, &rrrJointView_, scale_, (pal.canvas & 0x00FFFFFFu) | 0xB4000000u};
  c.labels = &planeLabels_[1];
  planeSink_ = c.dl;
  c.dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  c.dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  const double valueScale = opt_.degrees ? 180.0 / kPi : 1.0;
  drawGrid(c, pal, valueScale, opt_.degrees ? "°" : "");
  c.dl->AddRect(toIm(c.toScreen(Vec2(-kPi, kPi))), toIm(c.toScreen(Vec2(kPi, -kPi))), pal.axis, 0.0f, 0, 1.2f * scale_);
  if (opt_.showLoci) drawSlice(c, lab_.rrrJointSlice(), pal, nullptr, scale_);
  const EllipsoidsN<3>& E = lab_.rrrEllipsoids();
  if (opt_.showEllipses && E.defined) {
    const rrr::PlaneView vq = rrr::viewInPlane(E.qdot, 0, 1), vt = rrr::viewInPlane(E.tau, 0, 1);
    drawEllipse(c, robotW, vq.projection, kRrrQdotToRad * opt_.ellipseScaleQ, pal.velocity, 2.0f * scale_,
                kVelocityStyle, "E_q̇(L)");
    drawEllipse(c, robotW, vt.projection, kRrrTauToRad * opt_.ellipseScaleQ, pal.forceEll, 2.0f * scale_, kForceStyle,
                "E_τ(L)");
  }
  const float k = 7.0f * scale_;
  // the setpoint θd: a cross (shape, not only colour), at its wrapped (θ1d, θ2d)
  const rrr::Vec3& spq = lab_.rrrSimState().setpoint;
  const Vec2 spS = c.toScreen(Vec2(rrr::wrapPi(spq.x()), rrr::wrapPi(spq.y())));
  const ImVec2 spI = toIm(spS);
  c.dl->AddLine(ImVec2(spI.x - k, spI.y - k), ImVec2(spI.x + k, spI.y + k), pal.setpoint, 2.5f * scale_);
  c.dl->AddLine(ImVec2(spI.x - k, spI.y + k), ImVec2(spI.x + k, spI.y - k), pal.setpoint, 2.5f * scale_);
  const ImVec2 rp = toIm(c.toScreen(robotW));
  c.dl->AddRectFilled(ImVec2(rp.x - k * 0.6f, rp.y - k * 0.6f), ImVec2(rp.x + k * 0.6f, rp.y + k * 0.6f), pal.robot);
  drawLabel(c, Vec2(rp.x + k, rp.y - k * 2.4f), pal.text, tr("joint.robot"));
  const float fitW = smallButtonWidth(tr("btn.fit"));
  char buf[160];
  std::snprintf(buf, sizeof buf, tr("rrr.slice_theta3"), s.q.z() * valueScale, opt_.degrees ? "°" : "rad",
                lab_.rrrJointSlice().curves.size());
  const float maxW = std::max(40.0f * scale_, static_cast<float>(r.size().x()) - fitW - 16.0f * scale_);
  const Vec2 at(r.min.x() + 6 * scale_, r.min.y() + 4 * scale_);
  const float infoH = drawWrappedLabel(&c, at, pal.text, buf, maxW);
  placeLabels(c);
  if (opt_.showLegend) drawLegend(false, r, {Vec2(rp.x, rp.y), spS}, {Rect{at, at + Vec2(maxW, infoH)}});
  c.dl->PopClipRect();
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x()) - fitW - 4.0f * scale_, static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton(trLabel("btn.fit", "fit_joint").c_str())) rrrJointFitted_ = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rrr.fit_joint_tip"));
  if (opt_.showLegend) drawLegendButton(false);
}

}  // namespace fivebar::ui
