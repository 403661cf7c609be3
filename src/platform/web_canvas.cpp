#include "platform/web_canvas.hpp"

#include "platform/app_host.hpp"
#include "ui/app.hpp"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>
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

// GLFW's touch listeners press the mouse button without moving the pointer.
EM_JS(void, detachGlfwTouchListeners, (), {
  try {
    var c = Module['canvas'];
    c.removeEventListener('touchmove', GLFW.onMousemove, true);
    c.removeEventListener('touchstart', GLFW.onMouseButtonDown, true);
    c.removeEventListener('touchcancel', GLFW.onMouseButtonUp, true);
    c.removeEventListener('touchend', GLFW.onMouseButtonUp, true);
  } catch (e) {
    console.warn('touch: could not detach GLFW listeners: ' + e);
  }
});

namespace {

struct TouchState {
  std::map<long, fivebar::Vec2> active;  // identifier → canvas px
  fivebar::Vec2 pointer = fivebar::Vec2::Zero();
  bool down = false;        // one finger on the canvas
  bool justPressed = false; // pressed since the last frame (keep it down for one frame)
  bool releaseFrame = false;
  bool hidePointer = false;
  fivebar::Vec2 lastCentroid = fivebar::Vec2::Zero();
  double lastSpread = 0.0;
};
TouchState g_touch;

EM_BOOL onTouch(int type, const EmscriptenTouchEvent* e, void*) {
  const double dpr = devicePixelRatio();
  for (int i = 0; i < e->numTouches; ++i) {
    const EmscriptenTouchPoint& t = e->touches[i];
    if (!t.isChanged) continue;
    const fivebar::Vec2 p(t.targetX * dpr, t.targetY * dpr);
    if (type == EMSCRIPTEN_EVENT_TOUCHEND || type == EMSCRIPTEN_EVENT_TOUCHCANCEL) g_touch.active.erase(t.identifier);
    else g_touch.active[t.identifier] = p;
  }
  TouchState& s = g_touch;
  if (s.active.size() == 1) {
    const fivebar::Vec2 p = s.active.begin()->second;
    if (!s.down && type == EMSCRIPTEN_EVENT_TOUCHSTART) { s.justPressed = true; s.down = true; }
    s.pointer = p;
    s.hidePointer = false;
  } else if (s.active.size() == 2) {
    s.down = false;  // a pinch is not a drag
    const fivebar::Vec2 a = s.active.begin()->second, b = std::next(s.active.begin())->second;
    const fivebar::Vec2 centroid = 0.5 * (a + b);
    const double spread = (a - b).norm();
    if (type == EMSCRIPTEN_EVENT_TOUCHMOVE && s.lastSpread > 0.0 && spread > 0.0) {
      fivebar::ui::App* app = currentApp();
      if (app) app->gesture({centroid, centroid - s.lastCentroid, spread / s.lastSpread});
    }
    s.lastCentroid = centroid;
    s.lastSpread = spread;
  } else if (s.active.empty()) {
    if (s.down || s.justPressed) s.releaseFrame = true;
    s.down = false;
    s.lastSpread = 0.0;
  }
  return EM_TRUE;  // no emulated mouse events, no page scroll or zoom
}

}  // namespace

void applyTouchToImGui() {
  TouchState& s = g_touch;
  ImGuiIO& io = ImGui::GetIO();
  if (s.down || s.justPressed) {
    io.MousePos = ImVec2(static_cast<float>(s.pointer.x()), static_cast<float>(s.pointer.y()));
    io.MouseDown[0] = true;
    s.justPressed = false;
  } else if (s.releaseFrame) {
    io.MousePos = ImVec2(static_cast<float>(s.pointer.x()), static_cast<float>(s.pointer.y()));
    io.MouseDown[0] = false;
    s.releaseFrame = false;
    s.hidePointer = true;
  } else if (s.hidePointer) {
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);  // the finger left: nothing stays hovered
    s.hidePointer = false;
  }
}

EM_JS(unsigned, readFuzzSeed, (), {
  try {
    var q = new URLSearchParams(window.location.search);
    if (!q.has('fuzz')) return 0;
    var v = parseInt(q.get('fuzz'), 10);
    return (isFinite(v) && v > 0) ? (v >>> 0) : 1;
  } catch (e) {
    return 0;
  }
});

unsigned fuzzSeedFromUrl() { return readFuzzSeed(); }

void installWebHandlers() {
  detachGlfwTouchListeners();
  emscripten_set_touchstart_callback("#canvas", nullptr, EM_TRUE, onTouch);
  emscripten_set_touchmove_callback("#canvas", nullptr, EM_TRUE, onTouch);
  emscripten_set_touchend_callback("#canvas", nullptr, EM_TRUE, onTouch);
  emscripten_set_touchcancel_callback("#canvas", nullptr, EM_TRUE, onTouch);
  notifyPageAppReady();
}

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
  static char buffer[256];
  const fivebar::ui::App* app = fivebar::platform::currentApp();
  if (!app) return "{}";
  const fivebar::ui::FrameStats& s = app->stats();
  std::snprintf(buffer, sizeof buffer,
                "{\"frames\":%ld,\"cpu_ms\":%.4f,\"median_cpu_ms\":%.4f,\"p95_cpu_ms\":%.4f,\"fps\":%.2f}",
                s.frames, s.lastFrameCpuMs, s.medianCpuMs(), s.p95CpuMs(), s.fps);
  return buffer;
}

}  // extern "C"
