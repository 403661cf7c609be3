#include "platform/desktop_services.hpp"

#include "io/scenario.hpp"

#include <GL/gl.h>
#include <stb/stb_image_write.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace fivebar::platform {

std::string DesktopServices::saveText(const std::string& name, const std::string&, const std::string& text) {
  std::ofstream out(name, std::ios::binary);
  out << text;
  return out.good() ? name : "";
}

bool DesktopServices::requestOpenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (app) app->openFileText(path, "", "cannot open the file");
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (app) {
    if (s.size() > kMaxScenarioBytes) return app->openFileText(path, "", "larger than 1 MiB, not a scenario");
    return app->openFileText(path, s, "");
  }
  return false;
}

bool DesktopServices::copyText(const std::string& text) {
  std::printf("%s\n", text.c_str());  // no clipboard dependency: the terminal shows it
  return false;
}

void DesktopServices::showLink(const std::string&) {}

std::string DesktopServices::linkFor(const std::string& fragment) { return "index.html" + fragment; }

void DesktopServices::afterFrameDrawn(int w, int h) {
  if (pendingPng_.empty() || w <= 0 || h <= 0) return;
  std::vector<std::uint8_t> rgba(static_cast<size_t>(w) * h * 4), flipped(rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  const size_t stride = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(rgba.data() + (h - 1 - y) * stride, stride, flipped.data() + y * stride);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
  const bool ok = stbi_write_png(pendingPng_.c_str(), w, h, 4, flipped.data(), static_cast<int>(stride)) != 0;
  if (app) app->lab().post(ok ? "picture saved: " + pendingPng_ : "could not write " + pendingPng_,
                           ok ? Severity::Info : Severity::Error);
  pendingPng_.clear();
}

}  // namespace fivebar::platform
