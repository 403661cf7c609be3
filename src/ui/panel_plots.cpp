// Plots window (paper Fig. 2b) of the robot shown: for each joint i, θdi (green) and θi (red)
// above, τi (blue) below; the 3-RRR adds its wrench (fx, fy above, mz below). What is plotted is
// data (plot_series.hpp, one builder per robot); one routine here draws any box of it.
// The time axis is a PlotWindow (plot_window.hpp): the whole run by default, or a fixed window
// that scales with the speed; the wheel zooms in time about the pointer, a drag pans, a
// double-click goes back. Tick labels are laid out from their measured text (ticks.hpp); every
// setpoint or force change is a labelled vertical marker (plot_events.hpp); hovering reads the
// values. Pause freezes the window's end; the record goes on.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/plot_decimate.hpp"
#include "ui/plot_events.hpp"
#include "ui/plot_series.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"
#include "ui/ticks.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace fivebar::ui {

namespace {

struct PlotArea {
  Rect r;
  double t0, t1, y0, y1;
  Vec2 toScreen(double t, double y) const {
    return Vec2(r.min.x() + (t - t0) / (t1 - t0) * r.size().x(), r.max.y() - (y - y0) / (y1 - y0) * r.size().y());
  }
};

double textWidth(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }
double textHeight(const std::string&) { return ImGui::GetTextLineHeight(); }

ImU32 roleColour(const Palette& pal, PlotRole role) {
  switch (role) {
    case PlotRole::Setpoint: return pal.plotSetpoint;
    case PlotRole::Angle: return pal.plotTheta;
    case PlotRole::Torque: return pal.plotTau;
    case PlotRole::ForceX: return pal.forceArrow;
    case PlotRole::ForceY: return pal.velocity;
    case PlotRole::Moment: return pal.forceArrow;
  }
  return pal.text;
}

const char* roleUnit(PlotRole role) {
  switch (role) {
    case PlotRole::Torque:
    case PlotRole::Moment: return " [N·m]";
    case PlotRole::ForceX:
    case PlotRole::ForceY: return " [N]";
    default: return "";
  }
}

// One box of the grid: its series over [t0, t1], y from their range, the title as the legend
// (each name in its line's colour), the event markers and the hover line.
void drawPlotBox(DrawSink* dl, const Palette& pal, const PlotData& d, const PlotBox& box, const Rect& r, double t0,
                 double t1, float scale, bool degrees, double hoverT, bool timeLabels) {
  dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  dl->AddRect(toIm(r.min), toIm(r.max), pal.gridMajor);
  const double k = box.angle && degrees ? 180.0 / kPi : 1.0;
  double lo = 1e300, hi = -1e300;
  for (int si : box.series)
    for (double v : d.series[static_cast<std::size_t>(si)].v) {
      lo = std::min(lo, v * k);
      hi = std::max(hi, v * k);
    }
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) { lo = -1; hi = 1; }
  const double pad = std::max((hi - lo) * 0.08, box.angle ? 1e-3 * k : 1e-4);
  lo -= pad;
  hi += pad;
  const PlotArea a{r, t0, t1, lo, hi};
  const float th = ImGui::GetTextLineHeight();
  // The title (the legend): right of the y labels where it fits, else as far left as it must.
  std::vector<std::pair<std::string, ImU32>> words;
  double titleW = 0.0;
  for (std::size_t i = 0; i < box.series.size(); ++i) {
    const PlotSeries& s = d.series[static_cast<std::size_t>(box.series[i])];
    std::string w = s.name + (i + 1 < box.series.size() ? "," : roleUnit(s.role));
    if (i + 1 < box.series.size()) w += " ";
    titleW += textWidth(w);
    words.emplace_back(std::move(w), roleColour(pal, s.role));
  }
  const double titleX = std::max(r.min.x() + 2.0 * scale, std::min(r.min.x() + 60.0 * scale, r.max.x() - titleW - 2.0 * scale));
  const std::vector<Tick> yTicks = layoutTicks(lo, hi, r.size().y(), textHeight, 4.0 * scale, 5);
  double labelW = 0.0;
  for (const Tick& tk : yTicks) labelW = std::max(labelW, textWidth(tk.label));
  // y ticks: labels from their measured height, never overlapping; on the lower row the
  // bottom line is the time labels', so y labels stay above it; under a title that reaches
  // over the labels' column, they stay below it.
  const double yLabelsBottom = timeLabels ? r.max.y() - th - 2.0 * scale : r.max.y();
  const double yLabelsTop = titleX < r.min.x() + 2.0 * scale + labelW + 4.0 * scale ? r.min.y() + th + 2.0 * scale : r.min.y();
  for (const Tick& tk : yTicks) {
    const Vec2 p = a.toScreen(t0, tk.value);
    dl->AddLine(toIm(p), toIm(Vec2(r.max.x(), p.y())), pal.grid);
    const double y = p.y() - 0.5 * th;  // centred on its line; a label that would not fit is left out
    if (y < yLabelsTop || y + th > yLabelsBottom) continue;
    dl->AddText(ImVec2(static_cast<float>(r.min.x() + 2 * scale), static_cast<float>(y)), pal.textDim, tk.label.c_str());
  }
  // t ticks along the bottom edge (labels only on the lower row of plots, and only in a box
  // with room for them under the title line: a phone's boxes can be two lines high)
  const bool roomForTimeLabels = r.size().y() >= 2.0 * th + 4.0 * scale;
  for (const Tick& tk : layoutTicks(t0, t1, r.size().x(), textWidth, 8.0 * scale, 10)) {
    const Vec2 p = a.toScreen(tk.value, lo);
    dl->AddLine(toIm(Vec2(p.x(), r.min.y())), toIm(Vec2(p.x(), r.max.y())), pal.grid);
    if (!timeLabels || !roomForTimeLabels) continue;
    const double x = std::min(p.x() - 0.5 * tk.extent, r.max.x() - tk.extent);
    if (x < r.min.x() + 2.0 * scale) continue;
    dl->AddText(ImVec2(static_cast<float>(x), static_cast<float>(r.max.y()) - th - 1.0f), pal.textDim, tk.label.c_str());
  }
  dl->PushClipRect(toIm(r.min), toIm(r.max), true);
  float x = static_cast<float>(titleX);
  for (const auto& [w, col] : words) {
    dl->AddText(ImVec2(x, static_cast<float>(r.min.y() + 2 * scale)), col, w.c_str());
    x += static_cast<float>(textWidth(w));
  }
  // Event markers: a vertical dotted line with its label ("θd" setpoint, "f" force).
  for (const PlotEvent& e : d.events) {
    if (e.t < t0 || e.t > t1) continue;
    const ImU32 col = e.kind == PlotEventKind::Setpoint ? pal.plotSetpoint : pal.forceArrow;
    const Vec2 top = a.toScreen(e.t, hi), bottom = a.toScreen(e.t, lo);
    strokeScreenSegment(dl, toIm(top), toIm(bottom), col, 1.2f * scale, LineStyle::Dotted, scale);
    const char* label = e.kind == PlotEventKind::Setpoint ? "θd" : "f";
    if (r.size().y() < 3.0 * th + 4.0 * scale) continue;  // its label would meet the title or the t labels
    dl->AddText(ImVec2(static_cast<float>(top.x() + 3 * scale), static_cast<float>(r.min.y() + th + 3 * scale)), col,
                label);
  }
  // Through every sample of the window, reduced to what each pixel column shows
  // (plot_decimate.hpp: at 20× the window holds ~12,000 samples).
  std::vector<ImVec2> pts, shown;
  for (int si : box.series) {
    const PlotSeries& s = d.series[static_cast<std::size_t>(si)];
    pts.clear();
    shown.clear();
    for (std::size_t i = 0; i < s.v.size() && i < d.t.size(); ++i) pts.push_back(toIm(a.toScreen(d.t[i], s.v[i] * k)));
    decimateColumns(pts.data(), static_cast<int>(pts.size()), static_cast<float>(r.min.x()), 1.0f, shown);
    const ImU32 col = roleColour(pal, s.role);
    for (std::size_t i = 1; i < shown.size(); ++i) dl->AddLine(shown[i - 1], shown[i], col, 1.8f * scale);
  }
  if (std::isfinite(hoverT) && hoverT >= t0 && hoverT <= t1) {
    const Vec2 top = a.toScreen(hoverT, hi), bottom = a.toScreen(hoverT, lo);
    dl->AddLine(toIm(top), toIm(bottom), pal.textDim);
  }
  dl->PopClipRect();
}

