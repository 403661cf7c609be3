#include "platform/web_canvas.hpp"

#include "platform/app_host.hpp"
#include "ui/app.hpp"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace fivebar::platform {

float devicePixelRatio() {
  const double r = emscripten_get_device_pixel_ratio();
  return r > 0.0 && std::isfinite(r) ? static_cast<float>(r) : 1.0f;
}

void syncCanvasSize(int& width, int& height) {
  double cssW = 0.0, cssH = 0.0;
  emscripten_get_element_css_size("#canvas", &cssW, &cssH);
  const double dpr = devicePixelRatio();
  const int w = static_cast<int>(std::lround(std::max(1.0, cssW) * dpr));
  const int h = static_cast<int>(std::lround(std::max(1.0, cssH) * dpr));
  int curW = 0, curH = 0;
  emscripten_get_canvas_element_size("#canvas", &curW, &curH);
  if (curW != w || curH != h) emscripten_set_canvas_element_size("#canvas", w, h);
  width = w;
  height = h;
}

// Tells the page (web/boot.js) that the first frame is about to be drawn.
EM_JS(void, notifyPageAppReady, (), {
  if (typeof Module.onAppReady === 'function') Module.onAppReady();
});

void installWebHandlers() { notifyPageAppReady(); }

}  // namespace fivebar::platform

extern "C" {

// The app state as JSON: the hook through which the page and the browser tests see
// what the UI did. Module.ccall('fivebar_state_json', 'string', [], []).
EMSCRIPTEN_KEEPALIVE const char* fivebar_state_json() {
  static std::string buffer;
  const fivebar::ui::App* app = fivebar::platform::currentApp();
  buffer = app ? app->stateJson() : std::string("{}");
  return buffer.c_str();
}

// Frame statistics measured inside the app (CPU ms of the last frame, FPS).
EMSCRIPTEN_KEEPALIVE const char* fivebar_frame_stats_json() {
  static char buffer[160];
  const fivebar::ui::App* app = fivebar::platform::currentApp();
  if (!app) return "{}";
  const fivebar::ui::FrameStats& s = app->stats();
  std::snprintf(buffer, sizeof buffer, "{\"frames\":%ld,\"cpu_ms\":%.4f,\"fps\":%.2f}", s.frames,
                s.lastFrameCpuMs, s.fps);
  return buffer;
}

}  // extern "C"
