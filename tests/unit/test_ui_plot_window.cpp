// The plots' time axis (plot_window.hpp), tick layout (ticks.hpp), event markers
// (plot_events.hpp) and the decimating ring (history.hpp).
#include "ui/history.hpp"
#include "ui/plot_events.hpp"
#include "ui/plot_window.hpp"
#include "ui/ticks.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace fivebar::ui;

namespace {
constexpr double kCharPx = 7.0;  // a monospace stand-in for ImGui::CalcTextSize
double width(const std::string& s) { return kCharPx * static_cast<double>(s.size()); }
}  // namespace

TEST_CASE("plot window: whole run by default — a lesson's duration — fixed window scales with speed") {
  PlotWindow w;
  CHECK(w.mode == PlotMode::Whole);
  CHECK(w.range(0.0, 1.0).t0 == 0.0);
  CHECK(w.range(0.0, 1.0).t1 == kMinWholeSpan);
  CHECK(w.range(130.0, 1.0).t1 == 130.0);  // grows with the run: the start stays in view
  w.runDuration = 500.0;                    // Fig. 8's lesson
  CHECK(w.range(3.0, 10.0).t1 == 500.0);
  w.mode = PlotMode::Fixed;
  CHECK(w.range(300.0, 10.0).span() == Approx(100.0));  // 10 s of wall time at 10×
  CHECK(w.range(300.0, 10.0).t1 == 300.0);
  CHECK(w.range(3.0, 1.0).t0 == 0.0);
}

TEST_CASE("plot window: zoom keeps the time under the pointer — pan shifts — reset goes back") {
  PlotWindow w;
  w.runDuration = 100.0;
  w.zoomAbout(60.0, 4.0, 10.0, 1.0);
  REQUIRE(w.zoomed());
  const TimeRange z = w.range(10.0, 1.0);
  CHECK(z.span() == Approx(25.0));
  CHECK((60.0 - z.t0) / z.span() == Approx(0.6));
  w.panBy(5.0, 10.0, 1.0);
  CHECK(w.range(10.0, 1.0).t0 == Approx(z.t0 + 5.0));
  w.zoomAbout(60.0, 1e9, 10.0, 1.0);
  CHECK(w.range(10.0, 1.0).span() == Approx(kMinPlotSpan));
  w.panBy(-1e6, 10.0, 1.0);  // not before the start of the run
  CHECK(w.range(10.0, 1.0).t0 == 0.0);
  w.resetZoom();
  CHECK(w.range(10.0, 1.0).t1 == 100.0);
  w.zoomAbout(NAN, 2.0, 10.0, 1.0);  // bad input changes nothing
  CHECK_FALSE(w.zoomed());
}

TEST_CASE("ticks: labels never overlap — at any axis length — and read the step") {
  for (double len : {40.0, 80.0, 160.0, 320.0, 640.0, 1280.0}) {
    for (double hi : {0.3, 1.0, 7.0, 120.0, 500.0, 12345.0}) {
      const auto t = layoutTicks(0.0, hi, len, width, 8.0);
      for (std::size_t i = 1; i < t.size(); ++i)
        CHECK(t[i - 1].pos + 0.5 * t[i - 1].extent + 8.0 <= t[i].pos - 0.5 * t[i].extent);
      for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i].label != t[i - 1].label);
    }
  }
  const auto t = layoutTicks(0.0, 500.0, 1280.0, width, 8.0);
  REQUIRE(t.size() >= 3);
  CHECK(t[1].label == "50");
  CHECK(tickLabel(0.1 * 3, 0.1) == "0.3");
  CHECK(tickLabel(-1e-17, 0.5) == "0.0");
  CHECK(layoutTicks(1.0, 1.0, 100.0, width, 8.0).empty());
}

TEST_CASE("plot events: a setpoint change and a force change are found at their sample times") {
  Ring<PlotSample> r(100);
  for (int i = 0; i < 50; ++i) {
    PlotSample s;
    s.t = 0.01 * i;
    s.thetaD[0] = i >= 10 ? 0.4 : 1.2;
    s.force[1] = i >= 30 ? -3.9 : 0.0;
    r.push(s);
  }
  std::vector<PlotEvent> ev;
  findPlotEvents(r, 0, r.size(), ev);
  REQUIRE(ev.size() == 2);
  CHECK(ev[0].kind == PlotEventKind::Setpoint);
  CHECK(ev[0].t == Approx(0.10));
  CHECK(ev[1].kind == PlotEventKind::Force);
  CHECK(ev[1].t == Approx(0.30));
}

TEST_CASE("decimating ring: a run 10 times its capacity keeps its start — order and even spacing") {
  constexpr std::size_t kCap = 1000;
  Ring<int> r(kCap, RingPolicy::Decimate);
  constexpr int kPushes = 10 * static_cast<int>(kCap) + 7;
  for (int i = 0; i < kPushes; ++i) r.push(i);
  REQUIRE(r.size() <= kCap);
  CHECK(r.size() >= kCap / 2);
  CHECK(r[0] == 0);  // the start of the run is still there
  const int stride = static_cast<int>(r.stride());
  CHECK(stride == 16);
  for (std::size_t i = 0; i < r.size(); ++i) CHECK(r[i] == static_cast<int>(i) * stride);
  CHECK(r.back() + stride > kPushes - 1 - stride);
  // The newest push not stored is still available for a plot's right end.
  if (r.back() != kPushes - 1) {
    REQUIRE(r.latestUnstored() != nullptr);
    CHECK(*r.latestUnstored() == kPushes - 1);
  }
  r.clear();
  CHECK(r.stride() == 1);
  r.push(5);
  CHECK(r[0] == 5);
  // Overwrite keeps the newest (the CSV ring's behaviour, unchanged).
  Ring<int> o(4);
  for (int i = 0; i < 10; ++i) o.push(i);
  CHECK(o[0] == 6);
  CHECK(o.back() == 9);
}
