// fivebar-headless: the lab without a display or a GPU.
//   render   --png OUT.png [--width W] [--height H] [--scale S] [--frames N]
//            renders the whole UI offscreen with OSMesa (llvmpipe) and writes a PNG
// Exit status: 0 ok, 1 runtime failure, 2 bad command line.
#include "platform/headless_render.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

void usage(FILE* to) {
  std::fprintf(to,
               "usage: fivebar-headless render --png OUT.png [--width W] [--height H] [--scale S]"
               " [--frames N]\n");
}

bool parseNumber(const std::string& text, double lo, double hi, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v >= lo && v <= hi)) return false;
  out = v;
  return true;
}

int runRender(const std::vector<std::string>& args) {
  fivebar::platform::RenderOptions opt;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    double v = 0.0;
    if (a == "--png" && hasValue) {
      opt.pngPath = args[++i];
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
  if (opt.pngPath.empty()) {
    std::fprintf(stderr, "render: --png OUT.png is required\n");
    return 2;
  }
  std::string error;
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
  if (cmd == "--help" || cmd == "-h") {
    usage(stdout);
    return 0;
  }
  std::fprintf(stderr, "fivebar-headless: unknown command '%s'\n", cmd.c_str());
  usage(stderr);
  return 2;
}
