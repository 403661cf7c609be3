// simulate --scenario FILE --csv OUT: parse + validate, then run and stream the CSV.
#include "io/simulate_command.hpp"

#include "io/csv.hpp"
#include "io/scenario.hpp"

#include <cstdio>
#include <fstream>
#include <string>

namespace fivebar {

namespace {
const char* const kUsage =
    "usage: simulate --scenario FILE.json [--csv OUT.csv]   (OUT '-' = standard output, the default)\n";
}

int runSimulateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scenarioPath, csvPath = "-";
  bool haveScenario = false;
  std::size_t i = (!args.empty() && args[0] == "simulate") ? 1 : 0;
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if ((a == "--scenario" || a == "--csv") && i + 1 < args.size()) {
      (a == "--scenario" ? scenarioPath : csvPath) = args[++i];
      haveScenario = haveScenario || a == "--scenario";
      continue;
    }
    err << "simulate: unexpected argument '" << a << "'\n" << kUsage;
    return 2;
  }
  if (!haveScenario || scenarioPath.empty()) {
    err << "simulate: --scenario FILE.json is required\n" << kUsage;
    return 2;
  }
  const ScenarioParse parsed = loadScenarioFile(scenarioPath);
  if (!parsed.ok) {
    err << "simulate: " << parsed.message << "\n";
    return 1;
  }
  std::ofstream file;
  std::ostream* sink = &out;
  if (csvPath != "-") {
    file.open(csvPath, std::ios::binary | std::ios::trunc);
    if (!file) {
      err << "simulate: cannot write " << csvPath << "\n";
      return 1;
    }
    sink = &file;
  }
  std::string buf = std::string(kCsvHeader) + "\n";
  constexpr std::size_t kFlushBytes = 1u << 16;
  const Check run = runScenario(parsed.scenario, [&](const Model& m, const State& s) {
    appendCsvRow(buf, observe(m, s));
    if (buf.size() >= kFlushBytes) {
      sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  });
  sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
  sink->flush();
  if (!run.ok) {
    err << "simulate: " << run.message << "\n";
    return 1;
  }
  if (!*sink) {
    err << "simulate: error writing " << (csvPath == "-" ? std::string("standard output") : csvPath) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace fivebar
