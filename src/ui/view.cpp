#include "ui/view.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

Vec2 View2D::toScreen(const Vec2& w, const Rect& r) const {
  const Vec2 c = r.center();
  return Vec2(c.x() + (w.x() - center.x()) * pixelsPerUnit, c.y() - (w.y() - center.y()) * pixelsPerUnit);
}

Vec2 View2D::toWorld(const Vec2& s, const Rect& r) const {
  const Vec2 c = r.center();
  return Vec2(center.x() + (s.x() - c.x()) / pixelsPerUnit, center.y() - (s.y() - c.y()) / pixelsPerUnit);
}

void View2D::panByPixels(const Vec2& d) {
  if (!std::isfinite(d.x()) || !std::isfinite(d.y())) return;
  center.x() -= d.x() / pixelsPerUnit;
  center.y() += d.y() / pixelsPerUnit;
}

void View2D::zoomAt(const Vec2& s, double factor, const Rect& r) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  const Vec2 before = toWorld(s, r);
  pixelsPerUnit = std::clamp(pixelsPerUnit * factor, kMinPixelsPerUnit, kMaxPixelsPerUnit);
  const Vec2 after = toWorld(s, r);
  center += before - after;
}

void View2D::fit(const Box& b, const Rect& r, double margin) {
  const Vec2 extent = (b.max - b.min).cwiseMax(Vec2(1e-9, 1e-9));
  const Vec2 avail = r.size() * (1.0 - 2.0 * margin);
  if (avail.x() <= 0.0 || avail.y() <= 0.0) return;
  pixelsPerUnit = std::clamp(std::min(avail.x() / extent.x(), avail.y() / extent.y()),
                             kMinPixelsPerUnit, kMaxPixelsPerUnit);
  center = 0.5 * (b.min + b.max);
}

Box View2D::visible(const Rect& r) const {
  const Vec2 a = toWorld(r.min, r), b = toWorld(r.max, r);
  return Box{a.cwiseMin(b), a.cwiseMax(b)};
}

}  // namespace fivebar::ui
