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

bool enterPressed() {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
}

}  // namespace fivebar::ui
