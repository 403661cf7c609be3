// Plots window (paper Fig. 2b): θdi (green) and θi (red) above, τi (blue) below, for i = 1, 2.
// The time axis is a PlotWindow (plot_window.hpp): the whole run by default, or a fixed window
// that scales with the speed; the wheel zooms in time about the pointer, a drag pans, a
// double-click goes back. Tick labels are laid out from their measured text (ticks.hpp); every
// setpoint or force change is a labelled vertical marker (plot_events.hpp); hovering reads the
// values.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/plot_decimate.hpp"
#include "ui/plot_events.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"
#include "ui/ticks.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace fivebar::ui {

namespace {

enum class Series { Angle, Torque };

struct PlotArea {
  Rect r;
  double t0, t1, y0, y1;
  Vec2 toScreen(double t, double y) const {
    return Vec2(r.min.x() + (t - t0) / (t1 - t0) * r.size().x(), r.max.y() - (y - y0) / (y1 - y0) * r.size().y());
  }
};

double textWidth(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }
double textHeight(const std::string&) { return ImGui::GetTextLineHeight(); }

struct PlotInput {
  const Ring<PlotSample>* ring;
  std::size_t first, last;
  const PlotSample* tail;  // the newest sample when the decimating ring did not store it
  const std::vector<PlotEvent>* events;
};

void drawOnePlot(DrawSink* dl, const Palette& pal, const PlotInput& in, int joint, Series series, const Rect& r,
                 double t0, double t1, float scale, const char* title, bool degrees, double hoverT, bool timeLabels) {
  dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  dl->AddRect(toIm(r.min), toIm(r.max), pal.gridMajor);
  const Ring<PlotSample>& ring = *in.ring;
  const double k = series == Series::Angle && degrees ? 180.0 / kPi : 1.0;
  double lo = 1e300, hi = -1e300;
  auto extend = [&](const PlotSample& s) {
    if (series == Series::Angle) {
      lo = std::min({lo, s.theta[joint] * k, s.thetaD[joint] * k});
      hi = std::max({hi, s.theta[joint] * k, s.thetaD[joint] * k});
    } else {
      lo = std::min(lo, s.tau[joint]);
      hi = std::max(hi, s.tau[joint]);
    }
  };
  for (std::size_t i = in.first; i < in.last; ++i) extend(ring[i]);
  if (in.tail) extend(*in.tail);
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) { lo = -1; hi = 1; }
  const double pad = std::max((hi - lo) * 0.08, series == Series::Angle ? 1e-3 * k : 1e-4);
  lo -= pad;
  hi += pad;
  const PlotArea a{r, t0, t1, lo, hi};
  const float th = ImGui::GetTextLineHeight();
  // y ticks: labels from their measured height, never overlapping; on the lower row the
  // bottom line is the time labels', so y labels stay above it.
  const double yLabelsBottom = timeLabels ? r.max.y() - th - 2.0 * scale : r.max.y();
  for (const Tick& tk : layoutTicks(lo, hi, r.size().y(), textHeight, 4.0 * scale, 5)) {
    const Vec2 p = a.toScreen(t0, tk.value);
    dl->AddLine(toIm(p), toIm(Vec2(r.max.x(), p.y())), pal.grid);
    const double y = p.y() - 0.5 * th;  // centred on its line; a label that would not fit is left out
    if (y < r.min.y() || y + th > yLabelsBottom) continue;
    dl->AddText(ImVec2(static_cast<float>(r.min.x() + 2 * scale), static_cast<float>(y)), pal.textDim, tk.label.c_str());
  }
  // t ticks along the bottom edge (labels only on the lower row of plots)
  for (const Tick& tk : layoutTicks(t0, t1, r.size().x(), textWidth, 8.0 * scale, 10)) {
    const Vec2 p = a.toScreen(tk.value, lo);
    dl->AddLine(toIm(Vec2(p.x(), r.min.y())), toIm(Vec2(p.x(), r.max.y())), pal.grid);
    if (!timeLabels) continue;
    const double x = std::min(p.x() - 0.5 * tk.extent, r.max.x() - tk.extent);
    if (x < r.min.x() + 2.0 * scale) continue;
    dl->AddText(ImVec2(static_cast<float>(x), static_cast<float>(r.max.y()) - th - 1.0f), pal.textDim, tk.label.c_str());
  }
  dl->AddText(ImVec2(static_cast<float>(r.min.x() + 60 * scale), static_cast<float>(r.min.y() + 2 * scale)), pal.text, title);
  dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  // Event markers: a vertical dotted line with its label ("θd" setpoint, "f" force).
  for (const PlotEvent& e : *in.events) {
    if (e.t < t0 || e.t > t1) continue;
    const ImU32 col = e.kind == PlotEventKind::Setpoint ? pal.plotSetpoint : pal.forceArrow;
    const Vec2 top = a.toScreen(e.t, hi), bottom = a.toScreen(e.t, lo);
    strokeScreenSegment(dl, toIm(top), toIm(bottom), col, 1.2f * scale, LineStyle::Dotted, scale);
    const char* label = e.kind == PlotEventKind::Setpoint ? "θd" : "f";
    dl->AddText(ImVec2(static_cast<float>(top.x() + 3 * scale), static_cast<float>(r.min.y() + th + 3 * scale)), col,
                label);
  }
  // Through every sample in the window, the tail included, reduced to what each pixel column
  // shows (plot_decimate.hpp: at 20× the window holds ~12,000 samples).
  std::vector<ImVec2> pts, shown;
  auto line = [&](auto value, ImU32 col) {
    pts.clear();
    shown.clear();
    for (std::size_t i = in.first; i < in.last; ++i) pts.push_back(toIm(a.toScreen(ring[i].t, value(ring[i]))));
    if (in.tail && !pts.empty()) pts.push_back(toIm(a.toScreen(in.tail->t, value(*in.tail))));
    decimateColumns(pts.data(), static_cast<int>(pts.size()), static_cast<float>(r.min.x()), 1.0f, shown);
    for (std::size_t i = 1; i < shown.size(); ++i) dl->AddLine(shown[i - 1], shown[i], col, 1.8f * scale);
  };
  if (series == Series::Angle) {
    line([&](const PlotSample& s) { return s.thetaD[joint] * k; }, pal.plotSetpoint);
    line([&](const PlotSample& s) { return s.theta[joint] * k; }, pal.plotTheta);
  } else {
    line([&](const PlotSample& s) { return s.tau[joint]; }, pal.plotTau);
  }
  if (std::isfinite(hoverT) && hoverT >= t0 && hoverT <= t1) {
    const Vec2 top = a.toScreen(hoverT, hi), bottom = a.toScreen(hoverT, lo);
    dl->AddLine(toIm(top), toIm(bottom), pal.textDim);
  }
  dl->PopClipRect();
}

}  // namespace

