#include "ui/draw2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace fivebar::ui {

namespace {

bool finiteV(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

double niceStep(double target) {
  if (!(target > 0.0) || !std::isfinite(target)) return 1.0;
  const double e = std::pow(10.0, std::floor(std::log10(target)));
  const double m = target / e;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * e;
}

void drawPolyline(const Canvas& c, const Vec2* pts, int n, ImU32 col, float width, LineStyle style,
                  bool closed) {
  if (n < 2) return;
  std::vector<ImVec2> s;
  s.reserve(static_cast<size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    if (!finiteV(pts[i])) continue;
    s.push_back(toIm(c.toScreen(pts[i])));
  }
  if (closed && !s.empty()) s.push_back(s.front());
  c.dl->strokePolyline(s.data(), static_cast<int>(s.size()), col, width, style, c.scale);
}

void strokeScreenSegment(DrawSink* dl, const ImVec2& a, const ImVec2& b, ImU32 col, float width,
                         LineStyle style, float scale) {
  const ImVec2 p[2] = {a, b};
  dl->strokePolyline(p, 2, col, width, style, scale);
}

void drawSegment(const Canvas& c, const Vec2& a, const Vec2& b, ImU32 col, float width, LineStyle style) {
  const Vec2 p[2] = {a, b};
  drawPolyline(c, p, 2, col, width, style);
}

void drawEllipse(const Canvas& c, const Vec2& center, const Ellipse& e, double k, ImU32 col, float width,
                 LineStyle style, const char* label) {
  if (!finiteV(center) || !(k > 0.0)) return;
  const Vec2 u = e.major.dir, v = e.minor.dir;
  if (e.major.unbounded) {
    // {x : |M x| = 1} with M of rank ≤ 1: a strip between two lines along the unbounded
    // direction (a single line when the other semi-axis is zero too). Clip to the canvas.
    const Box vis = c.view->visible(c.rect);
    const double reach = (vis.max - vis.min).norm() + (center - 0.5 * (vis.min + vis.max)).norm();
    const double b = e.minor.unbounded ? 0.0 : e.minor.length * k;
    const int lines = b > 0.0 ? 2 : 1;
    for (int i = 0; i < lines; ++i) {
      const Vec2 off = (i == 0 ? b : -b) * v;
      drawSegment(c, center + off - reach * u, center + off + reach * u, col, width, style);
    }
    // "∞" marks where the lines leave the canvas, in both directions.
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      Vec2 s = c.toScreen(center);
      const Vec2 sd = (c.toScreen(center + u) - c.toScreen(center)).normalized() * sgn;
      double tMax = 1e9;
      for (int ax = 0; ax < 2; ++ax) {
        if (std::fabs(sd[ax]) < 1e-12) continue;
        const double lim = sd[ax] > 0 ? c.rect.max[ax] - 18.0 * c.scale : c.rect.min[ax] + 18.0 * c.scale;
        tMax = std::min(tMax, (lim - s[ax]) / sd[ax]);
      }
      if (tMax > 0 && tMax < 1e8) {
        s += tMax * sd;
        drawLabel(c, s + Vec2(-5 * c.scale, -8 * c.scale), col, "∞", LabelPlace::Optional);
      }
    }
    if (label) drawLabel(c, c.toScreen(center) + Vec2(6 * c.scale, 6 * c.scale), col, label);
    return;
  }
  const double a = e.major.length * k, b = e.minor.length * k;
  if (!(a > 0.0)) {
    // both axes zero: a point
    c.dl->AddCircleFilled(toIm(c.toScreen(center)), 2.5f * c.scale, col);
    return;
  }
  constexpr int kSegments = 96;
  Vec2 pts[kSegments + 1];
  for (int i = 0; i <= kSegments; ++i) {
    const double t = kTwoPi * i / kSegments;
    pts[i] = center + a * std::cos(t) * u + b * std::sin(t) * v;
  }
  if (b == 0.0) {
    drawSegment(c, center - a * u, center + a * u, col, width * 1.4f, style);  // a segment
  } else {
    drawPolyline(c, pts, kSegments + 1, col, width, style);
  }
  if (label) {
    const Vec2 tip = c.toScreen(center + a * u);
    drawLabel(c, tip + Vec2(4 * c.scale, -16 * c.scale), col, label);
  }
}

void drawArrow(const Canvas& c, const Vec2& from, const Vec2& to, ImU32 col, float width) {
  const Vec2 a = c.toScreen(from), b = c.toScreen(to);
  const Vec2 d = b - a;
  const double len = d.norm();
  if (!(len > 1.0) || !std::isfinite(len)) return;
  const Vec2 u = d / len, n = perp(u);
  const double head = std::min(len * 0.4, 12.0 * c.scale);
  c.dl->AddLine(toIm(a), toIm(b - u * head * 0.8), col, width);
  c.dl->AddTriangleFilled(toIm(b), toIm(b - u * head + n * head * 0.45), toIm(b - u * head - n * head * 0.45),
                          col);
}

namespace {

constexpr float kXLabelRowPx = 17.0f;       // the grid's x labels: the bottom row, this high
constexpr double kAnchorSlackPx = 10.0;     // a label asked this far off the canvas is still its point's
constexpr double kLeaderMinHeights = 1.2;   // a label moved further, in text heights, gets a leader

// A label box wholly on the canvas.
bool onCanvas(const Canvas& c, const Rect& b) { return c.rect.containsRect(b); }

}  // namespace

void drawGrid(const Canvas& c, const Palette& pal, double valueScale, const char* unit) {
  const View2D& v = *c.view;
  const Box vis = v.visible(c.rect);
  const double stepShown = niceStep(90.0 * c.scale / v.pixelsPerUnit * valueScale);
  const double step = stepShown / valueScale;
  char buf[48];
  for (int ax = 0; ax < 2; ++ax) {
    const double lo = std::ceil(vis.min[ax] / step), hi = std::floor(vis.max[ax] / step);
    if (hi - lo > 400) break;  // zoomed out to nonsense: skip the grid
    for (double k = lo; k <= hi; k += 1.0) {
      const double w = k * step;
      Vec2 p0 = vis.min, p1 = vis.max;
      p0[ax] = p1[ax] = w;
      const bool zero = std::fabs(w) < 0.5 * step;
      c.dl->AddLine(toIm(c.toScreen(p0)), toIm(c.toScreen(p1)), zero ? pal.axis : pal.grid,
                    zero ? 1.5f * c.scale : 1.0f);
      std::snprintf(buf, sizeof buf, "%g%s", std::round(k * stepShown * 1e9) / 1e9 + 0.0, unit);
      const Vec2 s = c.toScreen(p0);
      const Vec2 at = ax == 0 ? Vec2(s.x() + 3 * c.scale, c.rect.max.y() - kXLabelRowPx * c.scale)
                              : Vec2(c.rect.min.x() + 3 * c.scale, s.y() - 16 * c.scale);
      const ImVec2 size = ImGui::CalcTextSize(buf);
      const Rect box{at, at + Vec2(size.x, size.y)};
      // a label the canvas's edge would cut is left out, and so is a y label reaching into
      // the bottom row, which is the x labels'
      if (!onCanvas(c, box) || (ax == 1 && box.max.y() > c.rect.max.y() - kXLabelRowPx * c.scale)) continue;
      c.dl->AddText(toIm(at), pal.textDim, buf);
      if (c.labels) {
        c.labels->grid.push_back(box);
        if (ax == 1) c.labels->gridLabelsRight = std::max(c.labels->gridLabelsRight, box.max.x());
      }
    }
  }
}

namespace {

bool meetsPlaced(const LabelLayout& l, const Rect& box) {
  for (const Rect& o : l.placed)
    if (box.overlaps(o)) return true;
  return false;
}

// Whether a label asked at `asked` belongs on the canvas: its point is on it (labels are asked
// up and right of their point, about 7 px off; a point panned off the canvas takes its label).
bool anchoredOnCanvas(const Canvas& c, const Vec2& asked) {
  return c.rect.expanded(kAnchorSlackPx * c.scale).containsRect(Rect{asked, asked});
}

// Where a free label goes: the asked place if it is on the canvas and meets no placed label,
// else the nearest such one of: k lines below or above it, or mirrored to the left of its
// point or half its width further right, and k - 1 lines below or above, k = 1 … 4. (A label
// at the right edge is mirrored to the left of its point rather than cut.)
Vec2 freePlace(const Canvas& c, const Vec2& asked, const Vec2& size) {
  const Rect box{asked, asked + size};
  const bool keepOn = anchoredOnCanvas(c, asked);
  const bool free = !c.labels || !meetsPlaced(*c.labels, box);
  if (free && (onCanvas(c, box) || !keepOn)) return asked;
  const double line = size.y() + 2.0 * c.scale, left = -size.x() - 14.0 * c.scale, right = 0.5 * size.x() + 4.0 * c.scale;
  // nearest first: the point's own side, then the mirrored side, one line further each round
  for (int k = 1; k <= 4; ++k)
    for (const Vec2& d : {Vec2(0, k * line), Vec2(0, -k * line), Vec2(left, (k - 1) * line), Vec2(left, -(k - 1) * line),
                          Vec2(right, (k - 1) * line), Vec2(right, -(k - 1) * line)}) {
      const Rect moved{asked + d, asked + d + size};
      if (keepOn && !onCanvas(c, moved)) continue;
      if (!c.labels || !meetsPlaced(*c.labels, moved)) return moved.min;
    }
  return asked;
}

void drawPlacedLabel(const Canvas& c, const Vec2& asked, ImU32 col, const char* text, LabelPlace place) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const Vec2 sz(size.x, size.y);
  const Vec2 s = place == LabelPlace::Fixed ? asked : freePlace(c, asked, sz);
  if (c.labels) {
    const Rect box{s, s + sz};
    const bool meets = meetsPlaced(*c.labels, box);
    const bool cut = !onCanvas(c, box) && anchoredOnCanvas(c, asked);
    if ((meets || cut) && place == LabelPlace::Optional) return;
    if (meets) ++c.labels->overlaps;
    if (cut) ++c.labels->clipped;
    c.labels->placed.push_back(box);
  }
  const ImVec2 p = toIm(s);
  // A label that ends more than kLeaderMinHeights text heights from the place it was asked at, beside its
  // point (a crowded phone panel: two lines off), keeps a thin leader to that place, so that it
  // is still read as that point's.
  const Vec2 nearest(std::clamp(asked.x(), s.x(), s.x() + sz.x()), std::clamp(asked.y(), s.y(), s.y() + sz.y()));
  if ((nearest - asked).norm() > kLeaderMinHeights * sz.y())
    c.dl->AddLine(toIm(asked), toIm(nearest), (col & 0x00FFFFFFu) | 0xA0000000u, 1.0f * c.scale);
  c.dl->AddRectFilled(ImVec2(p.x - 2, p.y - 1), ImVec2(p.x + size.x + 2, p.y + size.y + 1),
                      c.plate, 3.0f);
  c.dl->AddText(p, col, text);
}

}  // namespace

void drawLabel(const Canvas& c, const Vec2& asked, ImU32 col, const char* text, LabelPlace place) {
  if (c.labels && !c.labels->done) c.labels->queued.push_back({asked, col, text, place});
  else drawPlacedLabel(c, asked, col, text, place);
}

void placeLabels(const Canvas& c) {
  if (!c.labels || c.labels->done) return;
  c.labels->done = true;
  for (const LabelPlace pass : {LabelPlace::Fixed, LabelPlace::Free, LabelPlace::Optional})
    for (const LabelLayout::Queued& q : c.labels->queued)
      if (q.place == pass) drawPlacedLabel(c, q.at, q.col, q.text.c_str(), q.place);
  c.labels->queued.clear();
}

Rect reserveCanvas(const char* id) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  sz.x = std::max(sz.x, 8.0f);
  sz.y = std::max(sz.y, 8.0f);
  ImGui::InvisibleButton(id, sz, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                     ImGuiButtonFlags_MouseButtonMiddle);
  return Rect{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
}

}  // namespace fivebar::ui
