// A 2D view of a plane (the mechanism plane in m, the joint plane in rad) on a screen
// rectangle: world ↔ screen transforms, pan, zoom about a point, fit to a box.
// Pure logic (no ImGui), unit tested.
#pragma once

#include "fivebar/types.hpp"

namespace fivebar::ui {

struct Rect {
  Vec2 min = Vec2::Zero();  // top-left, screen px
  Vec2 max = Vec2::Zero();  // bottom-right, screen px
  Vec2 size() const { return max - min; }
  Vec2 center() const { return 0.5 * (min + max); }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.y() >= min.y() && p.x() < max.x() && p.y() < max.y();
  }
  // `o` wholly inside; edges on edges count as inside
  bool containsRect(const Rect& o) const {
    return o.min.x() >= min.x() && o.min.y() >= min.y() && o.max.x() <= max.x() && o.max.y() <= max.y();
  }
  Rect expanded(double m) const { return Rect{min - Vec2(m, m), max + Vec2(m, m)}; }
  bool overlaps(const Rect& o) const {
    return min.x() < o.max.x() && o.min.x() < max.x() && min.y() < o.max.y() && o.min.y() < max.y();
  }
};

struct Box {
  Vec2 min = Vec2::Zero();  // world units
  Vec2 max = Vec2::Zero();
};

// Limits keep a wheel storm from zooming into rounding noise or out to nothing.
constexpr double kMinPixelsPerUnit = 1e-2;
constexpr double kMaxPixelsPerUnit = 1e7;

struct View2D {
  Vec2 center = Vec2::Zero();    // world point at the rectangle's centre
  double pixelsPerUnit = 100.0;  // zoom; screen y grows downwards, world y upwards

  Vec2 toScreen(const Vec2& world, const Rect& r) const;
  Vec2 toWorld(const Vec2& screen, const Rect& r) const;
  // Moves the view with the pointer: the world point under the pointer follows it.
  void panByPixels(const Vec2& deltaScreen);
  // Zooms by `factor` keeping the world point under `screen` fixed.
  void zoomAt(const Vec2& screen, double factor, const Rect& r);
  // Shows the whole box with a margin (fraction of the rectangle) around it.
  void fit(const Box& box, const Rect& r, double margin = 0.08);
  // The world box visible in r.
  Box visible(const Rect& r) const;
};

}  // namespace fivebar::ui
