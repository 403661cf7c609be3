// The proximity map (issue 13): both planes shaded by the distance to the nearest singularity
// (the meter's measure, fivebar/proximity_map.hpp), recomputed when the design or the branch
// changes (both grids ≈ 1 ms natively, see mapCostMs), and its colour scale for the legends.
#include "ui/app.hpp"
#include "ui/draw2d.hpp"
#include "ui/strings.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace fivebar::ui {

namespace {
constexpr int kTaskMapCells = 128;   // per side of the workspace's bounding box
constexpr int kJointMapCells = 128;  // per side of [0, 2π)²
Sign orPlus(Sign s) { return s == Sign::Zero ? Sign::Plus : s; }
}  // namespace

void App::refreshProximityMaps() {
  const Branch& b = lab_.branch();
  if (mapLoci_ == lab_.lociVersion() && mapBranch_ == b) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Design& d = lab_.design();
  const double r1 = d.l1 + d.l2, r2 = d.l4 + d.l3;
  const Vec2 lo(std::max(-r1, d.l5 - r2), -std::min(r1, r2)), hi(std::min(r1, d.l5 + r2), std::min(r1, r2));
  computeTaskProximity(d, orPlus(b.working1), orPlus(b.working2), lo, hi, kTaskMapCells, kTaskMapCells, taskMap_);
  computeJointProximity(d, orPlus(b.assembly), kJointMapCells, jointMap_);
  shadeRuns(taskMap_, taskRuns_);
  shadeRuns(jointMap_, jointMapRuns_);
  mapCostMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  mapLoci_ = lab_.lociVersion();
  mapBranch_ = b;
}

// A vertical colour bar 0 … 1 at the right edge of a panel, labelled.
void App::drawProximityScale(const Rect& r) {
  const Palette& pal = palette(opt_.theme);
  DrawSink* dl = planeSink_;  // the panel's own sink: the scale is part of its figure
  const float s = scale_;
  const float th = ImGui::GetTextLineHeight();
  const float w = 12.0f * s, h = std::min(160.0f * s, static_cast<float>(r.size().y()) * 0.4f);
  const char* labels[3] = {tr("map.far"), "0.5", tr("map.singular")};
  float labelW = ImGui::CalcTextSize(tr("map.proximity")).x - w - 4.0f * s;
  for (const char* l : labels) labelW = std::max(labelW, ImGui::CalcTextSize(l).x);
  // Top right, below the Fit button, fully inside the panel.
  const float boxW = w + 4.0f * s + labelW + 8.0f * s;
  const ImVec2 a(static_cast<float>(r.max.x()) - boxW, static_cast<float>(r.min.y()) + 34.0f * s + th);
  dl->AddRectFilled(ImVec2(a.x - 4 * s, a.y - th - 6 * s),
                    ImVec2(static_cast<float>(r.max.x()) - 2 * s, a.y + h + 0.5f * th + 4 * s),
                    (pal.canvas & 0x00FFFFFFu) | 0xD0000000u, 4.0f);
  dl->AddText(ImVec2(a.x - 2 * s, a.y - th - 4 * s), pal.text, tr("map.proximity"));
  for (int k = 0; k < kProximityBands; ++k) {
    // band 0 (near a singularity) at the bottom, like the meter's 0
    const float y1 = a.y + h * (1.0f - static_cast<float>(k) / kProximityBands);
    const float y0 = a.y + h * (1.0f - static_cast<float>(k + 1) / kProximityBands);
    dl->AddRectFilled(ImVec2(a.x, y0), ImVec2(a.x + w, y1), pal.canvas);
    dl->AddRectFilled(ImVec2(a.x, y0), ImVec2(a.x + w, y1), bandColour(k, opt_.theme));
  }
  dl->AddRect(ImVec2(a.x, a.y), ImVec2(a.x + w, a.y + h), pal.gridMajor);
  dl->AddText(ImVec2(a.x + w + 4 * s, a.y - 0.5f * th), pal.textDim, labels[0]);
  dl->AddText(ImVec2(a.x + w + 4 * s, a.y + 0.5f * h - 0.5f * th), pal.textDim, labels[1]);
  dl->AddText(ImVec2(a.x + w + 4 * s, a.y + h - 0.5f * th), pal.textDim, labels[2]);
  const Vec2 mouse(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
  const Rect box{Vec2(a.x - 4 * s, a.y - th - 6 * s), Vec2(r.max.x(), a.y + h + 0.5 * th + 4 * s)};
  if (box.contains(mouse) && ImGui::IsWindowHovered())
    ImGui::SetTooltip("%s", tr("map.tip"));
}

}  // namespace fivebar::ui
