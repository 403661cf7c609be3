// The plots as data (src/ui/plot_series.hpp): the series built from each robot's record hold the
// recorded values sample for sample, in the boxes of the grid (five-bar 2 × 2, 3-RRR 2 × 4), with
// the events where the setpoint or the wrench changed; a long 3-RRR record is strided to at most
// kMaxPlotSamples with its first and newest sample kept; the window indices take one sample
// beyond each edge.
#include "ui/plot_series.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::ui;

namespace {

constexpr std::size_t kSamples = 500;    // a 5 s record at the 10 ms plot period
constexpr std::size_t kSetpointAt = 100; // the sample where θd changes
constexpr std::size_t kWrenchAt = 200;   // the sample where the wrench is applied
constexpr std::size_t kLongRecord = 30000;

rrr::Outputs rrrSample(std::size_t i) {
  rrr::Outputs o;
  o.t = 0.01 * static_cast<double>(i);
  const double x = static_cast<double>(i);
  o.theta = rrr::Vec3(0.1 + 1e-3 * x, -0.2 + 2e-3 * x, 0.3 - 3e-3 * x);
  o.setpoint = i < kSetpointAt ? rrr::Vec3(0.1, -0.2, 0.3) : rrr::Vec3(0.5, -0.4, 0.6);
  o.tau = rrr::Vec3(std::sin(x), std::cos(x), 1e-3 * x);
  o.wrench = i < kWrenchAt ? rrr::Vec3::Zero() : rrr::Vec3(10.0, -5.0, 0.25);
  return o;
}

Ring<rrr::Outputs> rrrRecord(std::size_t n) {
  Ring<rrr::Outputs> r(kCsvCapacity);  // as Session::rrrSamples()
  for (std::size_t i = 0; i < n; ++i) r.push(rrrSample(i));
  return r;
}

const PlotSeries& series(const PlotData& d, const std::string& name) {
  const int i = findSeries(d, name);
  INFO(name);
  REQUIRE(i >= 0);
  return d.series[static_cast<std::size_t>(i)];
}

std::vector<std::string> boxNames(const PlotData& d, std::size_t box) {
  std::vector<std::string> v;
  for (int i : d.boxes[box].series) v.push_back(d.series[static_cast<std::size_t>(i)].name);
  return v;
}

}  // namespace

TEST_CASE("plot series 3-RRR: the three theta series hold the recorded values - setpoints torques and wrench too") {
  const Ring<rrr::Outputs> ring = rrrRecord(kSamples);
  PlotData d;
  buildRrrPlots(ring, 0, ring.size(), d);
  REQUIRE(d.t.size() == kSamples);
  for (const PlotSeries& s : d.series) REQUIRE(s.v.size() == kSamples);
  const char* theta[3] = {"θ1", "θ2", "θ3"};
  const char* setpoint[3] = {"θ1d", "θ2d", "θ3d"};
  const char* tau[3] = {"τ1", "τ2", "τ3"};
  for (std::size_t i = 0; i < kSamples; ++i) {
    const rrr::Outputs& o = ring[i];
    CHECK(d.t[i] == o.t);
    for (int j = 0; j < 3; ++j) {
      CHECK(series(d, theta[j]).v[i] == o.theta[j]);  // bit for bit: the builder copies
      CHECK(series(d, setpoint[j]).v[i] == o.setpoint[j]);
      CHECK(series(d, tau[j]).v[i] == o.tau[j]);
    }
    CHECK(series(d, "fx").v[i] == o.wrench.x());
    CHECK(series(d, "fy").v[i] == o.wrench.y());
    CHECK(series(d, "mz").v[i] == o.wrench.z());
  }
  // the grid: a column per joint (θd, θ above, τ below) and the wrench's column
  REQUIRE(d.columns == 4);
  REQUIRE(d.boxes.size() == 8);
  CHECK(boxNames(d, 0) == std::vector<std::string>{"θ1d", "θ1"});
  CHECK(boxNames(d, 2) == std::vector<std::string>{"θ3d", "θ3"});
  CHECK(boxNames(d, 3) == std::vector<std::string>{"fx", "fy"});
  CHECK(boxNames(d, 4) == std::vector<std::string>{"τ1"});
  CHECK(boxNames(d, 7) == std::vector<std::string>{"mz"});
  for (int b = 0; b < 3; ++b) CHECK(d.boxes[static_cast<std::size_t>(b)].angle);
  for (int b = 3; b < 8; ++b) CHECK_FALSE(d.boxes[static_cast<std::size_t>(b)].angle);
  // the same roles per joint index as the five-bar's (θd, θ, τ colours)
  for (int j = 0; j < 3; ++j) {
    CHECK(series(d, setpoint[j]).role == PlotRole::Setpoint);
    CHECK(series(d, theta[j]).role == PlotRole::Angle);
    CHECK(series(d, tau[j]).role == PlotRole::Torque);
  }
  // the events: the setpoint change and the wrench, at their samples' times
  REQUIRE(d.events.size() == 2);
  CHECK(d.events[0].kind == PlotEventKind::Setpoint);
  CHECK(d.events[0].t == ring[kSetpointAt].t);
  CHECK(d.events[1].kind == PlotEventKind::Force);
  CHECK(d.events[1].t == ring[kWrenchAt].t);
}

