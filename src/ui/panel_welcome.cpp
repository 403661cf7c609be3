// The welcome card (issue 13): on a first visit (web; remembered in localStorage through
// PlatformServices), what the lab is, "start with the Lessons", the main gestures and keys.
// The same card opens at any time with the Help button or H / ?.
#include "ui/app.hpp"
#include "ui/help_text.hpp"
#include "ui/strings.hpp"

#include <imgui.h>

#include <algorithm>

namespace fivebar::ui {

void App::drawWelcomeCard() {
  const ImVec2 ds = ImGui::GetIO().DisplaySize;
  const float w = std::min(ds.x - 16.0f * scale_, 560.0f * scale_);
  ImGui::SetNextWindowPos(ImVec2(0.5f * ds.x, 0.42f * ds.y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(w, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowFocus();
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_AlwaysAutoResize;
  bool open = true;
  if (ImGui::Begin(trLabel("welcome.title", "welcome").c_str(), &open, flags)) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(tr(help::kWelcomeWhat));
    ImGui::Spacing();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette(opt_.theme).ok), "%s", tr(help::kWelcomeStart));
    ImGui::Spacing();
    ImGui::TextUnformatted(tr(help::kWelcomeGestures));
    ImGui::Spacing();
    ImGui::TextUnformatted(tr(help::kWelcomeKeys));
    ImGui::PopTextWrapPos();
    ImGui::Spacing();
    if (ImGui::Button(trLabel("welcome.lessons", "welcome_lessons").c_str())) {
      requestTab_ = static_cast<int>(Tab::Lessons);
      open = false;
    }
    mark("welcome.lessons");
    ImGui::SameLine();
    if (ImGui::Button(trLabel("welcome.close", "welcome_close").c_str())) open = false;
    mark("welcome.close");
  }
  ImGui::End();
  if (!open) {
    welcomeOpen_ = false;
    if (services_) services_->saveSetting("welcome", "dismissed");
  }
}

}  // namespace fivebar::ui
