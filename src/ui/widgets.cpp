#include "ui/widgets.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <unordered_map>

namespace fivebar::ui {

namespace {
// The value being typed into each number field, by widget id, until it is committed.
std::unordered_map<ImGuiID, double>& pendingEdits() {
  static std::unordered_map<ImGuiID, double> pending;
  return pending;
}
}  // namespace

namespace {
void wrappedV(ImU32 col, bool colored, const char* fmt, va_list args) {
  char buf[1024];
  std::vsnprintf(buf, sizeof buf, fmt, args);
  if (colored) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(col));
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(buf);
  ImGui::PopTextWrapPos();
  if (colored) ImGui::PopStyleColor();
}
}  // namespace

void textWrappedF(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  wrappedV(0, false, fmt, args);
  va_end(args);
}

void textWrappedColoredF(ImU32 col, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  wrappedV(col, true, fmt, args);
  va_end(args);
}

void textWrappedDisabledF(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  wrappedV(ImGui::GetColorU32(ImGuiCol_TextDisabled), true, fmt, args);
  va_end(args);
}

void helpMarker(const char* text) {
  sameLineIfFits(ImGui::CalcTextSize("(?)").x);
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

bool numberFields3(const char* title, const char* id, std::array<double, 3>& v, const char* const labels[3],
                   const char* fmt, float widthEm, const std::function<void(int)>& after) {
  if (title && *title) textWrappedF("%s", title);
  bool changed = false;
  ImGui::PushID(id);
  for (int i = 0; i < 3; ++i) {
    const float w = ImGui::GetFontSize() * widthEm + ImGui::GetStyle().ItemInnerSpacing.x +
                    ImGui::CalcTextSize(labels[i], nullptr, true).x;
    if (i > 0) sameLineIfFits(w);
    ImGui::PushID(i);
    changed |= numberField(labels[i], v[static_cast<std::size_t>(i)], fmt, widthEm);
    ImGui::PopID();
    if (after) after(i);
  }
  ImGui::PopID();
  return changed;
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
