// Scenario JSON (io/scenario.hpp), CSV (io/csv.hpp) and the simulate command: every file
// in tests/scenarios parses, save → load is exact, each kind of bad input is rejected with
// a message naming its key, and the command's exit codes and CSV contract hold.
#include "io/csv.hpp"
#include "io/scenario.hpp"
#include "io/simulate_command.hpp"

#include "sim_fixture.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::testing;

namespace {

const char* const kExample = R"({
  "design":   {"l1":0.2,"l2":0.2,"l3":0.2,"l4":0.2,"l5":0.48},
  "dynamics": {"mass":[0.5,0.5,0.5,0.5], "friction":{"A1":0,"A2":0,"B1":0.0005,"B2":0.0005,"P":0.0005}},
  "control":  {"type":"pid", "P":[10,10], "I":[1,1], "D":[2,2]},
  "initial":  {"theta":[1.2,2.0], "assembly":"+", "omega":[0,0]},
  "events":   [{"t":0, "setpoint":[1.3508,3.688379128]}, {"t":8, "force":[-6.6379,7.4792]}],
  "duration": 20, "output_dt": 0.01 })";

// kExample with `from` replaced by `to` (must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kExample;
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fivebar_test_" + name)).string();
}

}  // namespace

TEST_CASE("the issue's example scenario parses with the paper's values") {
  const ScenarioParse p = parseScenario(kExample);
  INFO(p.message);
  REQUIRE(p.ok);
  const Scenario& s = p.scenario;
  CHECK(s.model.design.l5 == 0.48);
  CHECK(s.model.dynamics.friction.B1 == 0.0005);
  CHECK(s.model.control.type == ControlType::Pid);
  CHECK(s.model.dt == kDefaultDt);
  CHECK(s.events.size() == 2);
  CHECK(s.events[1].hasForce);
  CHECK_FALSE(s.events[1].hasSetpoint);
  CHECK(s.duration == 20.0);
  CHECK(s.lab.empty());
  // and the file of the same content is the same scenario
  CHECK(loadScenario("default.json") == s);
}

TEST_CASE("every scenario file round-trips exactly through serialise → parse") {
  for (const auto& entry : std::filesystem::directory_iterator(scenarioPath(""))) {
    if (entry.path().extension() != ".json") continue;
    const Scenario s = loadScenario(entry.path().filename().string());
    const std::string text = serialiseScenario(s);
    const ScenarioParse back = parseScenario(text);
    INFO(entry.path().filename().string() << ": " << back.message);
    REQUIRE(back.ok);
    CHECK(back.scenario == s);
    CHECK(serialiseScenario(back.scenario) == text);
  }
}

