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
  std::string scenarioText;  // a scenario file's JSON ("" = the default lab)
  std::string lessonId;      // or a built-in lesson (its banner and live check shown too)
  double time = 0.0;         // s of simulated time to run the scenario before the capture
  std::string statePath;     // if set, the app state JSON is written there too
  // issue 17: a vector figure of the last frame (the same drawing code as the PNG)
  std::string svgPath;       // "" = none; pngPath may then be empty
  unsigned svgPanels = 0b111u;  // ui::figureBit mask: mechanism, joint, plots
  bool svgPrint = true;      // light print colours (false: the screen's theme)
};

// Renders opt.frames frames at 60 Hz app time and writes the last one as PNG (and/or SVG).
bool renderToPng(const RenderOptions& opt, std::string& error);

}  // namespace fivebar::platform
