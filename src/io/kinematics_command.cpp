// fk / ik commands (kinematics_command.hpp). Both robots' files go through the one scenario
// parser (parseScenario, "robot" says which); the solutions of both come from the generic
// interface ParallelMechanism<N> (mechanism.hpp).
#include "io/kinematics_command.hpp"

#include "fivebar/mechanism.hpp"
#include "fivebar/rrr/mechanism.hpp"
#include "io/rrr_scenario.hpp"
#include "io/scenario.hpp"

#include "io/json_writer.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fivebar {

namespace {

const char* const kUsage =
    "usage: fivebar-headless fk --scenario FILE.json   every assembly mode for initial.theta\n"
    "       fivebar-headless ik --scenario FILE.json   every working-mode branch for initial.pose (five-bar: initial.P)\n";

double wrapAngle(double a) {  // (−π, π]
  double r = std::fmod(a, kTwoPi);
  if (r > kPi) r -= kTwoPi;
  if (r <= -kPi) r += kTwoPi;
  return r;
}

template <int N>
void writeVec(json::Writer& w, const Eigen::Matrix<double, N, 1>& v, int angleFrom) {
  w.beginArray();
  for (int i = 0; i < N; ++i) w.value(i >= angleFrom ? wrapAngle(v(i)) : v(i));
  w.endArray();
}

template <int N>
void writeWorking(json::Writer& w, const std::array<Sign, N>& s) {
  w.key("working").beginArray();
  for (Sign x : s) w.value(std::string(1, signChar(x)));
  w.endArray();
}

template <int N>
void writeDeterminants(json::Writer& w, const ParallelMechanism<N>& m, const Eigen::Matrix<double, N, 1>& x,
                       const Eigen::Matrix<double, N, 1>& q) {
  typename ParallelMechanism<N>::Mat A, B;
  m.velocityMatrices(x, q, A, B);
  w.field("detA", A.determinant()).field("detB", B.determinant());
}

// x's angle entries start at index N − 1 for the 3-RRR (φ), none for the five-bar (P).
// Each solution: pose, assembly (the five-bar's), working modes, det A, det B.
template <int N>
std::string forwardJson(const ParallelMechanism<N>& m, const Eigen::Matrix<double, N, 1>& q, int poseAngleFrom,
                        const std::vector<std::string>& extraAssembly) {
  typename ParallelMechanism<N>::Solutions xs;
  m.forwardSolutions(q, xs);
  json::Writer w;
  w.beginObject().field("robot", m.robotName()).key("solutions").beginArray();
  for (int k = 0; k < xs.count; ++k) {
    w.beginObject();
    writeVec<N>(w.key("pose"), xs.v[k], poseAngleFrom);
    if (k < static_cast<int>(extraAssembly.size())) w.field("assembly", extraAssembly[static_cast<size_t>(k)]);
    writeWorking<N>(w, m.workingModes(xs.v[k], q));
    writeDeterminants<N>(w, m, xs.v[k], q);
    w.endObject();
  }
  w.endArray().endObject();
  return w.take();
}

// Each solution: working modes, θ, det A, det B.
template <int N>
std::string inverseJson(const ParallelMechanism<N>& m, const Eigen::Matrix<double, N, 1>& x) {
  typename ParallelMechanism<N>::Solutions qs;
  m.inverseSolutions(x, qs);
  json::Writer w;
  w.beginObject().field("robot", m.robotName()).key("solutions").beginArray();
  for (int k = 0; k < qs.count; ++k) {
    w.beginObject();
    writeWorking<N>(w, m.workingModes(x, qs.v[k]));
    writeVec<N>(w.key("theta"), qs.v[k], 0);
    writeDeterminants<N>(w, m, x, qs.v[k]);
    w.endObject();
  }
  w.endArray().endObject();
  return w.take();
}

bool readText(const std::string& path, std::string& text, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) { error = path + ": cannot open"; return false; }
  std::ostringstream ss;
  char buf[65536];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    ss.write(buf, f.gcount());
    if (static_cast<std::size_t>(ss.tellp()) > kMaxScenarioBytes) {
      error = path + ": larger than 1 MiB, not a scenario";
      return false;
    }
  }
  text = ss.str();
  return true;
}

}  // namespace

int runKinematicsCommand(const std::string& command, const std::vector<std::string>& args, std::ostream& out,
                         std::ostream& err) {
  const bool forward = command == "fk";
  if (!forward && command != "ik") { err << kUsage; return 2; }
  std::string path;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") { out << kUsage; return 0; }
    if (args[i] == "--scenario" && i + 1 < args.size() && path.empty()) { path = args[++i]; continue; }
    err << command << ": unexpected argument '" << args[i] << "'\n" << kUsage;
    return 2;
  }
  if (path.empty()) { err << command << ": --scenario FILE.json is required\n" << kUsage; return 2; }
  std::string text, error;
  if (!readText(path, text, error)) { err << command << ": " << error << "\n"; return 1; }
  const ScenarioParse p = parseScenario(text);  // the one parser, for both robots
  if (!p.ok) { err << command << ": " << path << ": " << p.message << "\n"; return 1; }
  std::string result;
  if (p.scenario.robot == Robot::Rrr) {
    const RrrScenario& s = p.scenario.rrr;
    const rrr::RrrMechanism mech(s.design);
    if (forward && s.initial != RrrScenario::Initial::Theta) {
      err << command << ": " << path << ": initial.theta: missing (fk solves for the inputs theta)\n";
      return 1;
    }
    if (!forward && s.initial != RrrScenario::Initial::Pose) {
      err << command << ": " << path << ": initial.pose: missing (ik solves for the pose [x, y, phi])\n";
      return 1;
    }
    result = forward ? forwardJson<3>(mech, s.theta, 2, {}) : inverseJson<3>(mech, s.pose);
  } else {
    const Scenario& s = p.scenario;
    const FiveBarMechanism mech(s.model.design);
    if (forward && s.initial.kind != InitialState::Kind::Angles) {
      err << command << ": " << path << ": initial.theta: missing (fk solves for the inputs theta)\n";
      return 1;
    }
    if (!forward && s.initial.kind != InitialState::Kind::Point) {
      err << command << ": " << path << ": initial.P: missing (ik solves for the point P)\n";
      return 1;
    }
    if (forward) {
      const ForwardSolutions fk = solveForward(s.model.design, s.initial.theta);
      std::vector<std::string> assembly;
      for (int k = 0; k < fk.count; ++k) assembly.emplace_back(1, signChar(fk.assembly[static_cast<size_t>(k)]));
      result = forwardJson<2>(mech, s.initial.theta, 2, assembly);
    } else {
      result = inverseJson<2>(mech, s.initial.p);
    }
  }
  out << result << "\n";
  return 0;
}

}  // namespace fivebar