TEST_CASE("round trip is exact for arbitrary doubles, P starts and the lab object") {
  Scenario s;
  s.model.dynamics.mass = {{0.1 + 1.0 / 3.0, 0.7, 1e-4, 999.9999999999999}};
  s.model.control.type = ControlType::ComputedTorque;
  s.model.control.P = {{3.0000000000000004, 1e-300 * 0.0 + 0.1}};
  s.model.control.torqueLimit = {{2.5, 0.0}};
  s.model.dt = 5e-4;
  s.initial.kind = InitialState::Kind::Point;
  s.initial.p = Vec2(0.24, 0.30000000000000004);
  s.initial.working1 = Sign::Minus;
  s.initial.working2 = Sign::Plus;
  s.initial.omega = Vec2(-0.1, 1.0 / 7.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> fu(-20.0, 20.0);
  for (int i = 0; i < 20; ++i) {
    Event e;
    e.t = 0.5 * i;
    e.hasForce = true;
    e.force = Vec2(fu(rng), fu(rng));
    s.events.push_back(e);
  }
  s.duration = 10.0;
  s.outputDt = 0.002;
  s.lab = R"({"mode":"control","tab":"plots","view":{"zoom":1.25,"pan":[0.1,-0.2]}})";
  const std::string text = serialiseScenario(s);
  const ScenarioParse back = parseScenario(text);
  INFO(back.message);
  REQUIRE(back.ok);
  CHECK(back.scenario == s);
  CHECK(back.scenario.lab == s.lab);  // kept verbatim (key order preserved)
}

TEST_CASE("bad scenarios are rejected with a message naming the key, and nothing runs") {
  struct Bad {
    std::string text;
    std::string keyPath;  // the message must start with it
  };
  const std::vector<Bad> cases = {
      {"{", "not valid JSON"},
      {"[1,2]", "(top level)"},
      {edited(R"("duration": 20)", R"("duration": 20, "speed": 2)"), "speed"},
      {edited(R"("l1":0.2)", R"("l1":"0.2")"), "design.l1"},
      {edited(R"("l1":0.2)", R"("l1":-0.2)"), "design.l1"},
      {edited(R"("l5":0.48)", R"("l5":2.0)"), "design"},  // cannot assemble
      {edited(R"("mass":[0.5,0.5,0.5,0.5])", R"("mass":[0.5,0.5,0.5])"), "dynamics.mass"},
      {edited(R"("mass":[0.5,0.5,0.5,0.5])", R"("mass":[0.5,0.5,0,0.5])"), "dynamics.mass[2]"},
      {edited(R"("B1":0.0005)", R"("B1":-1)"), "dynamics.friction.B1"},
      {edited(R"("B1":0.0005)", R"("B3":0.0005)"), "dynamics.friction.B3"},
      {edited(R"("type":"pid")", R"("type":"PID")"), "control.type"},
      {edited(R"("P":[10,10])", R"("P":[10,-3])"), "control.P[1]"},
      {edited(R"("D":[2,2])", R"("D":[2,true])"), "control.D[1]"},
      {edited(R"("P":[10,10])", R"("P":[10,1e6])"), "control.P[1]"},  // too stiff for dt
      {edited(R"("B1":0.0005)", R"("B1":60)"), "dynamics.friction"},   // too stiff for dt
      {edited(R"("I":[1,1])", R"("I":[1,1e400])"), "not valid JSON"},
      {edited(R"("theta":[1.2,2.0])", R"("theta":[3.14159,0])"), "initial.theta"},  // unreachable
      {edited(R"("assembly":"+")", R"("assembly":"x")"), "initial.assembly"},
      {edited(R"("assembly":"+", )", ""), "initial.assembly"},
      {edited(R"("theta":[1.2,2.0], "assembly":"+")", R"("P":[0.24,0.3], "working":["-"])"), "initial.working"},
      {edited(R"("theta":[1.2,2.0], "assembly":"+")", R"("P":[5,5], "working":["-","+"])"), "initial.P"},
      {edited(R"("omega":[0,0])", R"("omega":[0,1e9])"), "initial.omega[1]"},
      {edited(R"({"t":8, "force")", R"({"t":8.0005, "force")"), "events[1].t"},  // off the 1 ms grid
      {edited(R"({"t":8, "force")", R"({"t":30, "force")"), "events[1].t"},      // after the end
      {edited(R"({"t":0, "setpoint")", R"({"t":9, "setpoint")"), "events[1].t"},  // out of order
      {edited(R"("force":[-6.6379,7.4792])", R"("force":[1e9,0])"), "events[1].force[0]"},
      {edited(R"("setpoint":[1.3508,3.688379128])", R"("setpoint":[3.14159,0])"), "events[0].setpoint"},
      {edited(R"({"t":8, "force":[-6.6379,7.4792]})", R"({"t":8})"), "events[1]"},
      {edited(R"("output_dt": 0.01)", R"("output_dt": 0.0105)"), "output_dt"},
      {edited(R"("duration": 20)", R"("duration": 0)"), "duration"},
      {edited(R"("duration": 20)", R"("duration": 20, "dt": 0.5)"), "dt"},
      {edited(R"("duration": 20)", R"("duration": 20, "lab": [1])"), "lab"},
      {edited(R"("duration": 20)", R"("duration": 20, "version": 3)"), "version"},
      {edited(R"("duration": 20)", R"("duration": 20, "duration": 30)"), "duplicate key \"duration\""},
  };
  for (const Bad& b : cases) {
    const ScenarioParse p = parseScenario(b.text);
    INFO("expected '" << b.keyPath << "', got: " << p.message);
    CHECK_FALSE(p.ok);
    CHECK(p.message.rfind(b.keyPath, 0) == 0);
  }
  // hostile nesting is refused before it can exhaust the stack
  const std::string deep = edited(R"("duration": 20)", R"("duration": 20, "lab": {"x": )" +
                                                          std::string(100000, '[') + std::string(100000, ']') + "}");
  const ScenarioParse d = parseScenario(deep);
  CHECK_FALSE(d.ok);
  CHECK(d.message.find("nesting") == 0);
  // a lab object is accepted whatever it holds
  CHECK(parseScenario(edited(R"("duration": 20)", R"("duration": 20, "lab": {"anything": [1, {"x": null}]})")).ok);
}

TEST_CASE("scenario files over 1 MiB are rejected before parsing") {
  std::string big = kExample;
  big.insert(big.size() - 1, std::string(kMaxScenarioBytes, ' '));
  const ScenarioParse p = parseScenario(big);
  CHECK_FALSE(p.ok);
  CHECK(p.message.find("too large") != std::string::npos);
  const std::string path = tempPath("big.json");
  {
    std::ofstream f(path, std::ios::binary);
    f << big;
  }
  const ScenarioParse q = loadScenarioFile(path);
  CHECK_FALSE(q.ok);
  CHECK(q.message.find("too large") != std::string::npos);
  std::remove(path.c_str());
  CHECK(loadScenarioFile(tempPath("does_not_exist.json")).message.find("cannot open") != std::string::npos);
}

TEST_CASE("CSV: exact header, one row per output_dt from t = 0, numbers read back exactly") {
  const std::string header =
      "t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,"
      "constraint_error,control_limited";
  CHECK(std::string(kCsvHeader) == header);
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 3.2636421918936573, 1e22, 0.0})
    CHECK(std::strtod(formatCsvNumber(v).c_str(), nullptr) == v);
  CHECK(formatCsvNumber(0.01) == "0.01");
  std::ostringstream out, err;
  const int rc = runSimulateCommand({"simulate", "--scenario", scenarioPath("crossing_parallel.json"), "--csv", "-"},
                                    out, err);
  INFO(err.str());
  REQUIRE(rc == 0);
  std::istringstream lines(out.str());
  std::string line;
  std::getline(lines, line);
  CHECK(line == header);
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    REQUIRE(row.size() == 18);
    rows.push_back(row);
  }
  REQUIRE(rows.size() == 1001);  // duration 1 s, output_dt 1 ms, plus t = 0
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == Approx(1.0));
  CHECK(rows[1][0] == Approx(0.001));
  // the row is the state: θ and the kinetic energy agree with an independent run
  const std::vector<Sample> v = runToSamples(loadScenario("crossing_parallel.json"));
  CHECK(rows[500][1] == v[500].out.theta.x());
  CHECK(rows[500][15] == v[500].out.energy);
}

