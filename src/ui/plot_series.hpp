// The time plots of either robot as data (paper Fig. 2b for the five-bar, the same plots for the
// 3-RRR's three joints and its wrench): one time column, named value columns ("series") and
// the plot boxes of the grid, each a title and the series it draws. Built here from a robot's
// recorded run, drawn by one routine (panel_plots.cpp) that knows no robot. Pure logic.
//
//   five-bar (2 × 2):  θ1d, θ1 | θ2d, θ2          3-RRR (2 × 4):  θ1d, θ1 | θ2d, θ2 | θ3d, θ3 | fx, fy
//                      τ1      | τ2                               τ1      | τ2      | τ3      | mz
// Every joint uses the same roles (θd green, θ red, τ blue: theme.hpp's plot colours), so joint
// i looks the same in each robot; the wrench: fx and mz in the force arrow's colour, fy in the
// velocity ellipse's. The box title, coloured word by word, is the legend.
#pragma once

#include "fivebar/rrr/simulation.hpp"
#include "ui/history.hpp"
#include "ui/plot_events.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace fivebar::ui {

// What a series is: its colour in the plots and its unit (angles are shown in ° or rad).
enum class PlotRole { Setpoint, Angle, Torque, ForceX, ForceY, Moment };

struct PlotSeries {
  std::string name;      // "θ1d", "τ3", "fx": the tooltip's and the title's word
  PlotRole role = PlotRole::Angle;
  std::vector<double> v;  // one value per PlotData::t (rad, N·m, N)
};

struct PlotBox {
  std::vector<int> series;  // indices into PlotData::series, drawn in this order
  bool angle = false;       // values in rad (shown in ° when the lab shows degrees)
};

struct PlotData {
  std::vector<double> t;            // s, increasing
  std::vector<PlotSeries> series;
  std::vector<PlotBox> boxes;       // row-major, `columns` per row
  int columns = 2;
  std::vector<PlotEvent> events;    // setpoint / force changes of the whole record
};

// Samples at most this many (evenly strided, the last one always) of a window: the 3-RRR's
// record holds up to 60,000 samples and the series are built every frame.
constexpr std::size_t kMaxPlotSamples = 12000;

// [first, last) of the samples of `ring` that a window [t0, t1] shows, with one sample more on
// each side (the line reaches the box's edges). Works for any ring of samples with `.t`.
template <class T>
void plotWindowIndices(const Ring<T>& ring, double t0, double t1, std::size_t& first, std::size_t& last) {
  first = 0;
  last = ring.size();
  while (first < last && ring[first].t < t0) ++first;
  if (first > 0) --first;
  while (last > first && ring[last - 1].t > t1) --last;
  if (last < ring.size()) ++last;
}

// The five-bar's plots from its plot ring: samples [first, last), then `tail` (the newest sample
// the decimating ring did not store) when not null. Events of the whole ring, the tail's too.
void buildFiveBarPlots(const Ring<PlotSample>& ring, std::size_t first, std::size_t last, const PlotSample* tail,
                       PlotData& out);
// The 3-RRR's plots from its recorded run (Session::rrrSamples()): θd1..3, θ1..3, τ1..3 and the
// wrench (fx, fy, mz) of samples [first, last), at most kMaxPlotSamples of them.
void buildRrrPlots(const Ring<rrr::Outputs>& ring, std::size_t first, std::size_t last, PlotData& out);
// Changes of the 3-RRR's setpoint or wrench between consecutive samples [first, last).
void findRrrPlotEvents(const Ring<rrr::Outputs>& ring, std::size_t first, std::size_t last,
                       std::vector<PlotEvent>& out, std::size_t maxEvents = 64);

// Index of the series named `name` in `d`, or -1.
int findSeries(const PlotData& d, const std::string& name);

}  // namespace fivebar::ui
