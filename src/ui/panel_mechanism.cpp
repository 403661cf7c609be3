// Mechanism panel, (x, y) plane (paper Fig. 2a, left): grid, workspace, loci, the robot
// and its other solutions, E_ẋ and E_f at P, the force arrow. Drag P (inverse mode) or
// the bars l1 / l4 (forward mode); right-drag pans, the wheel zooms.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/help_text.hpp"
#include "ui/interaction.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

namespace {

// Display scales of the ellipses (world m per ellipse unit), chosen so that at the
// paper's default design they are about the size of a link.
constexpr double kXdotToMetres = 0.35;  // m per (m/s per rad/s)
constexpr double kFToMetres = 0.006;    // m per (N per N·m)
constexpr double kForceArrowMetresPerNewton = 0.012;
constexpr double kMaxArrowMetres = 0.25;
constexpr double kLegendMarkerRadiusPx = 8.0;  // a marker's drawn radius plus a margin (× UI scale)
constexpr int kLegendSlideSteps = 8;              // places tried along a row for the folded legend
constexpr const char* kLegendCompactLabel = "▸";  // the folded legend's button where its name has no room
constexpr double kLegendMaxShare = 0.3;        // an unfolded legend takes at most this part of a panel

void drawRobot(const Canvas& c, const Design& d, const Pose& s, ImU32 link, ImU32 joint, ImU32 outline,
               float width, bool labels, ImU32 text) {
  const Vec2 a1(0, 0), a2(d.l5, 0);
  const ImVec2 pa1 = toIm(c.toScreen(a1)), pa2 = toIm(c.toScreen(a2));
  const ImVec2 pb1 = toIm(c.toScreen(s.b1)), pb2 = toIm(c.toScreen(s.b2)), pp = toIm(c.toScreen(s.p));
  c.dl->AddLine(pa1, pb1, link, width);
  c.dl->AddLine(pb1, pp, link, width);
  c.dl->AddLine(pa2, pb2, link, width);
  c.dl->AddLine(pb2, pp, link, width);
  const struct { const char* name; ImVec2 at; } joints[] = {
      {"A1", pa1}, {"A2", pa2}, {"B1", pb1}, {"B2", pb2}, {"P", pp}};
  for (const auto& j : joints) {
    c.dl->AddCircleFilled(j.at, 4.5f * c.scale, joint);
    c.dl->AddCircle(j.at, 4.5f * c.scale, outline, 0, 1.2f * c.scale);
    if (labels) drawLabel(c, Vec2(j.at.x + 7 * c.scale, j.at.y - 19 * c.scale), text, j.name);
  }
}

}  // namespace

void App::fitMechanism(const Rect& r) {
  const Design& d = lab_.design();
  const double reach = std::max(d.l1 + d.l2, d.l4 + d.l3);
  mechView_.fit(Box{Vec2(std::min(0.0, d.l5 - d.l4 - d.l3) - 0.02, -reach),
                    Vec2(std::max(d.l5, d.l1 + d.l2) + 0.02, reach)}, r, 0.05);
  mechFitted_ = true;
}