TEST_CASE("simulate command: usage errors exit 2, bad scenarios exit 1 with the key, files written") {
  std::ostringstream out, err;
  CHECK(runSimulateCommand({"simulate"}, out, err) == 2);
  CHECK(err.str().find("--scenario") != std::string::npos);
  err.str("");
  CHECK(runSimulateCommand({"--scenario"}, out, err) == 2);
  CHECK(runSimulateCommand({"--frobnicate", "x"}, out, err) == 2);
  const std::string bad = tempPath("bad.json"), csv = tempPath("out.csv");
  {
    std::ofstream f(bad);
    f << edited(R"("P":[10,10])", R"("P":[10,-3])");
  }
  std::remove(csv.c_str());
  err.str("");
  CHECK(runSimulateCommand({"--scenario", bad, "--csv", csv}, out, err) == 1);
  CHECK(err.str().find("control.P[1]") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(csv));  // nothing ran, nothing written
  std::ostringstream out2;
  CHECK(runSimulateCommand({"--scenario", scenarioPath("crossing_serial.json"), "--csv", csv}, out2, err) == 0);
  CHECK(out2.str().empty());
  std::ifstream f(csv);
  std::string first;
  std::getline(f, first);
  CHECK(first == kCsvHeader);
  CHECK(runSimulateCommand({"--scenario", scenarioPath("crossing_serial.json"), "--csv", "/nonexistent/dir/x.csv"}, out, err) == 1);
  std::remove(bad.c_str());
  std::remove(csv.c_str());
  std::ostringstream help;
  CHECK(runSimulateCommand({"--help"}, help, err) == 0);
  CHECK(help.str().find("usage") != std::string::npos);
}

