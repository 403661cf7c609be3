#include "platform/web_canvas.hpp"

#include "platform/app_host.hpp"
#include "ui/app.hpp"
#include "platform/glfw_input.hpp"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cfloat>
#include <cstdlib>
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
  bool down = false;                     // one finger on the canvas, as the left button
  fivebar::Vec2 pointer = fivebar::Vec2::Zero();
  fivebar::Vec2 lastCentroid = fivebar::Vec2::Zero();
  double lastSpread = 0.0;
};
TouchState g_touch;

// The fingers go to the same input queue as the mouse (glfw_input.hpp).
void queueMove(const fivebar::Vec2& p) { queuePointer(p.x(), p.y()); }

void fingerUp(bool hidePointer) {
  if (g_touch.down) queueButton(0, false);
  g_touch.down = false;
  if (hidePointer) queuePointer(-FLT_MAX, -FLT_MAX);  // the finger left: nothing stays hovered
}

// A touch screen (a phone, a tablet): taller hit targets, swipe to scroll (issue 12).
EM_JS(int, jsTouchScreen, (), {
  try { return (navigator.maxTouchPoints > 0 || window.matchMedia('(pointer: coarse)').matches) ? 1 : 0; }
  catch (e) { return 0; }
});

EM_JS(void, jsProxyFocus, (int numeric), {
  if (typeof fivebarProxyFocus === 'function') fivebarProxyFocus(numeric !== 0);
});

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
  if (fivebar::ui::App* app = currentApp(); app && !app->touchScreen()) app->setTouchScreen(true);  // a finger came
  if (s.active.size() == 1) {
    const fivebar::Vec2 p = s.active.begin()->second;
    queueMove(p);
    if (!s.down && type == EMSCRIPTEN_EVENT_TOUCHSTART) {
      queueButton(0, true);
      s.down = true;
    }
    s.pointer = p;
  } else if (s.active.size() == 2) {
    fingerUp(false);  // a pinch is not a drag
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
    // A tap that ends on a number field: focus the text proxy now, inside the touch event, as
    // iOS opens its keyboard only then; the field itself activates in the next frames.
    const fivebar::ui::App* app = currentApp();
    if (type == EMSCRIPTEN_EVENT_TOUCHEND && app && app->textFieldAt(s.pointer)) jsProxyFocus(1);
    fingerUp(true);
    s.lastSpread = 0.0;
  }
  return EM_TRUE;  // no emulated mouse events, no page scroll or zoom
}

}  // namespace

namespace {
EM_JS(int, jsProxyFocused, (), { return typeof fivebarProxyFocused === 'function' && fivebarProxyFocused() ? 1 : 0; });
// The proxy's value since the last frame into *text (returns 1 when there is one); its key.
EM_JS(int, jsProxyTake, (char* text, int size, int* key), {
  if (typeof fivebarProxyTake !== 'function') return 0;
  var r = fivebarProxyTake();
  HEAP32[key >> 2] = r.key;
  if (r.value === null) return 0;
  stringToUTF8(r.value, text, size);
  return 1;
});
EM_JS(void, jsProxyOpen, (const char* text, int numeric), {
  if (typeof fivebarProxyOpen === 'function') fivebarProxyOpen(UTF8ToString(text), numeric !== 0);
});
EM_JS(void, jsProxyClose, (), { if (typeof fivebarProxyClose === 'function') fivebarProxyClose(); });

unsigned g_proxyField = 0;  // the ImGui id the proxy edits (0: closed)
int g_injectedKey = -1;     // ImGui key index pressed for one frame by the proxy
}  // namespace

void applyTextProxy() {
  ImGuiIO& io = ImGui::GetIO();
  if (g_injectedKey >= 0) {
    io.KeysDown[g_injectedKey] = false;
    g_injectedKey = -1;
  }
  if (!jsProxyFocused() && g_proxyField == 0) return;
  // The proxy owns the keyboard: the canvas' key events (GLFW listens on the window) would type
  // each character a second time.
  io.InputQueueCharacters.resize(0);
  for (bool& k : io.KeysDown) k = false;
  io.KeyCtrl = io.KeyShift = io.KeyAlt = io.KeySuper = false;
  char text[256];
  int key = 0;
  ui::App* app = currentApp();
  if (jsProxyTake(text, sizeof text, &key) && app) app->replaceActiveText(text);
  const int index = key == 1 ? io.KeyMap[ImGuiKey_Enter] : key == 2 ? io.KeyMap[ImGuiKey_Escape]
                  : key == 3 ? io.KeyMap[ImGuiKey_Tab] : -1;
  if (index >= 0 && index < static_cast<int>(sizeof io.KeysDown / sizeof io.KeysDown[0])) {
    io.KeysDown[index] = true;  // released at the next frame
    g_injectedKey = index;
  }
}

