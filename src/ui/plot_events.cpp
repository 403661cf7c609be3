#include "ui/plot_events.hpp"

namespace fivebar::ui {

void findPlotEvents(const Ring<PlotSample>& ring, std::size_t first, std::size_t last, std::vector<PlotEvent>& out,
                    std::size_t maxEvents) {
  out.clear();
  if (last > ring.size()) last = ring.size();
  for (std::size_t i = first == 0 ? 1 : first; i < last && out.size() < maxEvents; ++i) {
    const PlotSample& a = ring[i - 1];
    const PlotSample& b = ring[i];
    if (a.thetaD[0] != b.thetaD[0] || a.thetaD[1] != b.thetaD[1]) out.push_back({b.t, PlotEventKind::Setpoint});
    if ((a.force[0] != b.force[0] || a.force[1] != b.force[1]) && out.size() < maxEvents)
      out.push_back({b.t, PlotEventKind::Force});
  }
}

}  // namespace fivebar::ui
