// The screen sink: DrawSink calls forwarded to an ImDrawList, and the dashing of styled
// polylines in screen px (draw_sink.hpp).
#include "ui/draw_sink.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

bool clipSegment(ImVec2& a, ImVec2& b, const ImVec4& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - r.x, r.z - a.x, a.y - r.y, r.w - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const ImVec2 a0 = a;
  a = ImVec2(static_cast<float>(a0.x + t0 * dx), static_cast<float>(a0.y + t0 * dy));
  b = ImVec2(static_cast<float>(a0.x + t1 * dx), static_cast<float>(a0.y + t1 * dy));
  return true;
}

void dashPattern(LineStyle s, float scale, float& on, float& off) {
  switch (s) {
    case LineStyle::Solid: on = 1e9f; off = 0.0f; break;
    case LineStyle::Dashed: on = 9.0f * scale; off = 6.0f * scale; break;
    case LineStyle::Dotted: on = 2.0f * scale; off = 4.0f * scale; break;
  }
}

void ImGuiSink::AddLine(const ImVec2& a, const ImVec2& b, ImU32 col, float thickness) { dl_->AddLine(a, b, col, thickness); }
void ImGuiSink::AddRect(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding, ImDrawFlags flags, float thickness) {
  dl_->AddRect(a, b, col, rounding, flags, thickness);
}
void ImGuiSink::AddRectFilled(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding) {
  dl_->AddRectFilled(a, b, col, rounding);
}
void ImGuiSink::AddTriangleFilled(const ImVec2& a, const ImVec2& b, const ImVec2& c, ImU32 col) {
  dl_->AddTriangleFilled(a, b, c, col);
}
void ImGuiSink::AddCircle(const ImVec2& center, float radius, ImU32 col, int segments, float thickness) {
  dl_->AddCircle(center, radius, col, segments, thickness);
}
void ImGuiSink::AddCircleFilled(const ImVec2& center, float radius, ImU32 col) { dl_->AddCircleFilled(center, radius, col); }
void ImGuiSink::AddText(const ImVec2& pos, ImU32 col, const char* text) { dl_->AddText(pos, col, text); }
void ImGuiSink::PushClipRect(const ImVec2& min, const ImVec2& max, bool intersect) { dl_->PushClipRect(min, max, intersect); }
void ImGuiSink::PopClipRect() { dl_->PopClipRect(); }
ImVec2 ImGuiSink::GetClipRectMin() const { return dl_->GetClipRectMin(); }
ImVec2 ImGuiSink::GetClipRectMax() const { return dl_->GetClipRectMax(); }

// A dash pattern that continues across vertices. Dashes are cut only inside the clip
// rectangle: zoomed far in, a locus segment can be a million pixels long, and dashing all of
// it would cost millions of primitives.
void ImGuiSink::strokePolyline(const ImVec2* p, int n, ImU32 col, float width, LineStyle style, float scale) {
  if (n < 2) return;
  if (style == LineStyle::Solid) {
    dl_->AddPolyline(p, n, col, ImDrawFlags_None, width);
    return;
  }
  float on = 0, off = 0;
  dashPattern(style, scale, on, off);
  bool drawing = true;
  float left = on;
  const ImVec2 cmin = dl_->GetClipRectMin(), cmax = dl_->GetClipRectMax();
  const ImVec4 clip(cmin.x - 2.0f, cmin.y - 2.0f, cmax.x + 2.0f, cmax.y + 2.0f);
  for (int i = 1; i < n; ++i) {
    ImVec2 a = p[i - 1];
    ImVec2 b = p[i];
    if (!clipSegment(a, b, clip)) continue;
    float segLen = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    if (!(segLen > 0.0f)) continue;
    const ImVec2 dir((b.x - a.x) / segLen, (b.y - a.y) / segLen);
    while (segLen > 0.0f) {
      const float run = std::min(left, segLen);
      const ImVec2 e(a.x + dir.x * run, a.y + dir.y * run);
      if (drawing) dl_->AddLine(a, e, col, width);
      a = e;
      segLen -= run;
      left -= run;
      if (left <= 0.0f) {
        drawing = !drawing;
        left = drawing ? on : off;
      }
    }
  }
}

}  // namespace fivebar::ui
