#include "platform/headless_render.hpp"

#include "ui/app.hpp"

#include <GL/osmesa.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <stb/stb_image_write.h>

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace fivebar::platform {

namespace {
struct MesaContext {
  OSMesaContext ctx = nullptr;
  ~MesaContext() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

// One UI frame at 60 Hz app time, drawn into the current GL context; returns its ms (UI + GL).
double drawFrame(ui::App& app, int width, int height) {
  const auto t0 = std::chrono::steady_clock::now();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app.frame(1.0 / 60.0);
  ImGui::Render();
  glViewport(0, 0, width, height);
  const auto bg = app.clearColor();
  glClearColor(bg[0], bg[1], bg[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The frame buffer as opaque RGBA rows, top-down, written as PNG.
bool writeFramePng(const std::string& path, int width, int height) {
  const size_t stride = static_cast<size_t>(width) * 4;
  std::vector<std::uint8_t> rgba(stride * static_cast<size_t>(height));
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL rows run bottom-up, PNG rows top-down.
  std::vector<std::uint8_t> flipped(rgba.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(rgba.data() + static_cast<size_t>(height - 1 - y) * stride, stride, flipped.data() + y * stride);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;  // opaque
  return stbi_write_png(path.c_str(), width, height, 4, flipped.data(), static_cast<int>(stride)) != 0;
}

// Runs a program with arguments (no shell), waits; its exit status, or -1 if it did not start.
int runProgram(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

long frameCount(double from, double to, double fps) {
  if (!(to >= from) || !(fps > 0.0)) return 0;
  return static_cast<long>(std::floor((to - from) * fps + 1e-9)) + 1;
}

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = (end > start ? dirs.substr(start, end - start) : std::string(".")) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

// An OSMesa GL 3.3 core context drawing into `buffer`, with an ImGui context and its GL3
// renderer; false (and `error`) when any of them fails.
static bool openOffscreen(int width, int height, MesaContext& mesa, std::vector<std::uint8_t>& buffer, ImGuiContext*& imgui,
                   std::string& error) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  mesa.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!mesa.ctx) {
    error = "cannot create an OSMesa OpenGL 3.3 core context";
    return false;
  }
  buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(mesa.ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    error = "cannot make the OSMesa context current";
    return false;
  }
  IMGUI_CHECKVERSION();
  imgui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "the ImGui OpenGL 3 renderer did not initialise";
    return false;
  }
  return true;
}

bool renderToPng(const RenderOptions& opt, std::string& error) {
  MesaContext mesa;
  std::vector<std::uint8_t> buffer;
  ImGuiContext* imgui = nullptr;
  bool ok = openOffscreen(opt.width, opt.height, mesa, buffer, imgui, error);
  if (!ok && !imgui) return false;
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

// Frames of a run: the lab loaded, stepped by the Session to each frame's time (never by the
// drawing), one UI frame drawn per picture. Deterministic: llvmpipe renders the same bytes for
// the same frame, and the status line shows no wall-clock time (App::setDeterministic).
bool renderFrames(const RenderOptions& opt, std::string& error) {
  if (mkdir(opt.framesDir.c_str(), 0755) != 0 && errno != EEXIST) {
    error = "cannot create the folder " + opt.framesDir;
    return false;
  }
  MesaContext mesa;
  std::vector<std::uint8_t> buffer;
  ImGuiContext* imgui = nullptr;
  bool ok = openOffscreen(opt.width, opt.height, mesa, buffer, imgui, error);
  if (!ok && !imgui) return false;
  long written = 0;
  const auto start = std::chrono::steady_clock::now();
  double to = opt.to;
  if (ok) {
    ui::App app;
    app.setScale(opt.scale);
    app.setDeterministic(true);
    const bool loaded = !opt.lessonId.empty() ? app.loadLesson(opt.lessonId)
                        : opt.scenarioText.empty() || app.loadScenarioText(opt.scenarioText);
    if (!loaded) {
      error = app.lab().lastMessage() ? app.lab().lastMessage()->text : "scenario not loaded";
      ok = false;
    }
    const double duration = app.lab().document().setup.duration;
    if (ok && to < 0.0) to = duration;
    if (ok && (opt.from > duration || to > duration)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--from %g / --to %g s: the run lasts %g s", opt.from, to, duration);
      error = buf;
      ok = false;
    }
    const long n = frameCount(opt.from, to, opt.fps);
    if (ok && n < 1) {
      error = "no frame between --from and --to";
      ok = false;
    }
    app.lab().pause();
    for (long k = 0; ok && k < n; ++k) {
      // frame k shows t_k = from + k / fps, rounded by the Session to its step
      const double t = opt.from + static_cast<double>(k) / opt.fps;
      if (!app.lab().runUntil(std::min(t, to))) {
        error = "the simulation stopped before t = " + std::to_string(t) + " s";
        ok = false;
        break;
      }
      // The first picture lets ImGui settle its layout (opt.frames frames), the others take one.
      for (long f = 0; f < (k == 0 ? opt.frames : 1); ++f) drawFrame(app, opt.width, opt.height);
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%05ld.png", k);
      if (!writeFramePng(opt.framesDir + name, opt.width, opt.height)) {
        error = "cannot write " + opt.framesDir + name;
        ok = false;
      }
      ++written;
    }
    ImGui_ImplOpenGL3_Shutdown();
  }
  ImGui::DestroyContext(imgui);
  if (!ok) return false;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("frames: %ld PNG frames %dx%d in %s (t = %g … %g s at %g fps), %.1f s, %.1f ms per frame\n", written,
              opt.width, opt.height, opt.framesDir.c_str(), opt.from, to, opt.fps, secs, 1000.0 * secs / written);
  if (opt.videoPath.empty()) return true;

  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty()) {
    error = "--video needs ffmpeg, which is not installed. On Debian: sudo apt-get install ffmpeg "
            "(scripts/setup.sh installs it for the tests); the PNG frames are in " + opt.framesDir;
    return false;
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", opt.fps);
  std::vector<std::string> cmd = {ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                  "-i", opt.framesDir + "/frame-%05d.png"};
  if (endsWith(opt.videoPath, ".webm")) {
    // VP9, constant quality; realtime speed keeps it quick on a small machine
    cmd.insert(cmd.end(), {"-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "34", "-deadline", "realtime", "-cpu-used", "8",
                           "-row-mt", "1", "-pix_fmt", "yuv420p"});
  } else {
    // H.264 as every player and slide program reads it (even width and height for yuv420p)
    cmd.insert(cmd.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
                           "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart"});
  }
  cmd.push_back(opt.videoPath);
  const auto v0 = std::chrono::steady_clock::now();
  const int rc = runProgram(cmd);
  if (rc != 0) {
    error = "ffmpeg failed (exit " + std::to_string(rc) + ") encoding " + opt.videoPath;
    return false;
  }
  struct stat st {};
  stat(opt.videoPath.c_str(), &st);
  std::printf("video: %s, %ld frames at %g fps (%.2f s), %lld bytes, encoded in %.1f s\n", opt.videoPath.c_str(),
              written, opt.fps, static_cast<double>(written) / opt.fps, static_cast<long long>(st.st_size),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - v0).count());
  return true;
}

}  // namespace fivebar::platform
