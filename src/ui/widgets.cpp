#include "ui/widgets.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FindRenderedTextEnd: the shown part of a label

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>
#include <unordered_map>

namespace fivebar::ui {

namespace {
bool gTouchTargets = false;  // an active TouchTargets scope is open
float gTouchHeight = 0.0f;   // its target height, px

// The value being typed into each number field, by widget id, until it is committed.
std::unordered_map<ImGuiID, double>& pendingEdits() {
  static std::unordered_map<ImGuiID, double> pending;
  return pending;
}
}  // namespace

namespace {
// Lines broken at spaces only: ImGui 1.86 also breaks after '.' and ',', which cut numbers in
// two ("0.\n812"). One text item with the breaks as newlines (the lines keep ImGui's line
// height); a word longer than the line is left to ImGui's own wrap.
void textAtSpaces(const std::string& text) {
  const float width = ImGui::GetContentRegionAvail().x;
  std::string out, line;
  out.reserve(text.size() + 8);
  const auto endLine = [&] {
    out += line;
    line.clear();
  };
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t j = std::min(text.find_first_of(" \n", i), text.size());
    const std::string word = text.substr(i, j - i);
    const std::string next = line.empty() ? word : line + " " + word;
    if (!line.empty() && ImGui::CalcTextSize(next.c_str()).x > width) {
      endLine();
      out += '\n';
      line = word;
    } else {
      line = next;
    }
    if (j < text.size() && text[j] == '\n') {
      endLine();
      out += '\n';
    }
    i = j + 1;
  }
  endLine();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(out.c_str(), out.c_str() + out.size());
  ImGui::PopTextWrapPos();
}

void wrappedV(ImU32 col, bool colored, const char* fmt, va_list args) {
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, args);
  std::string buf(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(&buf[0], buf.size() + 1, fmt, again);
  va_end(again);
  if (colored) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(col));
  textAtSpaces(buf);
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

float helpMarkerWidth() {
  const float mark = ImGui::CalcTextSize("(?)").x;
  return gTouchTargets ? std::max(mark, gTouchHeight) : mark;
}

void helpMarker(const char* text) {
  const ImVec2 mark = ImGui::CalcTextSize("(?)");
  if (gTouchTargets) {  // a finger-sized target: "(?)" centred in a 40 px square (hold for the text)
    const ImVec2 box(helpMarkerWidth(), std::max(mark.y, gTouchHeight));
    sameLineIfFits(box.x);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::PushID(text);  // one id per marker: two in a row would share "##help"
    ImGui::InvisibleButton("##help", box);
    ImGui::PopID();
    ImGui::GetWindowDrawList()->AddText(ImVec2(at.x + 0.5f * (box.x - mark.x), at.y + 0.5f * (box.y - mark.y)),
                                        ImGui::GetColorU32(ImGuiCol_TextDisabled), "(?)");
  } else {
    sameLineIfFits(mark.x);
    ImGui::TextDisabled("(?)");
  }
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

bool numberField(const char* label, double& v, const char* fmt, float widthEm) {
  // A label too long for the line ("límite de par 1 [N·m] (0 = sin límite)" on a phone) goes
  // wrapped above its field instead of being cut off at the panel's edge.
  const char* shownEnd = ImGui::FindRenderedTextEnd(label);
  std::string above;
  if (shownEnd != label && numberFieldWidth(label, widthEm) > ImGui::GetContentRegionAvail().x) {
    textAtSpaces(std::string(label, shownEnd));
    const char* idPart = std::strstr(label, "###");
    above = idPart ? std::string(idPart) : "##" + std::string(label);  // the field alone
  }
  const char* fieldLabel = above.empty() ? label : above.c_str();
  auto& pending = pendingEdits();
  const ImGuiID id = ImGui::GetID(fieldLabel);
  const auto it = pending.find(id);
  double tmp = it != pending.end() ? it->second : (std::isfinite(v) ? v : 0.0);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * widthEm);
  ImGui::InputDouble(fieldLabel, &tmp, 0.0, 0.0, fmt);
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
    if (i > 0) sameLineIfFits(numberFieldWidth(labels[i], widthEm));
    ImGui::PushID(i);
    changed |= numberField(labels[i], v[static_cast<std::size_t>(i)], fmt, widthEm);
    ImGui::PopID();
    if (after) after(i);
  }
  ImGui::PopID();
  return changed;
}

bool fitsOnLine(float width) {
  const float lastRight = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
  return lastRight + ImGui::GetStyle().ItemSpacing.x + width <= ImGui::GetWindowContentRegionMax().x;
}

void sameLineIfFits(float width) {
  if (fitsOnLine(width)) ImGui::SameLine();
}

float checkboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

TouchTargets::TouchTargets(bool on, float scale) : on_(on && !gTouchTargets) {
  if (!on_) return;
  gTouchHeight = kTouchTargetCss * scale;
  const ImVec2 pad = ImGui::GetStyle().FramePadding;
  const float y = 0.5f * (gTouchHeight - ImGui::GetFontSize());
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(pad.x, std::max(pad.y, y)));
  gTouchTargets = true;
}

TouchTargets::~TouchTargets() {
  if (!on_) return;
  ImGui::PopStyleVar();
  gTouchTargets = false;
}

float minItemHeight() { return gTouchTargets ? gTouchHeight : 0.0f; }

// On touch a full button, at least as wide as it is high ("?" would be a sliver).
bool smallButton(const char* label) {
  return gTouchTargets ? ImGui::Button(label, ImVec2(smallButtonWidth(label), 0.0f)) : ImGui::SmallButton(label);
}

float smallButtonWidth(const char* label) {
  const float natural = ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
  return gTouchTargets ? std::max(natural, gTouchHeight) : natural;
}

float numberFieldWidth(const char* label, float widthEm) {
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  return ImGui::GetFontSize() * widthEm + (text > 0.0f ? ImGui::GetStyle().ItemInnerSpacing.x + text : 0.0f);
}

float sameLineTextWidth(const char* text) {
  return ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize(text, nullptr, true).x;
}

bool enterPressed() {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
}

}  // namespace fivebar::ui
