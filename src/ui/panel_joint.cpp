// Joint-space panel, (θ1, θ2) plane (paper Fig. 2a, centre): the assemblable inputs,
// the loci, the ROBOT point with E_q̇ and E_τ, the setpoint and the trajectory trace.
// Forward mode: drag ROBOT. Control tab: click to set the setpoint; near a locus the exact point
// of the clicked locus branch, θ1 rounded to 0.05 rad (1° in degree mode; Alt-click: not
// rounded) and θ2 solved on that branch (setpoint_snap.hpp).
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/interaction.hpp"
#include "ui/setpoint_snap.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

namespace {
constexpr double kQdotToRadians = 0.06;  // rad per (rad/s per m/s)
constexpr double kTauToRadians = 2.0;    // rad per (N·m per N)
constexpr int kJointShadeCells = 144;

Vec2 wrapped(const Vec2& q) { return Vec2(wrapTwoPi(q.x()), wrapTwoPi(q.y())); }
}  // namespace

void App::fitJoint(const Rect& r) {
  jointView_.fit(Box{Vec2(0, 0), Vec2(kTwoPi, kTwoPi)}, r, 0.06);
  jointFitted_ = true;
}

void App::drawJointPanel() {
  const Palette& pal = palette(opt_.theme);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  sz.x = std::max(sz.x, 8.0f);
  sz.y = std::max(sz.y, 8.0f);
  ImGui::InvisibleButton("##joint", sz, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                            ImGuiButtonFlags_MouseButtonMiddle);
  const Rect r{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
  jointRect_ = r;
  if (!jointFitted_) fitJoint(r);
  const bool hovered = ImGui::IsItemHovered();
  panAndZoom(jointView_, r, hovered, Drag::PanJoint);

  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  const Vec2 robotW = wrapped(lab_.pose().q);
  const bool settingSetpoint = tab_ == Tab::Control;
  const bool nearRobot = (jointView_.toScreen(robotW, r) - mouse).norm() <= kHandleRadiusPx * scale_;
  // ---- input
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_ == Drag::None) {
    if (settingSetpoint) {
      const double grid = io.KeyAlt ? 0.0 : opt_.degrees ? kSetpointGridDeg : kSetpointGridRad;
      SnappedSetpoint sp;
      sp.q = jointView_.toWorld(mouse, r);
      if (opt_.snapSetpoint)
        sp = snapSetpoint(lab_.design(), lab_.loci(), jointView_, r, mouse, kSnapRadiusPx * scale_, grid);
      if (lab_.setSetpoint(sp.q)) {
        opt_.keepOnLocus = sp.onLocus;  // a locus setpoint keeps its locus when θ1d is typed
        char buf[200];
        const double k = opt_.degrees ? 180.0 / kPi : 1.0;
        if (sp.onLocus)
          std::snprintf(buf, sizeof buf,
                        sp.branch.kind == LocusKind::Serial ? "setpoint (%.6f, %.6f) %s on the serial locus (exact%s)"
                                                            : "setpoint (%.6f, %.6f) %s on the parallel locus (exact%s)",
                        sp.q.x() * k, sp.q.y() * k, opt_.degrees ? "°" : "rad",
                        sp.rounded ? (opt_.degrees ? ", θ1 rounded to 1°" : ", θ1 rounded to 0.05 rad") : "");
        else
          std::snprintf(buf, sizeof buf, "setpoint (%.6f, %.6f) %s, free (not on a locus)", sp.q.x() * k,
                        sp.q.y() * k, opt_.degrees ? "°" : "rad");
        lab_.post(buf);
      }
    } else if (lab_.mode() == KinematicsMode::Forward && nearRobot) {
      drag_ = Drag::Robot;
    } else if (nearRobot) {
      lab_.post("switch to forward mode (Kinematics tab) to drag ROBOT", Severity::Info);
    }
  }
  if (drag_ == Drag::Robot) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag_ = Drag::None;
    else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      // The plane shows wrapped angles: move by the pointer's offset from the drawn point.
      const Vec2 delta = jointView_.toWorld(mouse, r) - robotW;
      lab_.moveInputs(lab_.pose().q + delta);
    }
  }
  if ((nearRobot && hovered && lab_.mode() == KinematicsMode::Forward && !settingSetpoint) || drag_ == Drag::Robot)
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  if (hovered && settingSetpoint) ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

  // ---- drawing
  Canvas c{panelSink(FigurePanel::Joint, r), r, &jointView_, scale_, (pal.canvas & 0x00FFFFFFu) | 0xB4000000u};
  c.labels = &planeLabels_[1];
  planeSink_ = c.dl;
  c.dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  c.dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  if (opt_.showMap) {
    refreshProximityMaps();
    for (const ShadedRun& sr : jointMapRuns_) {
      const Vec2 a = c.toScreen(Vec2(sr.run.x0, sr.run.y1)), b = c.toScreen(Vec2(sr.run.x1, sr.run.y0));
      c.dl->AddRectFilled(toIm(a), toIm(b), bandColour(sr.band, opt_.theme));
    }
  } else if (opt_.showWorkspace) {
    if (jointRunsVersion_ != lab_.lociVersion()) {
      jointReachableRuns(lab_.design(), Vec2(0, 0), Vec2(kTwoPi, kTwoPi), kJointShadeCells, jointRuns_);
      jointRunsVersion_ = lab_.lociVersion();
    }
    for (const Run& run : jointRuns_) {
      const Vec2 a = c.toScreen(Vec2(run.x0, run.y1)), b = c.toScreen(Vec2(run.x1, run.y0));
      c.dl->AddRectFilled(toIm(a), toIm(b), pal.workspace);
    }
  }
  const double valueScale = opt_.degrees ? 180.0 / kPi : 1.0;
  drawGrid(c, pal, valueScale, opt_.degrees ? "°" : "");
  c.dl->AddRect(toIm(c.toScreen(Vec2(0, kTwoPi))), toIm(c.toScreen(Vec2(kTwoPi, 0))), pal.axis, 0.0f, 0,
                1.2f * scale_);
  if (opt_.showLoci) {
    const LociSet& L = lab_.loci();
    const Sign asmNow = lab_.branch().assembly;
    for (const LocusCurve& cv : L.curves) {
      if (cv.plane != LociPlane::Joint) continue;
      const bool serial = cv.kind == LocusKind::Serial;
      const bool current = !serial || cv.assembly == Sign::Zero || cv.assembly == asmNow;
      ImU32 col = serial ? pal.serial : pal.parallel;
      if (!current) col = (col & 0x00FFFFFF) | (80u << 24);
      if (cv.isolated || cv.count == 1) {
        c.dl->AddCircleFilled(toIm(c.toScreen(L.points[cv.begin])), 3.0f * scale_, col);
        continue;
      }
      drawPolyline(c, &L.points[cv.begin], static_cast<int>(cv.count), col, (current ? 2.2f : 1.2f) * scale_,
                   serial ? kSerialStyle : kParallelStyle);
    }
  }
  // Trajectory trace, broken where an angle wraps around the domain.
  const Ring<Vec2>& trail = lab_.trace();
  if (trail.size() >= 2) {
    Vec2 prev = wrapped(trail[0]);
    for (std::size_t i = 1; i < trail.size(); ++i) {
      const Vec2 cur = wrapped(trail[i]);
      if ((cur - prev).cwiseAbs().maxCoeff() < kPi)
        c.dl->AddLine(toIm(c.toScreen(prev)), toIm(c.toScreen(cur)), pal.trace, 1.6f * scale_);
      prev = cur;
    }
  }
  const Ellipses& E = lab_.ellipses();
  if (opt_.showEllipses && E.defined) {
    drawEllipse(c, robotW, E.qdot, kQdotToRadians * opt_.ellipseScaleQ, pal.velocity, 2.0f * scale_, kVelocityStyle, "E_q̇");
    drawEllipse(c, robotW, E.tau, kTauToRadians * opt_.ellipseScaleQ, pal.forceEll, 2.0f * scale_, kForceStyle, "E_τ");
  }
  // Setpoint: a cross (shape, not only colour).
  const Vec2 sp = c.toScreen(wrapped(lab_.setpoint()));
  const float k = 7.0f * scale_;
  c.dl->AddLine(ImVec2(static_cast<float>(sp.x()) - k, static_cast<float>(sp.y()) - k),
                ImVec2(static_cast<float>(sp.x()) + k, static_cast<float>(sp.y()) + k), pal.setpoint, 2.5f * scale_);
  c.dl->AddLine(ImVec2(static_cast<float>(sp.x()) - k, static_cast<float>(sp.y()) + k),
                ImVec2(static_cast<float>(sp.x()) + k, static_cast<float>(sp.y()) - k), pal.setpoint, 2.5f * scale_);
  // ROBOT
  const ImVec2 rp = toIm(c.toScreen(robotW));
  c.dl->AddCircleFilled(rp, 6.0f * scale_, pal.robot);
  c.dl->AddCircle(rp, 6.0f * scale_, pal.jointOutline, 0, 1.5f * scale_);
  drawLabel(c, Vec2(rp.x + 9 * scale_, rp.y - 20 * scale_), pal.text, tr("joint.robot"));
  placeLabels(c);
  if (opt_.showLegend) drawLegend(false, r, {Vec2(rp.x, rp.y), sp});
  if (opt_.showMap) drawProximityScale(r);
  if (hovered) {
    const Vec2 w = jointView_.toWorld(mouse, r);
    char buf[64];
    if (opt_.degrees) std::snprintf(buf, sizeof buf, "θ1 %.2f°  θ2 %.2f°", w.x() * valueScale, w.y() * valueScale);
    else std::snprintf(buf, sizeof buf, "θ1 %.4f  θ2 %.4f rad", w.x(), w.y());
    // Bottom edge, on the side the legend does not take.
    const bool legendLeft = !opt_.showLegend || legendHeader_[1].min.x() < r.center().x();
    const float bw = ImGui::CalcTextSize(buf).x;
    const double x = legendLeft && opt_.showLegend ? r.max.x() - bw - 8 * scale_ : r.min.x() + 6 * scale_;
    drawLabel(c, Vec2(x, r.max.y() - 40 * scale_), pal.textDim, buf, LabelPlace::Fixed);
  }
  c.dl->PopClipRect();
  // Top right corner, as wide as its label in the current language.
  const float fitW = smallButtonWidth(tr("btn.fit"));
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x()) - fitW - 4.0f * scale_, static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton(trLabel("btn.fit", "fit_joint").c_str())) fitJoint(r);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("joint.fit_tip"));
  if (opt_.showLegend) drawLegendButton(false);
}

}  // namespace fivebar::ui
