// Drawing primitives of the two plane panels, on a DrawSink (the screen's ImDrawList or an
// SVG figure, draw_sink.hpp) through a View2D: dashed polylines, ellipses (also degenerate
// and unbounded), arrows, grids, labels. Drawing only: nothing here changes the lab.
#pragma once

#include "fivebar/ellipses.hpp"
#include "ui/draw_sink.hpp"
#include "ui/theme.hpp"
#include "ui/view.hpp"

#include <imgui.h>

#include <string>
#include <vector>

namespace fivebar::ui {

inline ImVec2 toIm(const Vec2& v) { return ImVec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
inline Vec2 fromIm(const ImVec2& v) { return Vec2(v.x, v.y); }

// The labels of a plane panel this frame (issue 12: no two texts overlap). They are queued
// while the panel draws and placed together by placeLabels: the fixed ones (text blocks at
// the panel's edge) where they are asked, then each free one at the asked place or, if that
// meets a placed label, at the nearest free place around its point. One that finds none
// stays, and counts; an Optional one (a hint the picture can do without: "turn", "∞") is left
// out instead. A label drawn after placeLabels is placed at once.
enum class LabelPlace { Free, Fixed, Optional };
struct LabelLayout {
  struct Queued {
    Vec2 at;
    ImU32 col;
    std::string text;
    LabelPlace place;
  };
  std::vector<Queued> queued;
  std::vector<Rect> placed;  // screen px, the text's box
  std::vector<Rect> grid;    // the grid's tick labels (drawGrid), which the legend must not hide
  double gridLabelsRight = -1e300;  // the right edge of the grid's y labels (the left column)
  int overlaps = 0;          // labels drawn over another one
  int clipped = 0;           // labels of a point on the canvas that the canvas's edge cuts
  bool done = false;         // placeLabels has run: draw at once
  void clear() {
    queued.clear();
    placed.clear();
    grid.clear();
    gridLabelsRight = -1e300;
    overlaps = 0;
    clipped = 0;
    done = false;
  }
};

struct Canvas {
  DrawSink* dl = nullptr;  // where it draws (the name of the ImDrawList it replaced)
  Rect rect;          // screen px
  const View2D* view = nullptr;
  float scale = 1.0f; // UI scale (HiDPI)
  ImU32 plate = IM_COL32(0, 0, 0, 110);  // behind labels (theme's canvas colour, translucent)
  LabelLayout* labels = nullptr;  // where its labels are placed (null: each where it is asked)
  Vec2 toScreen(const Vec2& w) const { return view->toScreen(w, rect); }
};

// A world-space polyline with a line style. `dashPx` is the dash length in screen px.
void drawPolyline(const Canvas& c, const Vec2* pts, int n, ImU32 col, float width, LineStyle style,
                  bool closed = false);
// A screen-space segment with a line style (legends, markers).
void strokeScreenSegment(DrawSink* dl, const ImVec2& a, const ImVec2& b, ImU32 col, float width,
                         LineStyle style, float scale);
void drawSegment(const Canvas& c, const Vec2& a, const Vec2& b, ImU32 col, float width, LineStyle style);

// An ellipse centred at `center` (world), semi-axes scaled by `unitsToWorld`. A degenerate
// one is drawn as a segment; an unbounded axis as a line across the whole canvas with ∞ marks.
void drawEllipse(const Canvas& c, const Vec2& center, const Ellipse& e, double unitsToWorld, ImU32 col,
                 float width, LineStyle style, const char* label);

void drawArrow(const Canvas& c, const Vec2& from, const Vec2& to, ImU32 col, float width);
// A grid with labelled lines at "nice" spacing; `unit` is appended to labels (e.g. "m"). The
// labels' boxes go to the canvas's LabelLayout, where the legend finds them.
void drawGrid(const Canvas& c, const Palette& pal, double valueScale, const char* unit);
// Text with a translucent plate behind it for legibility over lines, at `screen` (its top-left)
// or, on a canvas with a LabelLayout, where that places it.
void drawLabel(const Canvas& c, const Vec2& screen, ImU32 col, const char* text,
               LabelPlace place = LabelPlace::Free);
// Places and draws the labels queued on `c` (see LabelLayout); before the legend, which lies
// over them.
void placeLabels(const Canvas& c);

// Reserves the rest of the window as an invisible button (left, right and middle clicks) and
// returns its screen rectangle: the canvas of a plane panel.
Rect reserveCanvas(const char* id);

// A "nice" grid step (1, 2, 5 × 10^k) of about `target` world units.
double niceStep(double target);

}  // namespace fivebar::ui
