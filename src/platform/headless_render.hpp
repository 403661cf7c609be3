// Offscreen rendering of the whole UI with OSMesa (software GL, no display, no GPU).
#pragma once

#include <string>

namespace fivebar::platform {

struct RenderOptions {
  std::string pngPath;
  int width = 1280;   // px
  int height = 800;   // px
  float scale = 1.0f; // UI scale (as devicePixelRatio in the browser)
  long frames = 3;    // frames drawn before the capture (ImGui settles layout in 2)
};

// Renders opt.frames frames at 60 Hz app time and writes the last one as PNG.
bool renderToPng(const RenderOptions& opt, std::string& error);

}  // namespace fivebar::platform
