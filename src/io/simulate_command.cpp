// simulate --scenario FILE | --lesson ID, --csv OUT, --until T, --save OUT.json: parse +
// validate, then run on the timeline (timeline.hpp), stream the CSV, save the session at T.
// Either robot: a 3-RRR file or lesson (rrr_lessons.hpp) writes the 23-column CSV.
#include "io/simulate_command.hpp"

#include "io/csv.hpp"
#include "io/lab_settings.hpp"
#include "io/lessons.hpp"
#include "io/row_pipeline.hpp"
#include "io/rrr_lessons.hpp"
#include "io/scenario.hpp"
#include "io/timeline.hpp"

#include <cmath>
#include <cstdlib>

#include <cstdio>
#include <fstream>
#include <string>

namespace fivebar {

namespace {
const char* const kUsage =
    "usage: simulate --scenario FILE.json | --lesson ID  [--csv OUT.csv]   (OUT '-' = standard output, the default)\n"
    "                [--until T] [--save SESSION.json]\n"
    "       --until T: stop at simulated time T (a multiple of dt, at most the duration)\n"
    "       --save: write the scenario with its run at the stop; simulating that file continues\n"
    "               with rows identical to the uninterrupted run's rows from T on\n"
    "       with --lesson, the lesson's check at the end is printed to standard error\n";

bool parseTime(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(out) && out >= 0.0;
}

// The line a lesson's run ends with, on standard error (both robots).
void reportLesson(std::ostream& err, const Lesson& lesson, const LessonCheck& check) {
  err << "lesson " << lesson.id << ": " << (check.holds ? "holds" : "does not hold") << ": " << check.text << "\n";
}

// A session saved from a lesson's run keeps the lesson, and its check, attached.
void attachLesson(Scenario& saved, const Lesson& lesson) {
  std::vector<std::string> ignored;
  LabSettings lab = readLabSettings(saved.lab, ignored);
  lab.lesson = lesson.id;
  lab.lessonAttached = true;
  saved.lab = writeLabSettings(lab);
}

// The 3-RRR (issue 16): its timeline and CSV up to untilStep, stepped here and observed +
// formatted + written on the row pipeline's thread, a 3-RRR lesson's check fed every output
// sample; with --save, the scenario with its run snapshot there (Scenario::run's 3-RRR part).
int simulateRrr(const Scenario& sc, const std::string& csvPath, std::int64_t untilStep, const std::string& savePath,
                const Lesson* lesson, std::ostream& out, std::ostream& err) {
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
  std::string buf = std::string(kRrrCsvHeader) + "\n";
  constexpr std::size_t kFlushBytes = 1u << 16;
  RrrCsvRowWriter rows;
  RrrLessonWatch watch = lesson ? RrrLessonWatch(*lesson) : RrrLessonWatch();
  LessonCheck check;
  RrrRun finalRun;
  const rrr::Model model = rrrModel(sc.rrr);  // the timeline's model: constant during the run
  RowPipeline<rrr::State> pipe([&](const std::vector<rrr::State>& chunk) {
    for (const rrr::State& s : chunk) {
      if (lesson) check = watch.update(model, s);
      rows.append(buf, rrr::observe(model, s));
      if (buf.size() >= kFlushBytes) {
        sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
  });
  const Check run = runRrrScenario(sc.rrr, [&](const rrr::Model&, const rrr::State& s) { pipe.push(s); }, untilStep,
                                   &finalRun, sc.run ? &sc.run->rrr : nullptr);
  pipe.finish();
  sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
  sink->flush();
  if (!run.ok) {
    err << "simulate: " << run.message << "\n";
    return 1;
  }
  if (!savePath.empty()) {
    Scenario saved = sc;
    saved.run = ScenarioRun{};
    saved.run->rrr = finalRun;
    if (lesson) attachLesson(saved, *lesson);
    std::ofstream f(savePath, std::ios::binary | std::ios::trunc);
    f << serialiseScenario(saved);
    f.flush();
    if (!f) {
      err << "simulate: cannot write " << savePath << "\n";
      return 1;
    }
  }
  if (lesson) reportLesson(err, *lesson, check);
  if (!*sink) {
    err << "simulate: error writing " << (csvPath == "-" ? std::string("standard output") : csvPath) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int runSimulateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scenarioPath, csvPath = "-", lessonId, savePath, untilText;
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
    if ((a == "--until" || a == "--save") && i + 1 < args.size()) {
      (a == "--until" ? untilText : savePath) = args[++i];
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
    lesson = findAnyLesson(lessonId);
    if (!lesson) {
      err << "simulate: unknown lesson '" << lessonId << "' (lessons: " << allLessonIds() << ")\n";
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
  const Scenario& sc = parsed.scenario;
  // --until against the grid, the end and the run snapshot of the file's robot.
  const bool rrrRobot = sc.robot == Robot::Rrr;
  const double dt = rrrRobot ? sc.rrr.dt : sc.model.dt;
  const double duration = rrrRobot ? sc.rrr.duration : sc.duration;
  const std::int64_t total = rrrRobot ? totalRrrSteps(sc.rrr) : totalSteps(sc);
  std::int64_t untilStep = total;
  if (!untilText.empty()) {
    double t = 0.0;
    if (!parseTime(untilText, t)) {
      err << "simulate: --until must be a time in s (a number ≥ 0), got '" << untilText << "'\n";
      return 2;
    }
    const double n = std::round(t / dt);
    if (std::fabs(n * dt - t) > 1e-9 * std::max(1.0, t)) {
      err << "simulate: --until " << untilText << " s is not a multiple of dt = " << dt << " s\n";
      return 1;
    }
    untilStep = static_cast<std::int64_t>(n);
    if (untilStep > total) {
      err << "simulate: --until " << untilText << " s is after the end (duration = " << duration << " s)\n";
      return 1;
    }
    const std::int64_t runStep = !sc.run ? 0 : rrrRobot ? sc.run->rrr.state.step : sc.run->state.step;
    const double runT = !sc.run ? 0.0 : rrrRobot ? sc.run->rrr.state.t : sc.run->state.t;
    if (sc.run && untilStep < runStep) {
      err << "simulate: --until " << untilText << " s is before the run's t = " << runT << " s\n";
      return 1;
    }
  }
  if (rrrRobot) return simulateRrr(sc, csvPath, untilStep, savePath, lesson, out, err);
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
  ScenarioRun finalRun;
  CsvRowWriter rows;
  // Stepping here, observing + formatting + writing on the pipeline's thread (the model is
  // the scenario's, constant during the run).
  const Model& model = sc.model;
  RowPipeline<State> pipe([&](const std::vector<State>& chunk) {
    for (const State& s : chunk) {
      if (lesson) check = watch.update(model, s);
      rows.append(buf, observe(model, s));
      if (buf.size() >= kFlushBytes) {
        sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
  });
  const Check run = runScenario(sc, [&](const Model&, const State& s) { pipe.push(s); }, untilStep, &finalRun);
  pipe.finish();
  sink->write(buf.data(), static_cast<std::streamsize>(buf.size()));
  sink->flush();
  if (!run.ok) {
    err << "simulate: " << run.message << "\n";
    return 1;
  }
  if (!savePath.empty()) {
    Scenario saved = sc;
    saved.run = finalRun;
    if (lesson) attachLesson(saved, *lesson);
    std::ofstream f(savePath, std::ios::binary | std::ios::trunc);
    f << serialiseScenario(saved);
    f.flush();
    if (!f) {
      err << "simulate: cannot write " << savePath << "\n";
      return 1;
    }
  }
  if (lesson) reportLesson(err, *lesson, check);
  if (!*sink) {
    err << "simulate: error writing " << (csvPath == "-" ? std::string("standard output") : csvPath) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace fivebar
