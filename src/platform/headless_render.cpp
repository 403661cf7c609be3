#include "platform/headless_render.hpp"

#include "ui/app.hpp"

#include <GL/osmesa.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <vector>

namespace fivebar::platform {

namespace {
struct MesaContext {
  OSMesaContext ctx = nullptr;
  ~MesaContext() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};
}  // namespace

bool renderToPng(const RenderOptions& opt, std::string& error) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  MesaContext mesa;
  mesa.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!mesa.ctx) {
    error = "cannot create an OSMesa OpenGL 3.3 core context";
    return false;
  }
  std::vector<std::uint8_t> buffer(static_cast<size_t>(opt.width) * opt.height * 4);
  if (!OSMesaMakeCurrent(mesa.ctx, buffer.data(), GL_UNSIGNED_BYTE, opt.width, opt.height)) {
    error = "cannot make the OSMesa context current";
    return false;
  }
  IMGUI_CHECKVERSION();
  ImGuiContext* imgui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(opt.width), static_cast<float>(opt.height));
  io.DeltaTime = 1.0f / 60.0f;
  bool ok = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!ok) error = "the ImGui OpenGL 3 renderer did not initialise";
  double cpuMs = 0.0;
  std::vector<double> frameMs;  // every frame's UI + GL time, for the timing summary
  if (ok) {
    ui::App app;
    app.setScale(opt.scale);
    const bool loaded = !opt.lessonId.empty() ? app.loadLesson(opt.lessonId)
                        : opt.scenarioText.empty() || app.loadScenarioText(opt.scenarioText);
    if (!loaded) {
      error = app.lab().lastMessage() ? app.lab().lastMessage()->text : "scenario not loaded";
      ok = false;
    } else if (opt.time > 0.0 && !app.lab().runUntil(opt.time)) {
      error = "the simulation stopped before t = " + std::to_string(opt.time) + " s";
      ok = false;
    }
    app.lab().pause();  // the picture shows time T: the drawn frames do not advance it
    for (long f = 0; ok && f < opt.frames; ++f) {
      if (f + 1 == opt.frames && !opt.svgPath.empty()) app.requestSvg(opt.svgPanels, opt.svgPrint);
      const auto t0 = std::chrono::steady_clock::now();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      app.frame(1.0 / 60.0);
      ImGui::Render();
      glViewport(0, 0, opt.width, opt.height);
      const auto bg = app.clearColor();
      glClearColor(bg[0], bg[1], bg[2], 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glFinish();
      cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      frameMs.push_back(cpuMs);
    }
    if (ok && !opt.statePath.empty()) {
      FILE* out = std::fopen(opt.statePath.c_str(), "w");
      if (!out) { error = "cannot write " + opt.statePath; ok = false; }
      else { std::fputs(app.stateJson().c_str(), out); std::fputc('\n', out); std::fclose(out); }
    }
    if (ok && !opt.svgPath.empty()) {
      FILE* out = std::fopen(opt.svgPath.c_str(), "wb");
      const std::string& svg = app.lastSvg();
      if (!out) { error = "cannot write " + opt.svgPath; ok = false; }
      else if (svg.empty()) { std::fclose(out); error = "no panel was drawn: nothing to write to " + opt.svgPath; ok = false; }
      else {
        std::fwrite(svg.data(), 1, svg.size(), out);
        std::fclose(out);
        std::printf("render: %s (SVG, %zu bytes)\n", opt.svgPath.c_str(), svg.size());
      }
    }
    std::vector<std::uint8_t> rgba(buffer.size());
    glReadPixels(0, 0, opt.width, opt.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    // GL rows run bottom-up, PNG rows top-down.
    const size_t stride = static_cast<size_t>(opt.width) * 4;
    std::vector<std::uint8_t> flipped(rgba.size());
    for (int y = 0; y < opt.height; ++y)
      std::copy_n(rgba.data() + (opt.height - 1 - y) * stride, stride, flipped.data() + y * stride);
    for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;  // opaque
    if (!ok || opt.pngPath.empty()) {
      // error already set, or no PNG asked for (an SVG only)
    } else if (!stbi_write_png(opt.pngPath.c_str(), opt.width, opt.height, 4, flipped.data(),
                        static_cast<int>(stride))) {
      error = "cannot write " + opt.pngPath;
      ok = false;
    } else {
      std::printf("render: %s %dx%d, %ld frames, last frame %.2f ms (UI + GL)\n", opt.pngPath.c_str(),
                  opt.width, opt.height, opt.frames, cpuMs);
      // Timing summary (scripts/bench.sh): the first frame also creates the GL objects and the
      // loci, so it is reported apart; median and mean over the others.
      std::vector<double> rest(frameMs.begin() + (frameMs.size() > 1 ? 1 : 0), frameMs.end());
      std::sort(rest.begin(), rest.end());
      double mean = 0.0;
      for (double v : rest) mean += v;
      mean /= static_cast<double>(rest.size());
      std::printf("render-timing: frames %zu first_ms %.3f median_ms %.3f mean_ms %.3f min_ms %.3f\n",
                  frameMs.size(), frameMs.front(), rest[(rest.size() - 1) / 2], mean, rest.front());
    }
    ImGui_ImplOpenGL3_Shutdown();
  }
  ImGui::DestroyContext(imgui);
  return ok;
}

}  // namespace fivebar::platform
