// fivebar-headless: the lab without a display or a GPU.
//   render   --png OUT.png [--width W] [--height H] [--scale S] [--frames N]
//            [--scenario FILE.json | --lesson ID] [--time T] [--state OUT.json]
//            [--svg OUT.svg [--svg-panel mechanism|joint|plots] [--svg-theme print|screen]]
//            renders the whole UI offscreen with OSMesa (llvmpipe) and writes a PNG; with a
//            scenario or lesson, the lab is loaded from it and simulated to time T first;
//            --svg also (or only) writes the panels of the last frame as a vector figure
//   simulate --scenario FILE.json | --lesson ID [--csv OUT.csv|-]   runs it, writes the CSV
//   lessons  lists the built-in lessons: "ID<TAB>title" per line
//   fuzz     [--frames N] [--seed S]   drives the whole UI with random input (no GL)
//   fk | ik  --scenario FILE.json   every kinematic solution as JSON (five-bar or 3-RRR)
// Exit status: 0 ok, 1 runtime failure or invalid input file, 2 bad command line.
#include "io/kinematics_command.hpp"
#include "io/lessons.hpp"
#include "io/scenario.hpp"
#include "io/simulate_command.hpp"
#include "platform/headless_fuzz.hpp"
#include "platform/headless_render.hpp"
#include "ui/figure_export.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

void usage(FILE* to) {
  std::fprintf(to,
               "usage: fivebar-headless render --png OUT.png [--width W] [--height H] [--scale S] [--frames N]\n"
               "                               [--scenario FILE.json | --lesson ID] [--time T] [--state OUT.json]\n"
               "                               [--svg OUT.svg [--svg-panel mechanism|joint|plots] [--svg-theme print|screen]]\n"
               "       fivebar-headless simulate --scenario FILE.json | --lesson ID [--csv OUT.csv|-]\n"
               "       fivebar-headless lessons\n"
               "       fivebar-headless fuzz [--frames N] [--seed S] [--check-every K]\n"
               "       fivebar-headless fk --scenario FILE.json | ik --scenario FILE.json\n");
}

bool parseNumber(const std::string& text, double lo, double hi, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v >= lo && v <= hi)) return false;
  out = v;
  return true;
}

bool readFile(const std::string& path, std::string& text, std::string& error) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) { error = path + ": cannot open"; return false; }
  text.clear();
  char buf[65536];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > fivebar::kMaxScenarioBytes) {
      std::fclose(f);
      error = path + ": larger than 1 MiB, not a scenario";
      return false;
    }
  }
  std::fclose(f);
  return true;
}

