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
// projected on it; drag ROBOT (forward mode) to move θ1, θ2 with θ3 kept.
// Every visible text of this file is a plain English literal (the string table of issue 12
// takes them at merge).
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/interaction.hpp"
#include "ui/rrr_interaction.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

// Display scales (world units per ellipse unit), about the size of a bar at the default design.
constexpr double kRrrXdotToMetres = 0.5;   // m per (m/s per rad/s)
constexpr double kRrrFToMetres = 0.004;    // m per (N per N·m)
constexpr double kRrrQdotToRad = 0.04;     // rad per (rad/s per m/s)
constexpr double kRrrTauToRad = 4.0;       // rad per (N·m per N)
constexpr double kRrrWrenchMetresPerNewton = 0.01;
constexpr double kRrrMaxArrowMetres = 0.15;

ImU32 faint(ImU32 c, unsigned alpha) { return (c & 0x00FFFFFFu) | (alpha << 24); }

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
                  LineStyle::Solid, "E_v (φ fixed)");
  }
  drawRrrRobot(c, d, s, pal.link, pal.joint, pal.jointOutline, faint(pal.link, 50u), 3.5f * scale_, true, pal.text);
  // platform frame origin p and the rotation handle
  const Vec2 h = rrrRotateHandle(d, s);
  drawSegment(c, p, h, faint(pal.robot, 200u), 1.5f * scale_, LineStyle::Dotted);
  c.dl->AddCircleFilled(toIm(c.toScreen(p)), 4.0f * scale_, pal.robot);
  c.dl->AddCircle(toIm(c.toScreen(h)), 6.5f * scale_, pal.robot, 0, 2.0f * scale_);
  drawLabel(c, c.toScreen(p) + Vec2(6 * scale_, 4 * scale_), pal.text, "p");
  drawLabel(c, c.toScreen(h) + Vec2(8 * scale_, -8 * scale_), pal.text, "turn");
  // the wrench's force at p, and at a parallel singularity where the resisted forces pass
  const rrr::Vec3& wr = lab_.rrrSetup().wrench;
  const Vec2 f = wr.head<2>();
  if (f.norm() > 0.0) {
    const double len = std::min(kRrrMaxArrowMetres, f.norm() * kRrrWrenchMetresPerNewton);
    drawArrow(c, p, p + len * f.normalized(), pal.forceArrow, 3.0f * scale_);
  }
  const rrr::Statics& st = lab_.rrrStatics();
  if (st.parallel && st.concurrent && st.centre.allFinite()) {
    c.dl->AddCircle(toIm(c.toScreen(st.centre)), 7.0f * scale_, pal.parallel, 0, 2.0f * scale_);
    drawLabel(c, c.toScreen(st.centre) + Vec2(9 * scale_, -9 * scale_), pal.parallel, "O: resisted forces pass here");
  }
  // the numbers the picture cannot show: the third semi-axes, φ of this slice
  {
    const EllipsoidsN<3>& E = lab_.rrrEllipsoids();
    char buf[200];
    const double k = opt_.degrees ? 180.0 / kPi : 1.0;
    std::snprintf(buf, sizeof buf, "workspace at φ = %.4f %s   L = %.4g m", s.x.z() * k, opt_.degrees ? "°" : "rad",
                  lab_.rrrL());
    drawLabel(c, Vec2(r.min.x() + 6 * scale_, r.min.y() + 4 * scale_), pal.text, buf);
    if (opt_.showEllipses && E.defined) {
      const rrr::PlaneView vx = rrr::viewInPlane(E.xdot, 0, 1), vf = rrr::viewInPlane(E.f, 0, 1);
      if (vx.normalUnbounded)
        std::snprintf(buf, sizeof buf, "third semi-axis of E_ẋ(L): unbounded (L·φ̇)");
      else
        std::snprintf(buf, sizeof buf, "third semi-axis of E_ẋ(L): %.4g m/s per rad/s (φ̇ %.4g rad/s)",
                      vx.normalHalfExtent, vx.normalHalfExtent / lab_.rrrL());
      drawLabel(c, Vec2(r.min.x() + 6 * scale_, r.min.y() + 22 * scale_), pal.velocity, buf);
      if (vf.normalUnbounded)
        std::snprintf(buf, sizeof buf, "third semi-axis of E_f(L): unbounded (m_z / L)");
      else
        std::snprintf(buf, sizeof buf, "third semi-axis of E_f(L): %.4g N per N·m (m_z %.4g N·m)", vf.normalHalfExtent,
                      vf.normalHalfExtent * lab_.rrrL());
      drawLabel(c, Vec2(r.min.x() + 6 * scale_, r.min.y() + 40 * scale_), pal.forceEll, buf);
    } else if (opt_.showEllipses) {
      drawLabel(c, Vec2(r.min.x() + 6 * scale_, r.min.y() + 22 * scale_), pal.warning,
                "ellipsoids undefined here (parallel and serial at once)");
    }
  }
  if (opt_.showLegend) drawRrrLegend(true, r);
  c.dl->PopClipRect();
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x() - 44 * scale_), static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton("Fit##mech")) fitRrrMechanism(r);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Fit the robot and its workspace in view (F)");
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
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_ == Drag::None) {
    if (nearRobot && forward) drag_ = Drag::Robot;
    else lab_.post(forward ? "drag ROBOT to move θ1, θ2 (θ3 kept)" : "forward mode moves ROBOT here (press M)", Severity::Info);
  }
  if (drag_ == Drag::Robot) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_ = Drag::None;
    } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      const Vec2 w = rrrJointView_.toWorld(mouse, r);
      lab_.rrrMoveInputs(rrr::Vec3(unwrapNear(w.x(), s.q.x()), unwrapNear(w.y(), s.q.y()), s.q.z()));
    }
  }
  if ((nearRobot && forward && hovered) || drag_ == Drag::Robot) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

  Canvas c{panelSink(FigurePanel::Joint, r), r, &rrrJointView_, scale_, (pal.canvas & 0x00FFFFFFu) | 0xB4000000u};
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
  const ImVec2 rp = toIm(c.toScreen(robotW));
  c.dl->AddRectFilled(ImVec2(rp.x - k * 0.6f, rp.y - k * 0.6f), ImVec2(rp.x + k * 0.6f, rp.y + k * 0.6f), pal.robot);
  drawLabel(c, Vec2(rp.x + k, rp.y - k * 2.4f), pal.text, "ROBOT");
  char buf[160];
  std::snprintf(buf, sizeof buf, "slice at θ3 = %.4f %s   (%zu curves)", s.q.z() * valueScale, opt_.degrees ? "°" : "rad",
                lab_.rrrJointSlice().curves.size());
  drawLabel(c, Vec2(r.min.x() + 6 * scale_, r.min.y() + 4 * scale_), pal.text, buf);
  if (opt_.showLegend) drawRrrLegend(false, r);
  c.dl->PopClipRect();
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x() - 44 * scale_), static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton("Fit##joint")) rrrJointFitted_ = false;
}

