#include "ui/plot_window.hpp"

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

const char* plotModeName(PlotMode m) { return m == PlotMode::Whole ? "whole" : "fixed"; }

TimeRange PlotWindow::range(double latest, double speed) const {
  if (!std::isfinite(latest) || latest < 0.0) latest = 0.0;
  if (zoomed_) return zoom_;
  if (mode == PlotMode::Whole) return {0.0, std::max({latest, runDuration, kMinWholeSpan})};
  const double s = std::isfinite(speed) && speed > 0.0 ? speed : 1.0;
  const double w = std::max(kMinPlotSpan, fixedWallSeconds * s);
  const double t1 = std::max(latest, w);
  return {t1 - w, t1};
}

void PlotWindow::zoomAbout(double t, double factor, double latest, double speed) {
  if (!std::isfinite(t) || !std::isfinite(factor) || !(factor > 0.0)) return;
  const TimeRange r = range(latest, speed);
  const double span = std::max(kMinPlotSpan, r.span() / factor);
  const double a = r.span() > 0.0 ? (t - r.t0) / r.span() : 0.5;
  zoom_.t0 = std::max(0.0, t - a * span);  // nothing before the start of the run
  zoom_.t1 = zoom_.t0 + span;
  zoomed_ = true;
}

void PlotWindow::panBy(double dt, double latest, double speed) {
  if (!std::isfinite(dt)) return;
  const TimeRange r = range(latest, speed);
  const double shift = std::max(dt, -r.t0);  // nothing before the start of the run
  zoom_ = {r.t0 + shift, r.t1 + shift};
  zoomed_ = true;
}

}  // namespace fivebar::ui