int runRender(const std::vector<std::string>& args) {
  fivebar::platform::RenderOptions opt;
  std::string scenarioPath, lessonId;
  bool panelGiven = false, themeGiven = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    double v = 0.0;
    if (a == "--png" && hasValue) {
      opt.pngPath = args[++i];
    } else if (a == "--state" && hasValue) {
      opt.statePath = args[++i];
    } else if (a == "--svg" && hasValue) {
      opt.svgPath = args[++i];
    } else if (a == "--svg-panel" && hasValue) {
      fivebar::ui::FigurePanel p{};
      if (!fivebar::ui::parseFigurePanel(args[++i], p)) {
        std::fprintf(stderr, "render: --svg-panel must be mechanism, joint or plots (not '%s')\n", args[i].c_str());
        return 2;
      }
      opt.svgPanels = fivebar::ui::figureBit(p);
      panelGiven = true;
    } else if (a == "--svg-theme" && hasValue) {
      const std::string& t = args[++i];
      if (t != "print" && t != "screen") {
        std::fprintf(stderr, "render: --svg-theme must be print or screen (not '%s')\n", t.c_str());
        return 2;
      }
      opt.svgPrint = t == "print";
      themeGiven = true;
    } else if (a == "--scenario" && hasValue) {
      scenarioPath = args[++i];
    } else if (a == "--lesson" && hasValue) {
      lessonId = args[++i];
    } else if (a == "--time" && hasValue && parseNumber(args[++i], 0, fivebar::kMaxDuration, v)) {
      opt.time = v;
    } else if (a == "--width" && hasValue && parseNumber(args[++i], 64, 8192, v)) {
      opt.width = static_cast<int>(v);
    } else if (a == "--height" && hasValue && parseNumber(args[++i], 64, 8192, v)) {
      opt.height = static_cast<int>(v);
    } else if (a == "--scale" && hasValue && parseNumber(args[++i], 0.5, 4, v)) {
      opt.scale = static_cast<float>(v);
    } else if (a == "--frames" && hasValue && parseNumber(args[++i], 1, 1e7, v)) {
      opt.frames = static_cast<long>(v);
    } else {
      std::fprintf(stderr, "render: bad or incomplete argument '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  if (opt.pngPath.empty() && opt.svgPath.empty()) {
    std::fprintf(stderr, "render: --png OUT.png or --svg OUT.svg is required\n");
    return 2;
  }
  if ((panelGiven || themeGiven) && opt.svgPath.empty()) {
    std::fprintf(stderr, "render: --svg-panel and --svg-theme need --svg OUT.svg\n");
    return 2;
  }
  std::string error;
  if (!scenarioPath.empty() && !lessonId.empty()) {
    std::fprintf(stderr, "render: give --scenario or --lesson, not both\n");
    return 2;
  }
  if (!lessonId.empty()) {
    const fivebar::Lesson* lesson = fivebar::findLesson(lessonId);
    if (!lesson) {
      std::fprintf(stderr, "render: unknown lesson '%s' (lessons: %s)\n", lessonId.c_str(),
                   fivebar::lessonIds().c_str());
      return 2;
    }
    opt.scenarioText = fivebar::serialiseScenario(lesson->scenario);
    opt.lessonId = lesson->id;
  }
  if (!scenarioPath.empty()) {
    if (!readFile(scenarioPath, opt.scenarioText, error)) {
      std::fprintf(stderr, "render: %s\n", error.c_str());
      return 1;
    }
    const fivebar::ScenarioParse parsed = fivebar::parseScenario(opt.scenarioText);
    if (!parsed.ok) {
      std::fprintf(stderr, "render: %s: %s\n", scenarioPath.c_str(), parsed.message.c_str());
      return 1;
    }
  }
  if (!fivebar::platform::renderToPng(opt, error)) {
    std::fprintf(stderr, "render: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "render") return runRender(args);
  if (cmd == "fuzz") {
    fivebar::platform::FuzzOptions fo;
    for (size_t i = 0; i < args.size(); ++i) {
      double v = 0.0;
      if (args[i] == "--frames" && i + 1 < args.size() && parseNumber(args[++i], 1, 1e9, v)) fo.frames = static_cast<long>(v);
      else if (args[i] == "--seed" && i + 1 < args.size() && parseNumber(args[++i], 0, 4294967295.0, v)) fo.seed = static_cast<std::uint32_t>(v);
      else if (args[i] == "--check-every" && i + 1 < args.size() && parseNumber(args[++i], 0, 1e9, v)) fo.checkEvery = static_cast<long>(v);
      else { std::fprintf(stderr, "fuzz: bad or incomplete argument '%s'\n", args[i].c_str()); return 2; }
    }
    return fivebar::platform::runUiFuzz(fo);
  }
  if (cmd == "simulate") return fivebar::runSimulateCommand(args, std::cout, std::cerr);
  if (cmd == "fk" || cmd == "ik") return fivebar::runKinematicsCommand(cmd, args, std::cout, std::cerr);
  if (cmd == "lessons" && args.empty()) {
    for (const fivebar::Lesson& l : fivebar::lessons()) std::printf("%s\t%s\n", l.id.c_str(), l.title.c_str());
    return 0;
  }
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(stdout);
    return 0;
  }
  std::fprintf(stderr, "fivebar-headless: unknown command '%s'\n", cmd.c_str());
  usage(stderr);
  return 2;
}
