// Plots window (paper Fig. 2b): θdi (green) and θi (red) above, τi below, for i = 1, 2,
// scrolling over the last few seconds, autoscaled, pausable; hovering reads the values.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

void drawOnePlot(ImDrawList* dl, const Palette& pal, const Ring<PlotSample>& ring, std::size_t first,
                 std::size_t last, int joint, Series series, const Rect& r, double t0, double t1, float scale,
                 const char* title, bool degrees, double hoverT) {
  dl->AddRectFilled(toIm(r.min), toIm(r.max), pal.canvas);
  dl->AddRect(toIm(r.min), toIm(r.max), pal.gridMajor);
  const double k = series == Series::Angle && degrees ? 180.0 / kPi : 1.0;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = first; i < last; ++i) {
    const PlotSample& s = ring[i];
    if (series == Series::Angle) {
      lo = std::min({lo, s.theta[joint] * k, s.thetaD[joint] * k});
      hi = std::max({hi, s.theta[joint] * k, s.thetaD[joint] * k});
    } else {
      lo = std::min(lo, s.tau[joint]);
      hi = std::max(hi, s.tau[joint]);
    }
  }
  if (!(lo <= hi)) { lo = -1; hi = 1; }
  const double pad = std::max((hi - lo) * 0.08, series == Series::Angle ? 1e-3 * k : 1e-4);
  lo -= pad;
  hi += pad;
  const PlotArea a{r, t0, t1, lo, hi};
  // y grid with labels
  const double step = niceStep((hi - lo) / 3.0);
  char buf[64];
  for (double y = std::ceil(lo / step) * step; y <= hi; y += step) {
    const Vec2 p = a.toScreen(t0, y);
    dl->AddLine(toIm(p), toIm(Vec2(r.max.x(), p.y())), pal.grid);
    std::snprintf(buf, sizeof buf, "%g", std::round(y / step) * step + 0.0);
    dl->AddText(ImVec2(static_cast<float>(r.min.x() + 2 * scale), static_cast<float>(p.y() - 14 * scale)), pal.textDim, buf);
  }
  dl->AddText(ImVec2(static_cast<float>(r.min.x() + 60 * scale), static_cast<float>(r.min.y() + 2 * scale)), pal.text, title);
  auto line = [&](auto value, ImU32 col) {
    ImVec2 prev{};
    bool have = false;
    for (std::size_t i = first; i < last; ++i) {
      const ImVec2 p = toIm(a.toScreen(ring[i].t, value(ring[i])));
      if (have) dl->AddLine(prev, p, col, 1.8f * scale);
      prev = p;
      have = true;
    }
  };
  dl->PushClipRect(toIm(r.min), toIm(r.max), true);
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
  const Palette& pal = palette(opt_.theme);
  const Ring<PlotSample>& ring = lab_.plots();
  ImGui::Checkbox("pause plots", &opt_.plotsPaused);
  ImGui::SameLine();
  float w = static_cast<float>(opt_.plotWindow);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::SliderFloat("window", &w, 1.0f, 120.0f, "%.0f s", ImGuiSliderFlags_Logarithmic)) opt_.plotWindow = w;
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.plotSetpoint), "θd");
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.plotTheta), "θ");
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.plotTau), "τ");
  ImGui::SameLine();
  ImGui::TextDisabled("%zu samples", ring.size());

  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  sz.x = std::max(sz.x, 40.0f);
  sz.y = std::max(sz.y, 40.0f);
  ImGui::InvisibleButton("##plots", sz);
  plotsRect_ = Rect{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
  const bool hovered = ImGui::IsItemHovered();
  // The time window: the latest samples, or frozen where it was when paused.
  static double frozenEnd = 0.0;
  const double latest = ring.empty() ? 0.0 : ring.back().t;
  if (!opt_.plotsPaused) frozenEnd = latest;
  const double t1 = std::max(frozenEnd, opt_.plotWindow), t0 = t1 - opt_.plotWindow;
  std::size_t first = 0, last = ring.size();
  while (first < last && ring[first].t < t0) ++first;
  while (last > first && ring[last - 1].t > t1) --last;
  const float gap = 4.0f * scale_;
  const float cw = (sz.x - gap) * 0.5f, ch = (sz.y - gap) * 0.5f;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const Vec2 mouse(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
  double hoverT = NAN;
  if (hovered) {
    const double fx = std::fmod(mouse.x() - p0.x, cw + gap) / cw;
    if (fx >= 0 && fx <= 1) hoverT = t0 + fx * (t1 - t0);
  }
  const char* titles[2][2] = {{"θ1d, θ1", "θ2d, θ2"}, {"τ1 [N·m]", "τ2 [N·m]"}};
  for (int row = 0; row < 2; ++row)
    for (int joint = 0; joint < 2; ++joint) {
      const Rect r{Vec2(p0.x + joint * (cw + gap), p0.y + row * (ch + gap)),
                   Vec2(p0.x + joint * (cw + gap) + cw, p0.y + row * (ch + gap) + ch)};
      drawOnePlot(dl, pal, ring, first, last, joint, row == 0 ? Series::Angle : Series::Torque, r, t0, t1, scale_,
                  titles[row][joint], opt_.degrees, hoverT);
    }
  if (hovered && std::isfinite(hoverT) && last > first) {
    std::size_t best = first;
    for (std::size_t i = first; i < last; ++i)
      if (std::fabs(ring[i].t - hoverT) < std::fabs(ring[best].t - hoverT)) best = i;
    const PlotSample& s = ring[best];
    const double k = opt_.degrees ? 180.0 / kPi : 1.0;
    ImGui::SetTooltip("t = %.3f s\nθ1d %.5f  θ1 %.5f\nθ2d %.5f  θ2 %.5f\nτ1 %+.5f  τ2 %+.5f N·m", s.t,
                      s.thetaD[0] * k, s.theta[0] * k, s.thetaD[1] * k, s.theta[1] * k, s.tau[0], s.tau[1]);
  }
}

void App::drawStatusLine() {
  const Palette& pal = palette(opt_.theme);
  const Kinetostatics& k = lab_.kinetostatics();
  const ImU32 kindCol = k.kind == SingularityKind::Regular ? pal.ok
                      : k.kind == SingularityKind::Parallel ? pal.parallel : pal.serial;
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kindCol), "%s", singularityName(k.kind));
  ImGui::SameLine();
  ImGui::Text("det A %+.3e  det B %+.3e", k.m.detA, k.m.detB);
  ImGui::SameLine();
  const float prox = static_cast<float>(std::min(k.parallelProximity, k.serialProximityMin));
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImGui::ColorConvertU32ToFloat4(prox < 0.05f ? pal.error : prox < 0.2f ? pal.warning : pal.ok));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", prox);
  ImGui::ProgressBar(std::clamp(prox, 0.0f, 1.0f), ImVec2(ImGui::GetFontSize() * 6, 0), buf);
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Distance to the nearest singularity (0 = on it): the smaller of the parallel and serial proximities");
  ImGui::SameLine();
  ImGui::Text("t = %.2f s %s", lab_.simTime(), lab_.running() ? "▶ running" : lab_.simulationActive() ? "■ paused" : "");
  ImGui::SameLine();
  ImGui::TextDisabled("%.0f FPS %.2f ms", stats_.fps, stats_.lastFrameCpuMs);
  if (const ControlStatus cs = lab_.simOutputs().control; lab_.simulationActive() && (cs.saturated || cs.regularised)) {
    ImGui::SameLine();  // where the law is not delivered exactly (the CSV's control_limited column)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.warning), "%s",
                       cs.regularised ? "controller regularised (singular demand)" : "torque limit active");
  }
  const Message* m = lab_.lastMessage();
  if (m && lab_.wallClock() - m->wallTime < 8.0) {
    ImGui::SameLine();
    const ImU32 col = m->severity == Severity::Error ? pal.error : m->severity == Severity::Warning ? pal.warning : pal.text;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(col), "  %s", m->text.c_str());
  }
}

}  // namespace fivebar::ui
