// The time axis of the plots: which simulated seconds [t0, t1] are shown. Pure logic.
//   whole (default): the whole run [0, max(latest, run duration)], growing with the run —
//                    a lesson sets the run duration, so Fig. 8's 500 s are on screen at once;
//   fixed:           the last `fixedWallSeconds` of wall time at the current speed, i.e.
//                    width = fixedWallSeconds × speed simulated s (10× speed, 10 s → 100 s);
//   zoomed:          the user zoomed (wheel) or panned (drag): that range (never before t = 0),
//                    until reset.
// Pause freezes `latest` where it was.
#pragma once

#include <string>

namespace fivebar::ui {

enum class PlotMode { Whole, Fixed };
const char* plotModeName(PlotMode m);  // "whole" / "fixed"

constexpr double kMinPlotSpan = 0.05;      // s: zooming in stops here
constexpr double kDefaultFixedWall = 10.0; // wall s shown by the fixed window
constexpr double kMinWholeSpan = 1.0;      // s: the whole-run window before anything ran

struct TimeRange {
  double t0 = 0.0, t1 = 1.0;
  double span() const { return t1 - t0; }
};

class PlotWindow {
 public:
  PlotMode mode = PlotMode::Whole;
  double fixedWallSeconds = kDefaultFixedWall;  // wall s, fixed mode
  double runDuration = 0.0;                     // s, from a scenario/lesson (0: none)

  // The range to show for the newest sample time `latest` and the speed (sim s per wall s).
  TimeRange range(double latest, double speed) const;
  bool zoomed() const { return zoomed_; }
  // Wheel: zoom by `factor` (> 1 = in) keeping time t under the pointer.
  void zoomAbout(double t, double factor, double latest, double speed);
  // Drag: shift by dt simulated seconds (positive = later).
  void panBy(double dt, double latest, double speed);
  void resetZoom() { zoomed_ = false; }

 private:
  bool zoomed_ = false;
  TimeRange zoom_;
};

}  // namespace fivebar::ui
