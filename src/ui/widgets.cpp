#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <unordered_map>

namespace fivebar::ui {

namespace {
// The value being typed into each number field, by widget id, until it is committed.
std::unordered_map<ImGuiID, double>& pendingEdits() {
  static std::unordered_map<ImGuiID, double> pending;
  return pending;
}
}  // namespace

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

bool numberField(const char* label, double& v, const char* fmt, float widthEm) {
  auto& pending = pendingEdits();
  const ImGuiID id = ImGui::GetID(label);
  const auto it = pending.find(id);
  double tmp = it != pending.end() ? it->second : (std::isfinite(v) ? v : 0.0);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * widthEm);
  ImGui::InputDouble(label, &tmp, 0.0, 0.0, fmt);
  if (ImGui::IsItemActive()) {
    pending[id] = tmp;
    return false;
  }
  if (it != pending.end()) {
    pending.erase(id);
    if (ImGui::IsItemDeactivatedAfterEdit() || tmp != v) {
      v = tmp;
      return true;
    }
  }
  return false;
}

void sameLineIfFits(float width) {
  const ImGuiStyle& st = ImGui::GetStyle();
  const float lastRight = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
  if (lastRight + st.ItemSpacing.x + width <= ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

float checkboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

float smallButtonWidth(const char* label) {
  return ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

bool enterPressed() {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
}

}  // namespace fivebar::ui
