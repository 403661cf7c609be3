// Files, links and pictures for the desktop app: plain files at the path typed in the UI
// (relative to the working directory), links printed to the terminal.
#pragma once

#include "ui/app.hpp"
#include "ui/platform_services.hpp"

#include <string>

namespace fivebar::platform {

class DesktopServices final : public ui::PlatformServices {
 public:
  ui::App* app = nullptr;
  std::string saveText(const std::string& fileName, const std::string& mime, const std::string& text) override;
  bool requestOpenFile(const std::string& pathHint) override;
  bool copyText(const std::string& text) override;
  void showLink(const std::string& fragment) override;
  std::string linkFor(const std::string& fragment) override;
  void requestPng(const std::string& fileName) override { pendingPng_ = fileName; }
  // Call after the frame is drawn into the current GL framebuffer (width × height px).
  void afterFrameDrawn(int width, int height);

 private:
  std::string pendingPng_;
};

}  // namespace fivebar::platform