void App::drawMechanismPanel() {
  const Palette& pal = palette(opt_.theme);
  const Rect r = reserveCanvas("##mechanism");
  mechRect_ = r;
  // A design change re-fits the view so the robot stays on screen, unless the user chose the
  // view (zoom, pan, a file's view).
  if (mechFitLoci_ != lab_.lociVersion()) {
    if (!mechUserView_ && mechFitLoci_ >= 0) mechFitted_ = false;
    mechFitLoci_ = lab_.lociVersion();
  }
  if (!mechFitted_) fitMechanism(r);
  const bool hovered = ImGui::IsItemHovered();
  panAndZoom(mechView_, r, hovered, Drag::PanMechanism);

  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool inverse = lab_.mode() == KinematicsMode::Inverse;
  const double grab = kHandleRadiusPx * scale_;
  // ---- input: grab and drag (acts on the lab before drawing, so the picture is current)
  const MechanismHandle hit = hitMechanism(lab_.design(), lab_.pose(), inverse, mechView_, r, mouse, grab);
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_ == Drag::None) {
    drag_ = hit == MechanismHandle::P ? Drag::P : hit == MechanismHandle::Link1 ? Drag::Link1
          : hit == MechanismHandle::Link4 ? Drag::Link4 : Drag::None;
    if (drag_ == Drag::None && !lab_.running())
      lab_.post(inverse ? "inverse mode: drag the end-effector P" : "forward mode: drag the bar l1 or l4",
                Severity::Info);
  }
  if (drag_ == Drag::P || drag_ == Drag::Link1 || drag_ == Drag::Link4) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_ = Drag::None;
    } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      const Vec2 w = mechView_.toWorld(mouse, r);
      if (drag_ == Drag::P) {
        lab_.moveOutput(w);
      } else {
        lab_.moveInputs(inputsForLinkDrag(lab_.design(), lab_.pose(),
                                          drag_ == Drag::Link1 ? MechanismHandle::Link1 : MechanismHandle::Link4, w));
      }
    }
  }
  if ((hit != MechanismHandle::None && hovered) || drag_ == Drag::P || drag_ == Drag::Link1 || drag_ == Drag::Link4)
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);

  // ---- drawing
  Canvas c{panelSink(FigurePanel::Mechanism, r), r, &mechView_, scale_, (pal.canvas & 0x00FFFFFFu) | 0xB4000000u};
  c.labels = &planeLabels_[0];
  planeSink_ = c.dl;
  c.dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  c.dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  const Design& d = lab_.design();
  if (opt_.showMap) {
    refreshProximityMaps();
    for (const ShadedRun& sr : taskRuns_) {
      const Vec2 a = c.toScreen(Vec2(sr.run.x0, sr.run.y1)), b = c.toScreen(Vec2(sr.run.x1, sr.run.y0));
      c.dl->AddRectFilled(toIm(a), toIm(b), bandColour(sr.band, opt_.theme));
    }
  } else if (opt_.showWorkspace) {
    // Exact workspace rows, 2 px high.
    const double rowPx = 2.0 * scale_;
    double x0[4], x1[4];
    for (double sy = r.min.y(); sy < r.max.y(); sy += rowPx) {
      const double wy = mechView_.toWorld(Vec2(0, sy + 0.5 * rowPx), r).y();
      const int n = workspaceIntervalsAt(d, wy, x0, x1, 4);
      for (int i = 0; i < n; ++i) {
        const double sx0 = mechView_.toScreen(Vec2(x0[i], wy), r).x(), sx1 = mechView_.toScreen(Vec2(x1[i], wy), r).x();
        c.dl->AddRectFilled(ImVec2(static_cast<float>(std::max(sx0, r.min.x())), static_cast<float>(sy)),
                            ImVec2(static_cast<float>(std::min(sx1, r.max.x())), static_cast<float>(sy + rowPx)),
                            pal.workspace);
      }
    }
  }
  drawGrid(c, pal, 1.0, "");
  const Branch& br = lab_.branch();
  if (opt_.showLoci) {
    const LociSet& L = lab_.loci();
    for (const LocusCurve& cv : L.curves) {
      if (cv.plane != LociPlane::Workspace || cv.isolated || cv.count < 2) continue;
      const bool serial = cv.kind == LocusKind::Serial;
      // Parallel loci depend on the working modes: the current ones strong, others faint.
      // (a Zero label on either side — on a serial singularity — matches both modes)
      auto match = [](Sign a, Sign b) { return a == Sign::Zero || b == Sign::Zero || a == b; };
      const bool current = serial || (match(cv.working1, br.working1) && match(cv.working2, br.working2));
      ImU32 col = serial ? pal.serial : pal.parallel;
      if (!current) col = (col & 0x00FFFFFF) | (70u << 24);
      drawPolyline(c, &L.points[cv.begin], static_cast<int>(cv.count), col, (current ? 2.2f : 1.2f) * scale_,
                   serial ? kSerialStyle : kParallelStyle);
    }
  }
  // base
  c.dl->AddLine(toIm(c.toScreen(Vec2(0, 0))), toIm(c.toScreen(Vec2(d.l5, 0))), pal.base, 5.0f * scale_);
  if (opt_.showGhosts) {
    const Pose& now = lab_.pose();
    auto same = [&](const Pose& g) { return (g.p - now.p).norm() < 1e-9 && (g.b1 - now.b1).norm() < 1e-9 &&
                                            (g.b2 - now.b2).norm() < 1e-9; };
    if (!inverse) {
      const ForwardSolutions& fk = lab_.forwardSolutions();
      for (int k = 0; k < fk.count; ++k)
        if (!same(fk.pose[k])) drawRobot(c, d, fk.pose[k], pal.ghost, pal.ghost, pal.ghost, 2.0f * scale_, false, 0);
    } else {
      const InverseSolutions& ik = lab_.inverseSolutions();
      for (int k = 0; k < ik.count; ++k)
        if (!same(ik.pose[k])) drawRobot(c, d, ik.pose[k], pal.ghost, pal.ghost, pal.ghost, 2.0f * scale_, false, 0);
    }
  }
  const Pose& s = lab_.pose();
  const Ellipses& E = lab_.ellipses();
  if (opt_.showEllipses && E.defined) {
    drawEllipse(c, s.p, E.xdot, kXdotToMetres * opt_.ellipseScaleX, pal.velocity, 2.0f * scale_, kVelocityStyle, "E_ẋ");
    drawEllipse(c, s.p, E.f, kFToMetres * opt_.ellipseScaleX, pal.forceEll, 2.0f * scale_, kForceStyle, "E_f");
  }
  drawRobot(c, d, s, pal.link, pal.joint, pal.jointOutline, 4.0f * scale_, true, pal.text);
  const Vec2 f = lab_.force();
  if (f.norm() > 0.0) {
    const double len = std::min(kMaxArrowMetres, f.norm() * kForceArrowMetresPerNewton);
    drawArrow(c, s.p, s.p + len * f.normalized(), pal.forceArrow, 3.0f * scale_);
    char buf[48];
    std::snprintf(buf, sizeof buf, "f = %.3g N", f.norm());
    drawLabel(c, c.toScreen(s.p + len * f.normalized()) + Vec2(6 * scale_, 0), pal.forceArrow, buf);
  }
  // The force being typed, before it is applied: a dashed arrow (issue 13).
  if (forceDraftEdited_ && forceDraft_ != f && forceDraft_.norm() > 0.0 && std::isfinite(forceDraft_.norm())) {
    const double len = std::min(kMaxArrowMetres, forceDraft_.norm() * kForceArrowMetresPerNewton);
    const Vec2 tip = s.p + len * forceDraft_.normalized();
    const ImU32 col = (pal.forceArrow & 0x00FFFFFFu) | 0xB0000000u;
    drawSegment(c, s.p, tip, col, 2.0f * scale_, LineStyle::Dashed);
    drawLabel(c, c.toScreen(tip) + Vec2(6 * scale_, 0), col, tr("mech.f_draft"));
  }
  placeLabels(c);
  if (opt_.showLegend) {
    std::vector<Vec2> markers;
    for (const Vec2& m : {Vec2(0, 0), Vec2(d.l5, 0), s.b1, s.b2, s.p}) markers.push_back(c.toScreen(m));
    drawLegend(true, r, markers);
  }
  if (opt_.showMap) drawProximityScale(r);
  c.dl->PopClipRect();
  // Fit button in the corner.
  // Top right corner, as wide as its label in the current language.
  const float fitW = smallButtonWidth(tr("btn.fit"));
  ImGui::SetCursorScreenPos(ImVec2(static_cast<float>(r.max.x()) - fitW - 4.0f * scale_, static_cast<float>(r.min.y() + 4 * scale_)));
  if (ImGui::SmallButton(trLabel("btn.fit", "fit_mech").c_str())) { fitMechanism(r); mechUserView_ = false; }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("mech.fit_tip"));
  if (opt_.showLegend) drawLegendButton(true);
}

