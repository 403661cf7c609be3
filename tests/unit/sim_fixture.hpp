// Shared by the dynamics/simulation/scenario tests: loading the scenario files of
// tests/scenarios, running them into memory, and the exact singular setpoints.
#pragma once

#include "fivebar/simulation.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace fivebar::testing {

inline std::string scenarioPath(const std::string& name) {
  return std::string(FIVEBAR_SOURCE_DIR) + "/tests/scenarios/" + name;
}

inline Scenario loadScenario(const std::string& name) {
  const ScenarioParse p = loadScenarioFile(scenarioPath(name));
  INFO(p.message);
  REQUIRE(p.ok);
  return p.scenario;
}

struct Sample {
  State state;
  Outputs out;
};

inline std::vector<Sample> runToSamples(const Scenario& s) {
  std::vector<Sample> v;
  const Check c = runScenario(s, [&](const Model& m, const State& st) { v.push_back({st, observe(m, st)}); });
  INFO(c.message);
  REQUIRE(c.ok);
  return v;
}

// Root of f on [a, b] by bisection to the last bit (f(a), f(b) of opposite sign).
template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && a != b; ++i) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    const double fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) { a = m; fa = fm; } else { b = m; }
  }
  return 0.5 * (a + b);
}

// Serial singularity of Section IV-A: leg A1B1P fully extended at θ1 = 0.4,
// |P − B2(θ2)| = l3 with P = (l1 + l2) e(θ1); the root near 3.2636.
inline double serialSingularTheta2(const Design& d, double theta1) {
  const Vec2 p = (d.l1 + d.l2) * unit(theta1);
  return bisect([&](double t2) { return (p - jointB2(d, t2)).norm() - d.l3; }, 3.2, 3.3);
}

// Parallel singularity of Section IV-B: |B1 B2| = l2 + l3 at θ1 = 1.3508; root near 3.6884.
inline double parallelSingularTheta2(const Design& d, double theta1) {
  return bisect([&](double t2) { return (jointB1(d, theta1) - jointB2(d, t2)).norm() - (d.l2 + d.l3); },
                3.6, 3.75);
}

}  // namespace fivebar::testing
