// The help overlay of the keys (issue 12, part 4): every shortcut and the keyboard navigation,
// opened by the ? key or the "?" button of the control panel, closed by Esc or Close.
// The shortcuts themselves are App::handleKeyboard (app.cpp); this list must follow it.
#include "ui/app.hpp"
#include "ui/grid.hpp"
#include "ui/strings.hpp"

#include <imgui.h>

#include <algorithm>

namespace fivebar::ui {

namespace {
struct KeyRow {
  const char* keys;    // as printed on the keys (the same in every language)
  const char* action;  // string table key
};
constexpr KeyRow kKeyRows[] = {
    {"Space", "keys.space"},   {"R", "keys.reset"},        {"1 – 6", "keys.tabs"},
    {"M", "keys.mode"},        {"F", "keys.fit"},          {"V", "keys.video"},
    {"H", "keys.welcome"},     {"?", "keys.help"},         {"Ctrl+Z", "keys.undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "keys.redo"},                 {"Tab, Shift+Tab", "keys.tab"},
    {"← ↑ → ↓", "keys.arrows"}, {"Enter, Space", "keys.enter"}, {"Esc", "keys.esc"},
};
}  // namespace

void App::drawKeysHelp() {
  const ImVec2 ds = ImGui::GetIO().DisplaySize;
  const float w = std::min(ds.x - 16.0f * scale_, 560.0f * scale_);
  ImGui::SetNextWindowPos(ImVec2(0.5f * ds.x, 0.45f * ds.y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(w, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0.0f), ImVec2(w, ds.y - 16.0f * scale_));
  if (keysHelpAppearing_) ImGui::SetNextWindowFocus();  // the keyboard goes to the list at once
  keysHelpAppearing_ = false;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_AlwaysAutoResize;
  bool open = true;
  if (ImGui::Begin(trLabel("keys.title", "keys_help").c_str(), &open, flags)) {
    const float keyW = ImGui::GetFontSize() * 8.5f;
    {
      Grid grid({keyW, 0.0f}, true);
      for (const KeyRow& row : kKeyRows) {
        grid.nextRow();
        grid.column(0);  // wraps inside the column: "Ctrl+Shift+Z, Ctrl+Y"
        ImGui::TextUnformatted(row.keys);
        grid.column(1);
        ImGui::TextUnformatted(tr(row.action));
      }
      countGridOverflow(grid.overflowed(), "keys help");
    }
    if (ImGui::Button(trLabel("keys.close", "keys_close").c_str())) open = false;
    mark("keys.close");
    countOverflow();
    const ImVec2 a = ImGui::GetWindowPos(), b = ImVec2(a.x + ImGui::GetWindowWidth(), a.y + ImGui::GetWindowHeight());
    widgets_["keys.window"] = Rect{Vec2(a.x, a.y), Vec2(b.x, b.y)};
  }
  ImGui::End();
  if (!open) keysHelpOpen_ = false;
}

}  // namespace fivebar::ui