// The legend of a panel: a "Legend" header button with the rows below it, in the first corner
// (bottom left, top left, bottom right, top right below Fit) where the box lies inside the
// panel, covers none of the markers (the joints and P; ROBOT and the setpoint) and meets none
// of the `avoid` boxes (texts drawn on the panel). When no corner is free, or the box would
// take more than kLegendMaxShare of the panel, only the header shows, folded; a tap on it
// unfolds the rows (the student's choice then wins). Each robot has its own rows.
void App::drawLegend(bool mechanism, const Rect& r, const std::vector<Vec2>& markers, const std::vector<Rect>& avoid) {
  const Palette& pal = palette(opt_.theme);
  DrawSink* dl = planeSink_;  // the panel's own sink: the legend is part of its figure
  struct Entry { ImU32 col; LineStyle style; const char* name; const char* tip; bool fill; };
  const Entry mech[] = {
      {pal.serial, kSerialStyle, "legend.serial", help::kSerial, false},
      {pal.parallel, kParallelStyle, "legend.parallel", help::kParallel, false},
      {pal.velocity, kVelocityStyle, "legend.xdot", help::kXdot, false},
      {pal.forceEll, kForceStyle, "legend.f", help::kF, false},
      opt_.showMap ? Entry{bandColour(0, opt_.theme), LineStyle::Solid, "legend.map", help::kMap, true}
                   : Entry{pal.workspace | 0xA0000000u, LineStyle::Solid, "legend.workspace", help::kWorkspace, true},
      {pal.forceArrow, LineStyle::Solid, "legend.force", help::kForce, false},
      {pal.ghost | 0xFF000000u, LineStyle::Solid, "legend.ghost", help::kGhost, false},
  };
  const Entry joint[] = {
      {pal.serial, kSerialStyle, "legend.serial", help::kSerial, false},
      {pal.parallel, kParallelStyle, "legend.parallel", help::kParallel, false},
      {pal.velocity, kVelocityStyle, "legend.qdot", help::kQdot, false},
      {pal.forceEll, kForceStyle, "legend.tau", help::kTau, false},
      opt_.showMap ? Entry{bandColour(0, opt_.theme), LineStyle::Solid, "legend.map", help::kMap, true}
                   : Entry{pal.workspace | 0xA0000000u, LineStyle::Solid, "legend.joint_region", help::kJointRegion, true},
      {pal.setpoint, LineStyle::Solid, "legend.setpoint", help::kSetpoint, false},
      {pal.trace, LineStyle::Solid, "legend.trace", help::kTrace, false},
  };
  // the 3-RRR's planes (panel_rrr_planes.cpp): slices of its curves, projected ellipsoids
  const Entry rrrMech[] = {
      {pal.serial, kSerialStyle, "rrr.legend_serial", "rrr.help_serial", false},
      {pal.parallel, kParallelStyle, "rrr.legend_parallel_mech", "rrr.help_parallel_mech", false},
      {pal.velocity, kVelocityStyle, "rrr.legend_xdot", "rrr.help_xdot", false},
      {pal.forceEll, kForceStyle, "rrr.legend_f", "rrr.help_f", false},
      {pal.highlight, LineStyle::Solid, "rrr.legend_ev", "rrr.help_ev", false},
      {pal.ghost | 0xFF000000u, LineStyle::Solid, "legend.ghost", help::kGhost, false},
  };
  const Entry rrrJoint[] = {
      {pal.serial, kSerialStyle, "rrr.legend_serial", "rrr.help_serial_joint", false},
      {pal.parallel, kParallelStyle, "rrr.legend_parallel", "rrr.help_parallel_joint", false},
      {pal.velocity, kVelocityStyle, "rrr.legend_qdot", "rrr.help_qdot", false},
      {pal.forceEll, kForceStyle, "rrr.legend_tau", "rrr.help_tau", false},
      {pal.setpoint, LineStyle::Solid, "legend.setpoint", "rrrdyn.help_setpoint", false},
  };
  const bool rrrRobot = lab_.robot() == Robot::Rrr;
  const Entry* items = rrrRobot ? (mechanism ? rrrMech : rrrJoint) : mechanism ? mech : joint;
  const int n = rrrRobot ? (mechanism ? 6 : 5) : 7;
  const int which = mechanism ? 0 : 1;
  const float s = scale_;
  const float lh = ImGui::GetTextLineHeight() + 2.0f * s;
  float w = 0;
  for (int i = 0; i < n; ++i) w = std::max(w, ImGui::CalcTextSize(tr(items[i].name)).x);
  const std::string header = std::string(tr("opt.legend")) + "  ▾";
  float headerW = smallButtonWidth(header.c_str());
  const float headerH = ImGui::GetFrameHeight();
  const float boxW = std::max(w + 44.0f * s, headerW), boxH = headerH + n * lh + 8.0f * s;
  const float margin = 6.0f * s, ticks = 24.0f * s;  // the bottom row holds the axis tick labels
  const float fitH = ImGui::GetFrameHeight() + 8.0f * s;
  // The left corners start right of the grid's y labels, which the box would hide (drawGrid
  // ran before); a place that meets a text drawn on the panel is not free.
  const LabelLayout& gridLabels = planeLabels_[which];
  const double left = std::max(r.min.x(), gridLabels.gridLabelsRight) + margin;
  auto meetsText = [&](const Rect& b) {
    return std::any_of(avoid.begin(), avoid.end(), [&](const Rect& a) { return b.overlaps(a); });
  };
  auto corners = [&](float bw, float bh) {
    std::vector<Rect> c;
    const double x0 = left, x1 = r.max.x() - margin - bw;
    const double yb = r.max.y() - ticks - bh, yt = r.min.y() + margin;
    c.push_back(Rect{Vec2(x0, yb), Vec2(x0 + bw, yb + bh)});
    c.push_back(Rect{Vec2(x0, yt), Vec2(x0 + bw, yt + bh)});
    c.push_back(Rect{Vec2(x1, yb), Vec2(x1 + bw, yb + bh)});
    if (!opt_.showMap) c.push_back(Rect{Vec2(x1, r.min.y() + fitH), Vec2(x1 + bw, r.min.y() + fitH + bh)});
    std::vector<Rect> free;
    for (const Rect& b : c)
      if (!meetsText(b)) free.push_back(b);
    if (free.empty()) free.push_back(c.front());
    return free;
  };
  const double markerR = kLegendMarkerRadiusPx * s;
  auto covers = [&](const Rect& b) {
    int k = 0;
    for (const Vec2& m : markers)
      if (m.x() > b.min.x() - markerR && m.x() < b.max.x() + markerR && m.y() > b.min.y() - markerR &&
          m.y() < b.max.y() + markerR)
        ++k;
    return k;
  };
  auto inside = [&](const Rect& b) { return r.containsRect(b); };
  const double share = static_cast<double>(boxW) * boxH / std::max(1.0, r.size().x() * r.size().y());
  bool open = legendChoice_[which] == 1;
  Rect box;
  bool placed = false;
  if (legendChoice_[which] != 0) {
    for (const Rect& c : corners(boxW, boxH))
      if (inside(c) && covers(c) == 0) { box = c; placed = true; break; }
    if (legendChoice_[which] == -1) open = placed && share <= kLegendMaxShare;
    if (open && !placed) box = corners(boxW, boxH).front();  // unfolded by the student
  }
  // The folded legend: its header button at a corner; on a small panel full of markers (a
  // 360 px phone) it slides along the bottom row, then the top one under Fit, to the first
  // place that covers none and meets no text; where none is free, the button shrinks to "▸".
  auto placeHeader = [&](float bw) {
    for (const Rect& c : corners(bw, headerH))
      if (inside(c) && covers(c) == 0) { box = c; return true; }
    for (int row = 0; row < 2; ++row)
      for (int k = 1; k < kLegendSlideSteps; ++k) {
        const double x = left + (r.max.x() - margin - bw - left) * k / kLegendSlideSteps;
        const double y = row == 0 ? r.max.y() - ticks - headerH : r.min.y() + fitH;
        const Rect c{Vec2(x, y), Vec2(x + bw, y + headerH)};
        if (!meetsText(c) && inside(c) && covers(c) == 0) { box = c; return true; }
      }
    return false;
  };
  legendCompact_[which] = false;
  if (!open && !placeHeader(headerW)) {
    legendCompact_[which] = true;
    headerW = smallButtonWidth(kLegendCompactLabel);
    if (!placeHeader(headerW)) box = corners(headerW, headerH).front();
  }
  legendOpen_[which] = open;
  legendHeader_[which] = Rect{box.min, Vec2(box.min.x() + headerW, box.min.y() + headerH)};
  widgets_[mechanism ? "legend.mechanism" : "legend.joint"] = box;
  if (const int k = covers(box)) {
    coveredMarkers_ += k;
    coveredWhere_.push_back(mechanism ? "legend.mechanism" : "legend.joint");
  }
  // a grid label under the box is a text the legend hides: it counts with the overlapping labels
  for (const Rect& g : gridLabels.grid)
    if (g.overlaps(box)) ++planeLabels_[which].overlaps;
  if (!inside(box)) {
    ++clippedTexts_;
    clippedWhere_.push_back(mechanism ? "legend.mechanism" : "legend.joint");
  }
  if (!open) return;  // the header button is drawn by drawLegendButton, after the canvas
  const ImVec2 origin = toIm(box.min), end = toIm(box.max);
  dl->AddRectFilled(origin, end, (pal.canvas & 0x00FFFFFF) | 0xD0000000u, 4.0f);
  const Vec2 mouse(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
  for (int i = 0; i < n; ++i) {
    const float y = origin.y + headerH + 3 * s + i * lh + lh * 0.5f;
    const ImVec2 a(origin.x + 6 * s, y), b(origin.x + 32 * s, y);
    if (items[i].fill) {
      dl->AddRectFilled(ImVec2(a.x, y - 5 * s), ImVec2(b.x, y + 5 * s), items[i].col);
    } else {
      strokeScreenSegment(dl, a, b, items[i].col, 2.5f * s, items[i].style, s);
    }
    dl->AddText(ImVec2(b.x + 6 * s, y - ImGui::GetTextLineHeight() * 0.5f), pal.text, tr(items[i].name));
    const Rect row{Vec2(origin.x, y - lh * 0.5), Vec2(end.x, y + lh * 0.5)};
    if (row.contains(mouse) && ImGui::IsWindowHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
      ImGui::TextUnformatted(tr(items[i].tip));
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
}

// The legend's fold / unfold button (after the canvas, like Fit, so that it takes the click).
void App::drawLegendButton(bool mechanism) {
  const int which = mechanism ? 0 : 1;
  const std::string shown = legendCompact_[which] ? std::string(kLegendCompactLabel)
                                                  : std::string(tr("opt.legend")) + (legendOpen_[which] ? "  ▾" : "  ▸");
  const std::string label = shown + (mechanism ? "###legend_mech" : "###legend_joint");
  ImGui::SetCursorScreenPos(toIm(legendHeader_[which].min));
  if (ImGui::SmallButton(label.c_str())) legendChoice_[which] = legendOpen_[which] ? 0 : 1;
  if (legendCompact_[which] && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("opt.legend"));
  mark(mechanism ? "legend.mechanism.button" : "legend.joint.button");
}

}  // namespace fivebar::ui