// The hover read-out: the sample nearest t, one line per box, then the series no box draws.
std::string hoverText(const PlotData& d, double t, bool degrees) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i)
    if (std::fabs(d.t[i] - t) < std::fabs(d.t[best] - t)) best = i;
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.3f s", d.t[best]);
  std::string out = buf;
  std::vector<bool> inBox(d.series.size(), false);
  auto value = [&](std::size_t si, bool angle) {
    const PlotSeries& s = d.series[si];
    const double v = s.v[best] * (angle && degrees ? 180.0 / kPi : 1.0);
    std::snprintf(buf, sizeof buf, angle ? "%s %.5f" : "%s %+.4g", s.name.c_str(), v);
    return std::string(buf);
  };
  for (const PlotBox& b : d.boxes) {
    out += "\n";
    for (std::size_t i = 0; i < b.series.size(); ++i) {
      const std::size_t si = static_cast<std::size_t>(b.series[i]);
      inBox[si] = true;
      out += (i ? "  " : "") + value(si, b.angle);
    }
    if (!b.series.empty()) out += roleUnit(d.series[static_cast<std::size_t>(b.series.back())].role);
  }
  std::string rest;
  for (std::size_t si = 0; si < d.series.size(); ++si)
    if (!inBox[si]) rest += (rest.empty() ? "" : "  ") + value(si, false) + roleUnit(d.series[si].role);
  if (!rest.empty()) out += "\n" + rest;
  return out;
}

}  // namespace

