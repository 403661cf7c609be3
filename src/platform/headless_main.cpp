// fivebar-headless: the lab without a display or a GPU.
//   render   --png OUT.png [--width W] [--height H] [--scale S] [--frames N]
//            [--scenario FILE.json | --lesson ID] [--time T] [--state OUT.json]
//            [--svg OUT.svg [--svg-panel mechanism|joint|plots] [--svg-theme print|screen]]
//            renders the whole UI offscreen with OSMesa (llvmpipe) and writes a PNG; with a
//            scenario or lesson, the lab is loaded from it and simulated to time T first;
//            --svg also (or only) writes the panels of the last frame as a vector figure
//   render   --scenario FILE.json | --lesson ID --frames DIR [--from T0] [--to T1] [--fps N]
//            [--video OUT.mp4|OUT.webm] [--width W] [--height H] [--scale S]
//            numbered PNG frames of the whole UI (DIR/frame-00000.png …), the run stepped by
//            the Session to t = T0 + k/N; --video encodes them with ffmpeg (optional
//            dependency; without --frames the frames go to a temporary folder)
//   simulate --scenario FILE.json | --lesson ID [--csv OUT.csv|-]   runs it, writes the CSV
//   lessons  lists the built-in lessons: "ID<TAB>title" per line
//   fuzz     [--frames N] [--seed S]   drives the whole UI with random input (no GL)
//   fk | ik  --scenario FILE.json   every kinematic solution as JSON (five-bar or 3-RRR)
// Exit status: 0 ok, 1 runtime failure or invalid input file, 2 bad command line.
#include "io/kinematics_command.hpp"
#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "io/scenario.hpp"
#include "io/simulate_command.hpp"
#include "platform/headless_fuzz.hpp"
#include "platform/headless_render.hpp"
#include "ui/figure_export.hpp"

#include <unistd.h>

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
               "       fivebar-headless render --scenario FILE.json | --lesson ID --frames DIR [--from T0] [--to T1] [--fps N]\n"
               "                               [--video OUT.mp4|OUT.webm] [--width W] [--height H] [--scale S]\n"
               "       fivebar-headless simulate --scenario FILE.json | --lesson ID [--csv OUT.csv|-]\n"
               "       fivebar-headless lessons\n"
               "       fivebar-headless fuzz [--frames N] [--seed S] [--check-every K]\n"
               "       fivebar-headless fk --scenario FILE.json | ik --scenario FILE.json\n");
}

constexpr double kMaxFps = 120.0;
constexpr long kMaxFrames = 100000;  // about an hour at 30 fps

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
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
  bool panelGiven = false, themeGiven = false, timeGiven = false, rangeGiven = false;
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
      timeGiven = true;
    } else if (a == "--from" && hasValue) {
      if (!parseNumber(args[++i], 0, fivebar::kMaxDuration, v)) {
        std::fprintf(stderr, "render: --from must be a time in s in [0, %g] (not '%s')\n", fivebar::kMaxDuration, args[i].c_str());
        return 2;
      }
      opt.from = v;
      rangeGiven = true;
    } else if (a == "--to" && hasValue) {
      if (!parseNumber(args[++i], 0, fivebar::kMaxDuration, v)) {
        std::fprintf(stderr, "render: --to must be a time in s in [0, %g] (not '%s')\n", fivebar::kMaxDuration, args[i].c_str());
        return 2;
      }
      opt.to = v;
      rangeGiven = true;
    } else if (a == "--fps" && hasValue) {
      if (!parseNumber(args[++i], 1, kMaxFps, v)) {
        std::fprintf(stderr, "render: --fps must be a frame rate in [1, %g] (not '%s')\n", kMaxFps, args[i].c_str());
        return 2;
      }
      opt.fps = v;
      rangeGiven = true;
    } else if (a == "--video" && hasValue) {
      opt.videoPath = args[++i];
      if (!endsWith(opt.videoPath, ".mp4") && !endsWith(opt.videoPath, ".webm")) {
        std::fprintf(stderr, "render: --video must end in .mp4 or .webm (not '%s')\n", opt.videoPath.c_str());
        return 2;
      }
    } else if (a == "--frames" && hasValue && !parseNumber(args[i + 1], -1e300, 1e300, v)) {
      opt.framesDir = args[++i];  // a folder: the frames of a run (a number: frames before the capture)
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
  const bool movie = !opt.framesDir.empty() || !opt.videoPath.empty();
  if (movie && (!opt.pngPath.empty() || !opt.svgPath.empty())) {
    std::fprintf(stderr, "render: give --png / --svg (one picture) or --frames DIR / --video (a run), not both\n");
    return 2;
  }
  if (movie && timeGiven) {
    std::fprintf(stderr, "render: with --frames or --video give the times as --from T0 --to T1, not --time\n");
    return 2;
  }
  if (!movie && rangeGiven) {
    std::fprintf(stderr, "render: --from, --to and --fps need --frames DIR or --video OUT.mp4\n");
    return 2;
  }
  if (movie && opt.to >= 0.0 && opt.to < opt.from) {
    std::fprintf(stderr, "render: --to %g s is before --from %g s\n", opt.to, opt.from);
    return 2;
  }
  if (movie && opt.to >= 0.0 && fivebar::platform::frameCount(opt.from, opt.to, opt.fps) > kMaxFrames) {
    std::fprintf(stderr, "render: %ld frames is too many (at most %ld: shorten the run or lower --fps)\n",
                 fivebar::platform::frameCount(opt.from, opt.to, opt.fps), kMaxFrames);
    return 2;
  }
  if (!movie && opt.pngPath.empty() && opt.svgPath.empty()) {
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
    const fivebar::Lesson* lesson = fivebar::findAnyLesson(lessonId);
    if (!lesson) {
      std::fprintf(stderr, "render: unknown lesson '%s' (lessons: %s)\n", lessonId.c_str(),
                   fivebar::allLessonIds().c_str());
      return 2;
    }
    opt.scenarioText = fivebar::serialiseScenario(lesson->scenario);
    opt.lessonId = lesson->id;  // either robot's: the lab runs its check (issue 16)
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
  if (movie) {
    if (!opt.videoPath.empty() && fivebar::platform::findFfmpeg().empty()) {  // say it before rendering
      std::fprintf(stderr, "render: --video needs ffmpeg, which is not installed. On Debian: sudo apt-get install "
                           "ffmpeg (scripts/setup.sh installs it for the tests), or write PNG frames with "
                           "--frames DIR and encode them elsewhere\n");
      return 1;
    }
    std::string tmp;
    if (opt.framesDir.empty()) {  // --video alone: the frames in a temporary folder, removed after
      char templ[] = "/tmp/fivebar-frames-XXXXXX";
      if (!mkdtemp(templ)) { std::fprintf(stderr, "render: cannot create a temporary folder\n"); return 1; }
      tmp = opt.framesDir = templ;
    }
    const bool ok = fivebar::platform::renderFrames(opt, error);
    if (!tmp.empty()) {
      for (long k = 0;; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%05ld.png", k);
        if (std::remove((tmp + name).c_str()) != 0) break;
      }
      rmdir(tmp.c_str());
    }
    if (!ok) {
      std::fprintf(stderr, "render: %s\n", error.c_str());
      return 1;
    }
    return 0;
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
    for (const fivebar::Lesson* l : fivebar::allLessons()) std::printf("%s\t%s\n", l->id.c_str(), l->title.c_str());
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