TEST_CASE("CSV numbers: shortest digits that read back (to_chars), in the %g layout") {
  constexpr int kRandomDoubles = 200000;
  std::mt19937_64 rng(14);
  int checked = 0;
  for (int i = 0; i < kRandomDoubles; ++i) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    if (i % 2) v = std::ldexp(std::frexp(v, &checked), static_cast<int>(rng() % 60) - 30);  // everyday sizes too
    const std::string t = formatCsvNumber(v);
    REQUIRE(std::strtod(t.c_str(), nullptr) == v);
    // shortest: one significant digit fewer does not read back
    std::string sig;  // significant digits: no sign, point, leading or trailing zeros
    for (char c : t.substr(0, t.find('e')))
      if (c >= '0' && c <= '9' && !(sig.empty() && c == '0')) sig.push_back(c);
    while (sig.size() > 1 && sig.back() == '0') sig.pop_back();
    const int digits = static_cast<int>(sig.size());
    if (digits > 1) {
      char shorter[40];
      std::snprintf(shorter, sizeof shorter, "%.*e", digits - 2, v);
      INFO(t << " vs " << shorter);
      CHECK(std::strtod(shorter, nullptr) != v);
    }
  }
  const struct {
    double v;
    const char* text;
  } layout[] = {{0.0, "0"},           {-0.0, "-0"},           {0.01, "0.01"},       {1e-4, "0.0001"},
                {1e-5, "1e-05"},      {-2.5e-300, "-2.5e-300"}, {100000.0, "100000"}, {1e14, "100000000000000"},
                {1e15, "1e+15"},      {1e22, "1e+22"},        {0.1 + 0.2, "0.30000000000000004"},
                {3.2636421918936573, "3.2636421918936573"},   {-1234.5, "-1234.5"}, {1.0 / 3.0, "0.3333333333333333"}};
  for (const auto& l : layout) CHECK(formatCsvNumber(l.v) == l.text);
}

TEST_CASE("CSV row writer: reusing a repeated column's text gives the same rows as formatting each") {
  // A PI-D run with a force event: setpoints and forces repeat, every other column changes.
  Scenario s = loadScenario("paper_b_parallel.json");
  s.duration = 2.0;
  s.outputDt = s.model.dt;
  std::string cached, fresh;
  CsvRowWriter rows;
  long n = 0;
  REQUIRE(runScenario(s, [&](const Model& m, const State& st) {
            Outputs o = observe(m, st);
            if (n % 7 == 3) o.force = Vec2(-0.0, 0.0);  // -0 and 0: bitwise different, texts "-0", "0"
            rows.append(cached, o);
            appendCsvRow(fresh, o);
            ++n;
          }).ok);
  REQUIRE(n > 1000);
  CHECK(cached == fresh);
  CHECK(cached.find("-0,0,") != std::string::npos);
}

TEST_CASE("CSV control_limited column: 0 exact, 1 torque limit, 2 computed torque regularised") {
  Outputs o;
  std::string row;
  appendCsvRow(row, o);
  CHECK(row.substr(row.size() - 3) == ",0\n");
  CHECK(controlLimitedCode(ControlStatus{true, false}) == 1);
  CHECK(controlLimitedCode(ControlStatus{false, true}) == 2);
  CHECK(controlLimitedCode(ControlStatus{true, true}) == 3);
  // computed torque to the exact parallel-singular setpoint of paper_b: regularised there
  Scenario s = loadScenario("paper_b_parallel.json");
  s.model.control.type = ControlType::ComputedTorque;
  s.model.control.P = {100, 100};
  s.model.control.I = {50, 50};
  s.model.control.D = {20, 20};
  s.duration = 5.0;
  int regularised = 0, exact = 0;
  REQUIRE(runScenario(s, [&](const Model& m, const State& st) {
            const Outputs out = observe(m, st);
            (out.control.regularised ? regularised : exact) += 1;
          }).ok);
  CHECK(regularised > 0);
  CHECK(exact > 0);
  // a torque limit that bites
  Scenario lim = loadScenario("default.json");
  lim.model.control.torqueLimit = {0.05, 0.05};
  lim.duration = 1.0;
  int saturated = 0;
  REQUIRE(runScenario(lim, [&](const Model& m, const State& st) { saturated += observe(m, st).control.saturated; }).ok);
  CHECK(saturated > 0);
}
