// The events of a run as the plots mark them: each change of the setpoint θd or of the
// external force f between consecutive plot samples, at the later sample's time. Pure logic.
#pragma once

#include "ui/history.hpp"

#include <vector>

namespace fivebar::ui {

enum class PlotEventKind { Setpoint, Force };
struct PlotEvent {
  double t = 0.0;  // s
  PlotEventKind kind = PlotEventKind::Setpoint;
};

// Events among samples [first, last) of the ring, oldest first; at most maxEvents.
void findPlotEvents(const Ring<PlotSample>& ring, std::size_t first, std::size_t last, std::vector<PlotEvent>& out,
                    std::size_t maxEvents = 64);

}  // namespace fivebar::ui
