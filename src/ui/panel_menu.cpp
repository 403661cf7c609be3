// The control panel's header on a touch screen (issue 12): one row of finger-sized buttons —
// undo, redo, and a menu that holds the rows a mouse user sees above the tabs (display
// options, language, robot, exports, file). At 40 CSS px those rows would push the tabs below
// a phone's fold; folded, the tabs stay in sight.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

namespace fivebar::ui {

namespace {
constexpr const char* kMenuPopup = "##header_menu";
}  // namespace

void App::drawFoldedHeader() {
  if (pngAfterMenu_ && !menuOpen_) {  // the frame after the menu closed: the picture without it
    if (services_) services_->requestPng(*pngAfterMenu_);
    pngAfterMenu_.reset();
  }
  const ImVec2 panelPos = ImGui::GetWindowPos();
  const float panelW = ImGui::GetWindowWidth();
  if (ImGui::Button(trLabel("menu.open", "menu").c_str()) || requestMenu_) ImGui::OpenPopup(kMenuPopup);
  requestMenu_ = false;
  mark("menu.open");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("menu.open_tip"));
  const float below = ImGui::GetItemRectMax().y + ImGui::GetStyle().ItemSpacing.y;
  ImGui::SameLine();
  drawUndoRedo();
  drawRecordProgress();  // issue 17: a recording's progress and Stop stay in sight

  // The menu as wide as the panel, under its button; lifted when it would leave the screen,
  // and scrolling when the screen is shorter than it.
  const float displayH = ImGui::GetIO().DisplaySize.y;
  float y = below;
  if (menuHeight_ > 0.0f && y + menuHeight_ > displayH) y = std::max(0.0f, displayH - menuHeight_);
  ImGui::SetNextWindowPos(ImVec2(panelPos.x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(panelW, 0.0f), ImVec2(panelW, displayH));
  ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_PopupBg);
  bg.w = 1.0f;  // opaque: the tab's fields under it would read through
  ImGui::PushStyleColor(ImGuiCol_PopupBg, bg);
  menuOpen_ = ImGui::BeginPopup(kMenuPopup);
  ImGui::PopStyleColor();
  if (!menuOpen_) return;
  // What a tap in the menu did: a button pressed, or a change that shows something else (a
  // robot, a language, help), closes the menu; a checkbox leaves it open.
  const Robot robot = lab_.robot();
  const std::string lang = language();
  const bool welcome = welcomeOpen_, keys = keysHelpOpen_, rec = recording_;
  const Message* before = lab_.lastMessage();
  const double beforeAt = before ? before->wallTime : -1.0;
  const std::string beforeText = before ? before->text : std::string();

  drawOptionsRow();
  drawLanguageMenu();
  drawRobotSelector();
  const bool acted = drawExportsAndFile(false);
  countOverflow();
  menuHeight_ = ImGui::GetWindowHeight();

  const Message* after = lab_.lastMessage();
  const bool posted = after && (after->wallTime != beforeAt || after->text != beforeText);
  if (acted || lab_.robot() != robot || language() != lang || welcomeOpen_ != welcome || keysHelpOpen_ != keys ||
      recording_ != rec || posted) {
    ImGui::CloseCurrentPopup();
    menuOpen_ = false;
  }
  ImGui::EndPopup();
}

}  // namespace fivebar::ui