void App::drawRrrLegend(bool mechanism, const Rect& r) {
  const Palette& pal = palette(opt_.theme);
  DrawSink* dl = planeSink_;  // the panel's own sink: the legend is part of its figure
  struct Entry { ImU32 col; LineStyle style; const char* name; };
  const Entry mech[] = {
      {pal.serial, kSerialStyle, "serial curve (det B = 0)"},
      {pal.parallel, kParallelStyle, "parallel curve (det A = 0), these working modes"},
      {pal.velocity, kVelocityStyle, "E_ẋ(L) projection; dotted: section"},
      {pal.forceEll, kForceStyle, "E_f(L) projection; dotted: section"},
      {pal.highlight, LineStyle::Solid, "E_v: translation at fixed φ (no L)"},
  };
  const Entry joint[] = {
      {pal.serial, kSerialStyle, "serial curve (det B = 0)"},
      {pal.parallel, kParallelStyle, "parallel curve (det A = 0)"},
      {pal.velocity, kVelocityStyle, "E_q̇(L) projection"},
      {pal.forceEll, kForceStyle, "E_τ(L) projection"},
  };
  const Entry* items = mechanism ? mech : joint;
  const int n = mechanism ? 5 : 4;
  const float lh = ImGui::GetTextLineHeight() + 2.0f * scale_;
  float w = 0;
  for (int i = 0; i < n; ++i) w = std::max(w, ImGui::CalcTextSize(items[i].name).x);
  const ImVec2 origin(static_cast<float>(r.min.x() + 6 * scale_), static_cast<float>(r.max.y() - n * lh - 12 * scale_));
  const ImVec2 end(origin.x + w + 44 * scale_, origin.y + n * lh + 6 * scale_);
  dl->AddRectFilled(origin, end, (pal.canvas & 0x00FFFFFF) | 0xD0000000u, 4.0f);
  for (int i = 0; i < n; ++i) {
    const float y = origin.y + 3 * scale_ + i * lh + lh * 0.5f;
    strokeScreenSegment(dl, ImVec2(origin.x + 6 * scale_, y), ImVec2(origin.x + 32 * scale_, y), items[i].col,
                        2.5f * scale_, items[i].style, scale_);
    dl->AddText(ImVec2(origin.x + 38 * scale_, y - ImGui::GetTextLineHeight() * 0.5f), pal.text, items[i].name);
  }
}

}  // namespace fivebar::ui
