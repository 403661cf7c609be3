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
  // issue 17: frames of a run, at times from, from + 1/fps, …, ≤ to (simulated s), stepped by
  // the Session (its one timeline), each drawn as one UI frame: DIR/frame-00000.png, …
  std::string framesDir;     // "" = a single picture (pngPath / svgPath)
  double from = 0.0, to = -1.0;  // to < 0: the scenario's duration
  double fps = 30.0;
  std::string videoPath;     // also encode the frames with ffmpeg (.mp4: H.264, .webm: VP9)
};

// The number of frames from..to at fps (both ends included when to − from is a whole number of
// frame periods).
long frameCount(double from, double to, double fps);
// ffmpeg on the PATH ("" if it is not installed).
std::string findFfmpeg();

// Renders opt.frames frames at 60 Hz app time and writes the last one as PNG (and/or SVG).
bool renderToPng(const RenderOptions& opt, std::string& error);
// Renders opt.framesDir's frames (and opt.videoPath) instead of one picture.
bool renderFrames(const RenderOptions& opt, std::string& error);

}  // namespace fivebar::platform
