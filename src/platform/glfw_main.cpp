// Entry point of the desktop app (GLFW window, OpenGL 3.3 core) and of the web app
// (emscripten's GLFW on a WebGL2 canvas). The only difference is the main loop and the
// canvas sizing, behind __EMSCRIPTEN__.
//   fivebar [--frames N]     N > 0: quit after N frames (used by the Xvfb smoke test)
#include "platform/app_host.hpp"
#include "platform/glfw_input.hpp"
#include "ui/app.hpp"
#include "ui/ui_fuzzer.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#include <emscripten.h>
#include "platform/web_canvas.hpp"
#else
#include "platform/desktop_services.hpp"
#include <GL/gl.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace {

struct Host {
  GLFWwindow* window = nullptr;
  fivebar::ui::App app;
  double lastTime = 0.0;
  long maxFrames = 0;
#ifndef __EMSCRIPTEN__
  fivebar::platform::DesktopServices services;
#endif
  std::unique_ptr<fivebar::ui::UiFuzzer> fuzzer;  // ?fuzz (web) or --fuzz SEED (desktop)
};
Host* g_host = nullptr;

float contentScale(GLFWwindow* w) {
#ifdef __EMSCRIPTEN__
  (void)w;
  return fivebar::platform::devicePixelRatio();
#else
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(w, &sx, &sy);
  return sx > 0.0f ? sx : 1.0f;
#endif
}

void frameOnce() {
  Host& h = *g_host;
  glfwPollEvents();
  int fbw = 0, fbh = 0;
#ifdef __EMSCRIPTEN__
  fivebar::platform::syncCanvasSize(fbw, fbh);
#else
  glfwGetFramebufferSize(h.window, &fbw, &fbh);
#endif
  if (h.app.setScale(contentScale(h.window))) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
#ifdef __EMSCRIPTEN__
  // Browser mouse events arrive in canvas pixels: the UI works in those, scaled by DPR.
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(fbw), static_cast<float>(fbh));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
#endif
  fivebar::platform::applyInputQueue();  // mouse, touch, keys: one frame's transitions (issue 12)
#ifdef __EMSCRIPTEN__
  fivebar::platform::applyTextProxy();  // the on-screen keyboard's text and keys (issue 12)
#endif
  if (h.fuzzer) h.fuzzer->inject(ImGui::GetIO(), h.app);
  const double now = glfwGetTime();
  const double dt = h.lastTime > 0.0 ? now - h.lastTime : 1.0 / 60.0;
  h.lastTime = now;
  ImGui::NewFrame();
  h.app.frame(dt);
#ifdef __EMSCRIPTEN__
  fivebar::platform::syncTextProxy();
#endif
  ImGui::Render();
  glViewport(0, 0, fbw, fbh);
  const auto bg = h.app.clearColor();
  glClearColor(bg[0], bg[1], bg[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
#ifdef __EMSCRIPTEN__
  fivebar::platform::afterFrameDrawn();
#else
  h.services.afterFrameDrawn(fbw, fbh);
  glfwSwapBuffers(h.window);
  if (h.maxFrames > 0 && h.app.stats().frames >= h.maxFrames) glfwSetWindowShouldClose(h.window, 1);
#endif
}

#ifdef __EMSCRIPTEN__
// Emscripten 3.1.6's GLFW passes the DOM wheel deltas raw (pixels, positive = down)
// instead of GLFW's notches (positive = up): convert, 100 px = one notch.
void onWebScroll(GLFWwindow*, double dx, double dy) {
  ImGuiIO& io = ImGui::GetIO();
  io.MouseWheelH += static_cast<float>(-dx / 100.0);
  io.MouseWheel += static_cast<float>(-dy / 100.0);
}
#endif

void onGlfwError(int code, const char* what) { std::fprintf(stderr, "GLFW error %d: %s\n", code, what); }

}  // namespace

namespace fivebar::platform {
ui::App* currentApp() { return g_host ? &g_host->app : nullptr; }
}  // namespace fivebar::platform

int main(int argc, char** argv) {
  long maxFrames = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
      maxFrames = std::strtol(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: fivebar [--frames N]\n");
      return 2;
    }
  }
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "fivebar: cannot initialise GLFW (no display?)\n");
    return 1;
  }
#ifdef __EMSCRIPTEN__
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  const char* glsl = "#version 300 es";
  int w = 0, h = 0;
  fivebar::platform::syncCanvasSize(w, h);
#else
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  const char* glsl = "#version 330 core";
  const int w = 1280, h = 800;
#endif
  GLFWwindow* window = glfwCreateWindow(w, h, "Five-Bar Lab", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "fivebar: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
#ifndef __EMSCRIPTEN__
  glfwSwapInterval(1);
#endif
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  static Host host;  // lives as long as the main loop, also after main returns on the web
  host.window = window;
  host.maxFrames = maxFrames;
  g_host = &host;
#ifndef __EMSCRIPTEN__
  host.services.app = &host.app;
  host.app.setPlatformServices(&host.services);
#endif
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init(glsl);
#ifndef __EMSCRIPTEN__
  fivebar::platform::installQueuedInput(window);  // the web's waits for the page (installWebHandlers)
#endif
#ifdef __EMSCRIPTEN__
  if (const unsigned seed = fivebar::platform::fuzzSeedFromUrl()) {
    host.fuzzer = std::make_unique<fivebar::ui::UiFuzzer>(seed);
    std::printf("fivebar: UI fuzz mode, seed %u\n", seed);
  }
  glfwSetScrollCallback(window, onWebScroll);  // replaces the backend's, see onWebScroll
  host.app.setPlatformServices(&fivebar::platform::webServices());
  fivebar::platform::openInitialFragment();
  fivebar::platform::installWebHandlers();
  emscripten_set_main_loop(frameOnce, 0, false);
  return 0;
#else
  while (!glfwWindowShouldClose(window)) frameOnce();
  std::printf("fivebar: %ld frames, last frame %.3f ms CPU\n", host.app.stats().frames,
              host.app.stats().lastFrameCpuMs);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
#endif
}
