#include "ui/plot_series.hpp"

#include <algorithm>

namespace fivebar::ui {

namespace {

int addSeries(PlotData& d, const char* name, PlotRole role, std::size_t n) {
  PlotSeries s;
  s.name = name;
  s.role = role;
  s.v.reserve(n);
  d.series.push_back(std::move(s));
  return static_cast<int>(d.series.size()) - 1;
}

void clearData(PlotData& d) {
  d.t.clear();
  d.series.clear();
  d.boxes.clear();
  d.events.clear();
}

}  // namespace

int findSeries(const PlotData& d, const std::string& name) {
  for (std::size_t i = 0; i < d.series.size(); ++i)
    if (d.series[i].name == name) return static_cast<int>(i);
  return -1;
}

void buildFiveBarPlots(const Ring<PlotSample>& ring, std::size_t first, std::size_t last, const PlotSample* tail,
                       PlotData& out) {
  clearData(out);
  last = std::min(last, ring.size());
  first = std::min(first, last);
  const std::size_t n = last - first + (tail ? 1 : 0);
  out.columns = 2;
  const int d1 = addSeries(out, "θ1d", PlotRole::Setpoint, n), q1 = addSeries(out, "θ1", PlotRole::Angle, n);
  const int d2 = addSeries(out, "θ2d", PlotRole::Setpoint, n), q2 = addSeries(out, "θ2", PlotRole::Angle, n);
  const int t1 = addSeries(out, "τ1", PlotRole::Torque, n), t2 = addSeries(out, "τ2", PlotRole::Torque, n);
  // the force at P: no box draws it (its changes are the markers), the read-out shows it
  const int fx = addSeries(out, "fx", PlotRole::ForceX, n), fy = addSeries(out, "fy", PlotRole::ForceY, n);
  out.t.reserve(n);
  auto push = [&](const PlotSample& s) {
    out.t.push_back(s.t);
    out.series[d1].v.push_back(s.thetaD[0]);
    out.series[q1].v.push_back(s.theta[0]);
    out.series[d2].v.push_back(s.thetaD[1]);
    out.series[q2].v.push_back(s.theta[1]);
    out.series[t1].v.push_back(s.tau[0]);
    out.series[t2].v.push_back(s.tau[1]);
    out.series[fx].v.push_back(s.force[0]);
    out.series[fy].v.push_back(s.force[1]);
  };
  for (std::size_t i = first; i < last; ++i) push(ring[i]);
  if (tail && last > first) push(*tail);  // the line ends at "now"
  out.boxes = {{{d1, q1}, true}, {{d2, q2}, true}, {{t1}, false}, {{t2}, false}};
  findPlotEvents(ring, 0, ring.size(), out.events);
  if (tail && !ring.empty()) {  // a change in the newest, not yet stored, sample
    const PlotSample& b = ring.back();
    if (b.thetaD[0] != tail->thetaD[0] || b.thetaD[1] != tail->thetaD[1]) out.events.push_back({tail->t, PlotEventKind::Setpoint});
    if (b.force[0] != tail->force[0] || b.force[1] != tail->force[1]) out.events.push_back({tail->t, PlotEventKind::Force});
  }
}

void buildRrrPlots(const Ring<rrr::Outputs>& ring, std::size_t first, std::size_t last, PlotData& out) {
  clearData(out);
  last = std::min(last, ring.size());
  first = std::min(first, last);
  const std::size_t count = last - first;
  const std::size_t stride = count > kMaxPlotSamples ? (count + kMaxPlotSamples - 1) / kMaxPlotSamples : 1;
  const std::size_t n = count / stride + 2;
  out.columns = 4;
  static const char* const kSetpoint[3] = {"θ1d", "θ2d", "θ3d"};
  static const char* const kTheta[3] = {"θ1", "θ2", "θ3"};
  static const char* const kTau[3] = {"τ1", "τ2", "τ3"};
  int d[3], q[3], tau[3];
  for (int j = 0; j < 3; ++j) {
    d[j] = addSeries(out, kSetpoint[j], PlotRole::Setpoint, n);
    q[j] = addSeries(out, kTheta[j], PlotRole::Angle, n);
  }
  for (int j = 0; j < 3; ++j) tau[j] = addSeries(out, kTau[j], PlotRole::Torque, n);
  const int fx = addSeries(out, "fx", PlotRole::ForceX, n), fy = addSeries(out, "fy", PlotRole::ForceY, n);
  const int mz = addSeries(out, "mz", PlotRole::Moment, n);
  out.t.reserve(n);
  auto push = [&](const rrr::Outputs& o) {
    out.t.push_back(o.t);
    for (int j = 0; j < 3; ++j) {
      out.series[d[j]].v.push_back(o.setpoint[j]);
      out.series[q[j]].v.push_back(o.theta[j]);
      out.series[tau[j]].v.push_back(o.tau[j]);
    }
    out.series[fx].v.push_back(o.wrench.x());
    out.series[fy].v.push_back(o.wrench.y());
    out.series[mz].v.push_back(o.wrench.z());
  };
  for (std::size_t i = first; i < last; i += stride) push(ring[i]);
  if (count > 0 && (count - 1) % stride != 0) push(ring[last - 1]);  // the newest sample always
  out.boxes = {{{d[0], q[0]}, true}, {{d[1], q[1]}, true}, {{d[2], q[2]}, true}, {{fx, fy}, false},
               {{tau[0]}, false},    {{tau[1]}, false},    {{tau[2]}, false},    {{mz}, false}};
  findRrrPlotEvents(ring, 0, ring.size(), out.events);
}

void findRrrPlotEvents(const Ring<rrr::Outputs>& ring, std::size_t first, std::size_t last,
                       std::vector<PlotEvent>& out, std::size_t maxEvents) {
  out.clear();
  if (last > ring.size()) last = ring.size();
  for (std::size_t i = first == 0 ? 1 : first; i < last && out.size() < maxEvents; ++i) {
    const rrr::Outputs& a = ring[i - 1];
    const rrr::Outputs& b = ring[i];
    if (a.setpoint != b.setpoint) out.push_back({b.t, PlotEventKind::Setpoint});
    if (a.wrench != b.wrench && out.size() < maxEvents) out.push_back({b.t, PlotEventKind::Force});
  }
}

}  // namespace fivebar::ui
