// Where the panels draw: a small drawing sink under src/ui/draw2d.* and the panels, so the
// same drawing code feeds the screen (ImGuiSink: an ImDrawList) and a vector figure
// (SvgSink, svg_sink.hpp), or both in one frame (TeeSink: what an SVG export uses, so the
// screen does not blink). The primitives keep ImDrawList's names and arguments on purpose:
// the panels' calls (`c.dl->AddLine(…)`) read the same on either sink.
// Coordinates are screen px; colours are ImGui's packed RGBA (IM_COL32).
#pragma once

#include "ui/theme.hpp"

#include <imgui.h>

namespace fivebar::ui {

class DrawSink {
 public:
  virtual ~DrawSink() = default;
  virtual void AddLine(const ImVec2& a, const ImVec2& b, ImU32 col, float thickness = 1.0f) = 0;
  virtual void AddRect(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding = 0.0f,
                       ImDrawFlags flags = 0, float thickness = 1.0f) = 0;
  virtual void AddRectFilled(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding = 0.0f) = 0;
  virtual void AddTriangleFilled(const ImVec2& a, const ImVec2& b, const ImVec2& c, ImU32 col) = 0;
  virtual void AddCircle(const ImVec2& center, float radius, ImU32 col, int segments = 0, float thickness = 1.0f) = 0;
  virtual void AddCircleFilled(const ImVec2& center, float radius, ImU32 col) = 0;
  virtual void AddText(const ImVec2& pos, ImU32 col, const char* text) = 0;
  virtual void PushClipRect(const ImVec2& min, const ImVec2& max, bool intersect = true) = 0;
  virtual void PopClipRect() = 0;
  virtual ImVec2 GetClipRectMin() const = 0;
  virtual ImVec2 GetClipRectMax() const = 0;
  // A polyline with a line style (dash lengths in px). The screen cuts dashes itself, only
  // inside the clip rectangle; a vector figure writes one path with a dash array.
  virtual void strokePolyline(const ImVec2* pts, int n, ImU32 col, float width, LineStyle style, float scale) = 0;
};

// Dash pattern (on, off) in screen px for a style, scaled for HiDPI (the one definition).
void dashPattern(LineStyle s, float scale, float& on, float& off);
// Clips the segment [a, b] to the rectangle r = (x0, y0, x1, y1) (Liang–Barsky); false when
// it misses it.
bool clipSegment(ImVec2& a, ImVec2& b, const ImVec4& r);

// The screen: forwards to an ImDrawList.
class ImGuiSink final : public DrawSink {
 public:
  ImGuiSink() = default;
  explicit ImGuiSink(ImDrawList* dl) : dl_(dl) {}
  void reset(ImDrawList* dl) { dl_ = dl; }
  void AddLine(const ImVec2& a, const ImVec2& b, ImU32 col, float thickness = 1.0f) override;
  void AddRect(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding = 0.0f, ImDrawFlags flags = 0,
               float thickness = 1.0f) override;
  void AddRectFilled(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding = 0.0f) override;
  void AddTriangleFilled(const ImVec2& a, const ImVec2& b, const ImVec2& c, ImU32 col) override;
  void AddCircle(const ImVec2& center, float radius, ImU32 col, int segments = 0, float thickness = 1.0f) override;
  void AddCircleFilled(const ImVec2& center, float radius, ImU32 col) override;
  void AddText(const ImVec2& pos, ImU32 col, const char* text) override;
  void PushClipRect(const ImVec2& min, const ImVec2& max, bool intersect = true) override;
  void PopClipRect() override;
  ImVec2 GetClipRectMin() const override;
  ImVec2 GetClipRectMax() const override;
  void strokePolyline(const ImVec2* pts, int n, ImU32 col, float width, LineStyle style, float scale) override;

 private:
  ImDrawList* dl_ = nullptr;
};

// Both: every call goes to `a` then `b` (the clip rectangle is `a`'s).
class TeeSink final : public DrawSink {
 public:
  TeeSink(DrawSink& a, DrawSink& b) : a_(a), b_(b) {}
  void AddLine(const ImVec2& p, const ImVec2& q, ImU32 col, float t = 1.0f) override { a_.AddLine(p, q, col, t); b_.AddLine(p, q, col, t); }
  void AddRect(const ImVec2& p, const ImVec2& q, ImU32 col, float r = 0.0f, ImDrawFlags f = 0, float t = 1.0f) override {
    a_.AddRect(p, q, col, r, f, t); b_.AddRect(p, q, col, r, f, t);
  }
  void AddRectFilled(const ImVec2& p, const ImVec2& q, ImU32 col, float r = 0.0f) override {
    a_.AddRectFilled(p, q, col, r); b_.AddRectFilled(p, q, col, r);
  }
  void AddTriangleFilled(const ImVec2& p, const ImVec2& q, const ImVec2& s, ImU32 col) override {
    a_.AddTriangleFilled(p, q, s, col); b_.AddTriangleFilled(p, q, s, col);
  }
  void AddCircle(const ImVec2& c, float r, ImU32 col, int n = 0, float t = 1.0f) override { a_.AddCircle(c, r, col, n, t); b_.AddCircle(c, r, col, n, t); }
  void AddCircleFilled(const ImVec2& c, float r, ImU32 col) override { a_.AddCircleFilled(c, r, col); b_.AddCircleFilled(c, r, col); }
  void AddText(const ImVec2& p, ImU32 col, const char* s) override { a_.AddText(p, col, s); b_.AddText(p, col, s); }
  void PushClipRect(const ImVec2& p, const ImVec2& q, bool i = true) override { a_.PushClipRect(p, q, i); b_.PushClipRect(p, q, i); }
  void PopClipRect() override { a_.PopClipRect(); b_.PopClipRect(); }
  ImVec2 GetClipRectMin() const override { return a_.GetClipRectMin(); }
  ImVec2 GetClipRectMax() const override { return a_.GetClipRectMax(); }
  void strokePolyline(const ImVec2* p, int n, ImU32 col, float w, LineStyle st, float s) override {
    a_.strokePolyline(p, n, col, w, st, s); b_.strokePolyline(p, n, col, w, st, s);
  }

 private:
  DrawSink& a_;
  DrawSink& b_;
};

}  // namespace fivebar::ui