void App::drawPlotsWindow() {
  const Palette& pal = palette(opt_.theme);
  const bool rrrRobot = lab_.robot() == Robot::Rrr;
  // The row wraps where the window is narrow (360 CSS px phones); a radio button is as wide as
  // a checkbox with the same label.
  ImGui::Checkbox(trLabel("plots.pause", "pause").c_str(), &opt_.plotsPaused);
  mark("plots.pause");
  int mode = plotWindow_.mode == PlotMode::Whole ? 0 : 1;
  const std::string wholeLabel = trLabel("plots.whole", "whole"), lastLabel = trLabel("plots.last", "last");
  sameLineIfFits(checkboxWidth(wholeLabel.c_str()));
  if (ImGui::RadioButton(wholeLabel.c_str(), &mode, 0)) {
    plotWindow_.mode = PlotMode::Whole;
    plotWindow_.resetZoom();
  }
  mark("plots.whole");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("plots.whole_tip"));
  sameLineIfFits(checkboxWidth(lastLabel.c_str()));
  if (ImGui::RadioButton(lastLabel.c_str(), &mode, 1)) {
    plotWindow_.mode = PlotMode::Fixed;
    plotWindow_.resetZoom();
  }
  mark("plots.fixed");
  sameLineIfFits(ImGui::GetFontSize() * 6);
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
    const std::string unzoom = trLabel("plots.unzoom", "unzoom");
    sameLineIfFits(smallButtonWidth(unzoom.c_str()));
    if (ImGui::SmallButton(unzoom.c_str())) plotWindow_.resetZoom();
    mark("plots.unzoom");
  }
  // The hint on the controls' line where it fits; on a narrow window (a phone) it would take
  // a line from the plots: the slider's tooltip says it instead.
  if (fitsOnLine(ImGui::CalcTextSize(tr("plots.hint")).x)) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", tr("plots.hint"));
  } else if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", tr("plots.hint"));
  }

  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  sz.x = std::max(sz.x, 40.0f);
  sz.y = std::max(sz.y, 40.0f);
  ImGui::InvisibleButton("##plots", sz);
  plotsRect_ = Rect{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
  const bool hovered = ImGui::IsItemHovered();
  // The time window: pause freezes "now" where it was.
  static double frozenEnd = 0.0;
  const Ring<PlotSample>& ring = lab_.plots();
  const Ring<rrr::Outputs>& rrrRing = lab_.rrrSamples();
  const PlotSample* tail = rrrRobot ? nullptr : ring.latestUnstored();
  const double latest = rrrRobot ? (rrrRing.empty() ? 0.0 : rrrRing.back().t)
                                 : tail ? tail->t : ring.empty() ? 0.0 : ring.back().t;
  if (!opt_.plotsPaused) frozenEnd = latest;
  const float gap = 4.0f * scale_;
  const int cols = rrrRobot ? 4 : 2, rows = 2;
  const float cw = (sz.x - gap * static_cast<float>(cols - 1)) / static_cast<float>(cols);
  const float ch = (sz.y - gap * static_cast<float>(rows - 1)) / static_cast<float>(rows);
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  // Pointer → time: the column under the pointer (the plots side by side share the axis).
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
  static PlotData data;  // reused frame to frame (its columns keep their memory)
  std::size_t first = 0, last = 0;
  if (rrrRobot) {
    plotWindowIndices(rrrRing, t0, t1, first, last);
    buildRrrPlots(rrrRing, first, last, data);
  } else {
    plotWindowIndices(ring, t0, t1, first, last);
    const PlotSample* shownTail = tail && tail->t <= t1 && last == ring.size() ? tail : nullptr;
    buildFiveBarPlots(ring, first, last, shownTail, data);
  }
  DrawSink* dl = panelSink(FigurePanel::Plots, plotsRect_);
  double hoverT = NAN;
  if (hovered) hoverT = timeAt(win, mouse.x());
  for (std::size_t b = 0; b < data.boxes.size(); ++b) {
    const int row = static_cast<int>(b) / data.columns, col = static_cast<int>(b) % data.columns;
    const float x = p0.x + static_cast<float>(col) * (cw + gap), y = p0.y + static_cast<float>(row) * (ch + gap);
    drawPlotBox(dl, pal, data, data.boxes[b], Rect{Vec2(x, y), Vec2(x + cw, y + ch)}, t0, t1, scale_, opt_.degrees,
                hoverT, row == rows - 1);
  }
  if (hovered && std::isfinite(hoverT) && !data.t.empty())
    ImGui::SetTooltip("%s", hoverText(data, hoverT, opt_.degrees).c_str());
}

}  // namespace fivebar::ui