void syncTextProxy() {
  const ui::App* app = currentApp();
  if (!app) return;
  const ui::App::TextField f = app->activeTextField();
  if (f.id != 0 && f.id != g_proxyField) jsProxyOpen(f.text.c_str(), f.numeric ? 1 : 0);
  else if (f.id == 0 && g_proxyField != 0) jsProxyClose();
  g_proxyField = f.id;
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

// ---- files, links, pictures (web/fileio.js) ------------------------------------------
EM_JS(int, jsDownloadText, (const char* name, const char* mime, const char* text), {
  if (typeof window.fivebarDownloadText !== 'function') return 0;
  return window.fivebarDownloadText(UTF8ToString(name), UTF8ToString(text), UTF8ToString(mime)) ? 1 : 0;
});
EM_JS(int, jsPickTextFile, (), {
  if (typeof window.fivebarPickTextFile !== 'function') return 0;
  return window.fivebarPickTextFile('.json,application/json', 'fivebar_open_file', 1048576) ? 1 : 0;
});
EM_JS(int, jsCopyText, (const char* text), {
  if (typeof window.fivebarCopyText !== 'function') return 0;
  window.fivebarCopyText(UTF8ToString(text));
  return 1;
});
EM_JS(void, jsSetFragment, (const char* fragment), {
  if (typeof window.fivebarSetFragment === 'function') window.fivebarSetFragment(UTF8ToString(fragment));
});
EM_JS(char*, jsLinkFor, (const char* fragment), {
  var s = typeof window.fivebarLinkForFragment === 'function' ? window.fivebarLinkForFragment(UTF8ToString(fragment))
                                                              : UTF8ToString(fragment);
  var n = lengthBytesUTF8(s) + 1;
  var p = _malloc(n);
  stringToUTF8(s, p, n);
  return p;
});
EM_JS(char*, jsCurrentFragment, (), {
  var s = typeof window.fivebarCurrentFragment === 'function' ? window.fivebarCurrentFragment() : "";
  var n = lengthBytesUTF8(s) + 1;
  var p = _malloc(n);
  stringToUTF8(s, p, n);
  return p;
});
EM_JS(void, jsSaveCanvasPng, (const char* name), {
  if (typeof window.fivebarSaveCanvasPng === 'function') window.fivebarSaveCanvasPng(UTF8ToString(name));
});

// Recording the canvas (web/fileio.js, MediaRecorder).
EM_JS(char*, jsRecorderSupport, (), {
  var s = typeof window.fivebarRecorderSupport === 'function' ? window.fivebarRecorderSupport()
                                                              : 'the page has no recorder (fileio.js)';
  var n = lengthBytesUTF8(s) + 1, p = _malloc(n);
  stringToUTF8(s, p, n);
  return p;
});
EM_JS(int, jsStartRecording, (double fps), {
  return typeof window.fivebarStartRecording === 'function' && window.fivebarStartRecording(fps) ? 1 : 0;
});
EM_JS(void, jsStopRecording, (const char* name), {
  if (typeof window.fivebarStopRecording === 'function') window.fivebarStopRecording(UTF8ToString(name));
});

namespace {
std::string takeString(char* p) {
  std::string s = p ? p : "";
  std::free(p);
  return s;
}

// localStorage through web/fileio.js (it may be unavailable: private mode, file://).
EM_JS(char*, jsLoadSetting, (const char* key), {
  var v = typeof fivebarLoadSetting === 'function' ? fivebarLoadSetting(UTF8ToString(key)) : null;
  if (v === null || v === undefined) return 0;
  var n = lengthBytesUTF8(v) + 1, p = _malloc(n);
  stringToUTF8(v, p, n);
  return p;
});
EM_JS(void, jsSaveSetting, (const char* key, const char* value), {
  if (typeof fivebarSaveSetting === 'function') fivebarSaveSetting(UTF8ToString(key), UTF8ToString(value));
});

EM_JS(char*, jsUrlLanguage, (), {
  var v = "";
  try { v = new URLSearchParams(window.location.search).get('lang') || ""; } catch (e) {}
  var n = lengthBytesUTF8(v) + 1, p = _malloc(n);
  stringToUTF8(v, p, n);
  return p;
});
EM_JS(char*, jsSystemLanguage, (), {
  var v = (navigator.languages && navigator.languages[0]) || navigator.language || "";
  var n = lengthBytesUTF8(v) + 1, p = _malloc(n);
  stringToUTF8(v, p, n);
  return p;
});
EM_JS(void, jsShowLanguage, (const char* code), {
  document.documentElement.lang = UTF8ToString(code);
});

EM_JS(void, jsAnnounce, (const char* text), {
  if (typeof fivebarAnnounce === 'function') fivebarAnnounce(UTF8ToString(text));
});
EM_JS(void, jsDescribe, (const char* text), {
  if (typeof fivebarDescribe === 'function') fivebarDescribe(UTF8ToString(text));
});

class WebServices final : public ui::PlatformServices {
 public:
  std::string saveText(const std::string& name, const std::string& mime, const std::string& text) override {
    return jsDownloadText(name.c_str(), mime.c_str(), text.c_str()) ? "downloaded as " + name : "";
  }
  bool requestOpenFile(const std::string&) override { return jsPickTextFile() != 0; }
  bool copyText(const std::string& text) override { return jsCopyText(text.c_str()) != 0; }
  void showLink(const std::string& fragment) override { jsSetFragment(fragment.c_str()); }
  std::string linkFor(const std::string& fragment) override { return takeString(jsLinkFor(fragment.c_str())); }
  void requestPng(const std::string& name) override { pendingPng = name; }
  bool remembersSettings() const override { return true; }
  std::string loadSetting(const std::string& key, const std::string& fallback) override {
    char* v = jsLoadSetting(key.c_str());
    if (!v) return fallback;
    return takeString(v);
  }
  void saveSetting(const std::string& key, const std::string& value) override {
    jsSaveSetting(key.c_str(), value.c_str());
  }
  std::string recordingUnsupported() const override { return takeString(jsRecorderSupport()); }
  bool startRecording(double fps) override { return jsStartRecording(fps) != 0; }
  void stopRecording(const std::string& name) override { jsStopRecording(name.c_str()); }
  std::string urlLanguage() const override { return takeString(jsUrlLanguage()); }
  std::string systemLanguage() const override { return takeString(jsSystemLanguage()); }
  void showLanguage(const std::string& code) override { jsShowLanguage(code.c_str()); }
  void announce(const std::string& text) override { jsAnnounce(text.c_str()); }
  void describeState(const std::string& text) override { jsDescribe(text.c_str()); }
  std::string pendingPng;
};
WebServices g_services;
}  // namespace

ui::PlatformServices& webServices() { return g_services; }

void openInitialFragment() {
  ui::App* app = currentApp();
  const std::string fragment = takeString(jsCurrentFragment());
  if (app && !fragment.empty()) app->openLink(fragment);
}

void afterFrameDrawn() {
  if (g_services.pendingPng.empty()) return;
  jsSaveCanvasPng(g_services.pendingPng.c_str());  // same task as the drawing: the buffer is intact
  g_services.pendingPng.clear();
}

void installWebHandlers() {
  detachGlfwTouchListeners();
  // The pointer, its buttons and the keys go to the queue instead of straight into ImGui
  // (these replace the backend's callbacks; applyInputQueue() feeds ImGui once per frame).
  if (ui::App* app = currentApp()) app->setTouchScreen(jsTouchScreen() != 0);
  if (GLFWwindow* w = glfwGetCurrentContext()) installQueuedInput(w);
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

// A URL fragment to open (web/fileio.js calls this on hashchange).
EMSCRIPTEN_KEEPALIVE int fivebar_open_link(const char* fragment) {
  fivebar::ui::App* app = fivebar::platform::currentApp();
  return app && fragment ? (app->openLink(fragment) ? 1 : 0) : 0;
}

// The file the user picked (web/fileio.js's picker callback).
EMSCRIPTEN_KEEPALIVE void fivebar_open_file(const char* name, const char* text, const char* error) {
  fivebar::ui::App* app = fivebar::platform::currentApp();
  if (app) app->openFileText(name ? name : "file", text ? text : "", error ? error : "");
}

// The whole lab as a scenario file (what Save writes).
EMSCRIPTEN_KEEPALIVE const char* fivebar_scenario_json() {
  static std::string buffer;
  const fivebar::ui::App* app = fivebar::platform::currentApp();
  buffer = app ? app->currentScenarioJson() : std::string("{}");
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
