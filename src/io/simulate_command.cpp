// simulate --scenario FILE | --lesson ID, --csv OUT: parse + validate, then run and stream the CSV.
#include "io/simulate_command.hpp"

#include "io/csv.hpp"
#include "io/lessons.hpp"
#include "io/scenario.hpp"

#include <cstdio>
#include <fstream>
#include <string>

namespace fivebar {

namespace {
const char* const kUsage =
    "usage: simulate --scenario FILE.json | --lesson ID  [--csv OUT.csv]   (OUT '-' = standard output, the default)\n"
    "       with --lesson, the lesson's check at the end is printed to standard error\n";
}

int runSimulateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scenarioPath, csvPath = "-", lessonId;
  bool haveScenario = false;
  std::size_t i = (!args.empty() && args[0] == "simulate") ? 1 : 0;
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if (a == "--lesson" && i + 1 < args.size()) {
      lessonId = args[++i];
      continue;
    }
    if ((a == "--scenario" || a == "--csv") && i + 1 < args.size()) {
      (a == "--scenario" ? scenarioPath : csvPath) = args[++i];
      haveScenario = haveScenario || a == "--scenario";
      continue;
    }
    err << "simulate: unexpected argument '" << a << "'\n" << kUsage;
    return 2;
  }
  if (haveScenario == !lessonId.empty() || (haveScenario && scenarioPath.empty())) {
    err << "simulate: give --scenario FILE.json or --lesson ID (one of them)\n" << kUsage;
    return 2;
  }
  const Lesson* lesson = nullptr;
  ScenarioParse parsed;
  if (!lessonId.empty()) {
    lesson = findLesson(lessonId);
    if (!lesson) {
      err << "simulate: unknown lesson '" << lessonId << "' (lessons: " << lessonIds() << ")\n";
      return 2;
    }
    parsed.ok = true;
    parsed.scenario = lesson->scenario;
  } else {
    parsed = loadScenarioFile(scenarioPath);
  }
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
  LessonWatch watch = lesson ? LessonWatch(*lesson) : LessonWatch();
  LessonCheck check;
  const Check run = runScenario(parsed.scenario, [&](const Model& m, const State& s) {
    if (lesson) check = watch.update(m, s);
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
  if (lesson) err << "lesson " << lesson->id << ": " << (check.holds ? "holds" : "does not hold") << ": "
                  << check.text << "\n";
  if (!*sink) {
    err << "simulate: error writing " << (csvPath == "-" ? std::string("standard output") : csvPath) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace fivebar