void App::drawPlotsWindow() {
  if (lab_.robot() == Robot::Rrr) {  // no run to plot before the 3-RRR's dynamics (issue 16)
    ImGui::TextWrapped("%s", kRrrNoDynamicsNote);
    return;
  }
  const Palette& pal = palette(opt_.theme);
  const Ring<PlotSample>& ring = lab_.plots();
  ImGui::Checkbox(trLabel("plots.pause", "pause").c_str(), &opt_.plotsPaused);
  mark("plots.pause");
  ImGui::SameLine();
  int mode = plotWindow_.mode == PlotMode::Whole ? 0 : 1;
  if (ImGui::RadioButton(trLabel("plots.whole", "whole").c_str(), &mode, 0)) {
    plotWindow_.mode = PlotMode::Whole;
    plotWindow_.resetZoom();
  }
  mark("plots.whole");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("plots.whole_tip"));
  ImGui::SameLine();
  if (ImGui::RadioButton(trLabel("plots.last", "last").c_str(), &mode, 1)) {
    plotWindow_.mode = PlotMode::Fixed;
    plotWindow_.resetZoom();
  }
  mark("plots.fixed");
  ImGui::SameLine();
  float w = static_cast<float>(plotWindow_.fixedWallSeconds);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  if (ImGui::SliderFloat("##window", &w, 1.0f, 60.0f, tr("plots.window_fmt"), ImGuiSliderFlags_Logarithmic)) {
    plotWindow_.fixedWallSeconds = w;
    plotWindow_.mode = PlotMode::Fixed;
    plotWindow_.resetZoom();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(tr("plots.window_tip"), w, lab_.speed(), w * lab_.speed());
  if (plotWindow_.zoomed()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(trLabel("plots.unzoom", "unzoom").c_str())) plotWindow_.resetZoom();
    mark("plots.unzoom");
  }
  sameLineIfFits(ImGui::CalcTextSize(tr("plots.hint")).x);
  ImGui::TextDisabled("%s", tr("plots.hint"));

  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  sz.x = std::max(sz.x, 40.0f);
  sz.y = std::max(sz.y, 40.0f);
  ImGui::InvisibleButton("##plots", sz);
  plotsRect_ = Rect{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
  const bool hovered = ImGui::IsItemHovered();
  // The time window: pause freezes "now" where it was.
  static double frozenEnd = 0.0;
  const PlotSample* tail = ring.latestUnstored();
  const double latest = tail ? tail->t : ring.empty() ? 0.0 : ring.back().t;
  if (!opt_.plotsPaused) frozenEnd = latest;
  const float gap = 4.0f * scale_;
  const float cw = (sz.x - gap) * 0.5f, ch = (sz.y - gap) * 0.5f;
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  // Pointer → time: the column under the pointer (two plots side by side).
  auto timeAt = [&](const TimeRange& range, double x) {
    const double fx = std::clamp(std::fmod(x - p0.x, cw + gap) / cw, 0.0, 1.0);
    return range.t0 + fx * range.span();
  };
  TimeRange win = plotWindow_.range(frozenEnd, lab_.speed());
  if (hovered && io.MouseWheel != 0.0f)
    plotWindow_.zoomAbout(timeAt(win, mouse.x()), std::pow(1.2, io.MouseWheel), frozenEnd, lab_.speed());
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f) && io.MouseDelta.x != 0.0f)
    plotWindow_.panBy(-io.MouseDelta.x / cw * win.span(), frozenEnd, lab_.speed());
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) plotWindow_.resetZoom();
  win = plotWindow_.range(frozenEnd, lab_.speed());
  const double t0 = win.t0, t1 = win.t1;
  std::size_t first = 0, last = ring.size();
  while (first < last && ring[first].t < t0) ++first;
  if (first > 0) --first;  // one sample before the window, so the line reaches its left edge
  while (last > first && ring[last - 1].t > t1) --last;
  if (last < ring.size()) ++last;
  const PlotSample* shownTail = tail && tail->t <= t1 && last == ring.size() ? tail : nullptr;
  std::vector<PlotEvent> events;
  findPlotEvents(ring, 0, ring.size(), events);
  if (tail && !ring.empty()) {  // a change in the newest, not yet stored, sample
    const PlotSample& b = ring.back();
    if (b.thetaD[0] != tail->thetaD[0] || b.thetaD[1] != tail->thetaD[1]) events.push_back({tail->t, PlotEventKind::Setpoint});
    if (b.force[0] != tail->force[0] || b.force[1] != tail->force[1]) events.push_back({tail->t, PlotEventKind::Force});
  }
  const PlotInput in{&ring, first, last, shownTail, &events};
  DrawSink* dl = panelSink(FigurePanel::Plots, plotsRect_);
  double hoverT = NAN;
  if (hovered) hoverT = timeAt(win, mouse.x());
  const char* titles[2][2] = {{"θ1d, θ1", "θ2d, θ2"}, {"τ1 [N·m]", "τ2 [N·m]"}};
  for (int row = 0; row < 2; ++row)
    for (int joint = 0; joint < 2; ++joint) {
      const Rect r{Vec2(p0.x + joint * (cw + gap), p0.y + row * (ch + gap)),
                   Vec2(p0.x + joint * (cw + gap) + cw, p0.y + row * (ch + gap) + ch)};
      drawOnePlot(dl, pal, in, joint, row == 0 ? Series::Angle : Series::Torque, r, t0, t1, scale_,
                  titles[row][joint], opt_.degrees, hoverT, row == 1);
    }
  if (hovered && std::isfinite(hoverT) && last > first) {
    std::size_t best = first;
    for (std::size_t i = first; i < last; ++i)
      if (std::fabs(ring[i].t - hoverT) < std::fabs(ring[best].t - hoverT)) best = i;
    const PlotSample& s = ring[best];
    const double k = opt_.degrees ? 180.0 / kPi : 1.0;
    ImGui::SetTooltip("t = %.3f s\nθ1d %.5f  θ1 %.5f\nθ2d %.5f  θ2 %.5f\nτ1 %+.3e  τ2 %+.3e N·m\nf = (%.4g, %.4g) N",
                      s.t, s.thetaD[0] * k, s.theta[0] * k, s.thetaD[1] * k, s.theta[1] * k, s.tau[0], s.tau[1],
                      s.force[0], s.force[1]);
  }
}

}  // namespace fivebar::ui