TEST_CASE("plot series 3-RRR: a window takes one sample beyond each edge - a long record is strided keeping its ends") {
  const Ring<rrr::Outputs> ring = rrrRecord(kSamples);
  std::size_t first = 0, last = 0;
  plotWindowIndices(ring, 1.0, 2.0, first, last);  // samples 100 … 200 inside
  CHECK(first == 99);
  CHECK(last == 202);
  PlotData d;
  buildRrrPlots(ring, first, last, d);
  REQUIRE(d.t.size() == 103);
  CHECK(d.t.front() == ring[99].t);
  CHECK(d.t.back() == ring[201].t);
  CHECK(series(d, "θ2").v.front() == ring[99].theta.y());
  const Ring<rrr::Outputs> big = rrrRecord(kLongRecord);
  buildRrrPlots(big, 0, big.size(), d);
  CHECK(d.t.size() <= kMaxPlotSamples + 1);
  CHECK(d.t.size() >= kMaxPlotSamples / 2);
  CHECK(d.t.front() == big[0].t);
  CHECK(d.t.back() == big.back().t);  // the newest sample is always drawn
  CHECK(series(d, "θ3").v.back() == big.back().theta.z());
  for (std::size_t i = 1; i < d.t.size(); ++i) REQUIRE(d.t[i] > d.t[i - 1]);
  // an empty record: nothing to draw, no crash
  Ring<rrr::Outputs> none(kCsvCapacity);
  buildRrrPlots(none, 0, 0, d);
  CHECK(d.t.empty());
  CHECK(d.boxes.size() == 8);
}

TEST_CASE("plot series five-bar: the ring's samples then the unstored tail - the four boxes of Fig. 2b") {
  Ring<PlotSample> ring(kPlotCapacity, RingPolicy::Decimate);
  for (int i = 0; i < 50; ++i) {
    PlotSample p;
    p.t = 0.01 * i;
    p.theta[0] = 1.0 + 1e-3 * i;
    p.theta[1] = 2.0 - 1e-3 * i;
    p.thetaD[0] = 1.2;
    p.thetaD[1] = 2.0;
    p.tau[0] = 1e-2 * i;
    p.tau[1] = -1e-2 * i;
    ring.push(p);
  }
  PlotSample tail = ring.back();
  tail.t = 0.5;
  tail.force[0] = 3.0;  // a force in the newest, not yet stored, sample
  PlotData d;
  buildFiveBarPlots(ring, 0, ring.size(), &tail, d);
  REQUIRE(d.t.size() == 51);
  CHECK(d.t.back() == 0.5);
  CHECK(series(d, "θ1").v[10] == ring[10].theta[0]);
  CHECK(series(d, "θ2d").v[10] == ring[10].thetaD[1]);
  CHECK(series(d, "τ2").v[49] == ring[49].tau[1]);
  CHECK(series(d, "fx").v.back() == 3.0);
  REQUIRE(d.columns == 2);
  REQUIRE(d.boxes.size() == 4);
  CHECK(boxNames(d, 0) == std::vector<std::string>{"θ1d", "θ1"});
  CHECK(boxNames(d, 3) == std::vector<std::string>{"τ2"});
  REQUIRE(d.events.size() == 1);
  CHECK(d.events[0].kind == PlotEventKind::Force);
  CHECK(d.events[0].t == 0.5);
}
