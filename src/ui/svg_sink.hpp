// The vector-figure sink and the one SVG writer of the lab: the panels' DrawSink calls become
// SVG elements — lines and curves as <path> (touching segments of one colour merged into one
// path, dashed styles as a stroke-dasharray), text as <text>, fills of one colour merged into
// one path, clip rectangles as <clipPath> — in screen px, so a figure matches the PNG of the
// same frame. `recolour` maps each colour (the print theme: print_theme.hpp); identity if empty.
#pragma once

#include "ui/draw_sink.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fivebar::ui {

struct SvgFont {
  float pixelHeight = 13.0f;  // ImGui's font size (ascent − descent), px
  float ascent = 12.0f;       // px from the top of a line to its baseline
};

class SvgSink final : public DrawSink {
 public:
  explicit SvgSink(SvgFont font = {}, std::function<ImU32(ImU32)> recolour = {});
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

  // The elements so far (open clip groups closed), and their <clipPath> definitions.
  std::string body() const;
  const std::string& defs() const { return defs_; }
  bool empty() const { return body_.empty() && pendingStroke_.empty() && pendingFill_.empty(); }
  // Clip ids must be unique in a document: each sink of one document gets its own prefix.
  void setIdPrefix(const std::string& p) { idPrefix_ = p; }

 private:
  void flush();
  ImVec4 grownClip() const;
  std::string paint(const char* attr, ImU32 col) const;  // fill="#rrggbb" fill-opacity=".."
  ImU32 map(ImU32 col) const { return recolour_ ? recolour_(col) : col; }

  SvgFont font_;
  std::function<ImU32(ImU32)> recolour_;
  std::string body_, defs_, idPrefix_ = "c";
  std::vector<ImVec4> clips_;  // x0, y0, x1, y1
  int clipCount_ = 0;
  // Pending merged stroke: consecutive AddLine calls that continue one another.
  std::string pendingStroke_;
  ImU32 strokeCol_ = 0;
  float strokeWidth_ = 0.0f;
  ImVec2 strokeEnd_{0, 0};      // where the last AddLine ended (unclipped)
  ImVec2 strokeWritten_{0, 0};  // the last point written into the path
  std::optional<ImVec2> strokeLast_;  // a point skipped (closer than kMinStepPx), kept for the end
  // Pending merged fill: consecutive square AddRectFilled calls of one colour.
  std::string pendingFill_;
  ImU32 fillCol_ = 0;
};

// A named panel of a figure: its screen rectangle and what its sink drew.
struct SvgPanel {
  std::string id;  // "mechanism", "joint", "plots"
  ImVec4 rect;     // screen px: x0, y0, x1, y1
  const SvgSink* sink;
};

// The whole SVG document: the union of the panels' rectangles as its viewBox, one <g id=…>
// per panel, over a background of `background` (packed RGBA).
std::string svgDocument(const std::vector<SvgPanel>& panels, ImU32 background, const std::string& title);

// Numbers as the writer prints them (at most 2 decimals, no trailing zeros).
std::string svgNumber(double v);

}  // namespace fivebar::ui
