#include "ui/theme.hpp"

namespace fivebar::ui {

namespace {
constexpr ImU32 rgba(int r, int g, int b, int a = 255) { return IM_COL32(r, g, b, a); }

// Okabe–Ito: vermillion (213,94,0), blue (0,114,178), reddish purple (204,121,167),
// bluish green (0,158,115), orange (230,159,0), sky blue (86,180,233), yellow (240,228,66).
// Serial loci are a true red (the paper's colour, not Okabe–Ito's vermillion, which reads as
// orange next to the orange trace); red against blue stays apart under deuteranopia and
// protanopia (red → dark olive, blue → blue; tests/browser/byhand.test.mjs simulates both on a
// screenshot), and the line styles (solid / dashed) tell them apart without colour at all.
const Palette kDark = {
    rgba(26, 26, 31), rgba(20, 20, 24), rgba(255, 255, 255, 18), rgba(255, 255, 255, 34),
    rgba(255, 255, 255, 110), rgba(235, 235, 240), rgba(160, 160, 170),
    rgba(228, 228, 234), rgba(150, 150, 160), rgba(240, 200, 70), rgba(30, 30, 30),
    rgba(200, 200, 210, 60),
    rgba(235, 50, 45), rgba(70, 150, 230), rgba(215, 130, 200), rgba(40, 190, 140),
    rgba(86, 180, 233, 34),
    rgba(240, 228, 66), rgba(86, 180, 233), rgba(230, 159, 0, 170), rgba(240, 200, 70),
    rgba(255, 255, 255), rgba(230, 159, 0), rgba(240, 110, 80), rgba(60, 200, 120),
    rgba(40, 190, 140), rgba(235, 50, 45), rgba(86, 180, 233),
    {26 / 255.f, 26 / 255.f, 31 / 255.f}};

const Palette kLight = {
    rgba(245, 245, 247), rgba(255, 255, 255), rgba(0, 0, 0, 16), rgba(0, 0, 0, 34),
    rgba(0, 0, 0, 120), rgba(25, 25, 30), rgba(100, 100, 110),
    rgba(50, 50, 60), rgba(120, 120, 130), rgba(200, 140, 0), rgba(255, 255, 255),
    rgba(60, 60, 70, 50),
    rgba(200, 20, 20), rgba(0, 114, 178), rgba(170, 70, 150), rgba(0, 140, 100),
    rgba(0, 114, 178, 26),
    rgba(180, 120, 0), rgba(0, 114, 178), rgba(200, 120, 0, 170), rgba(200, 140, 0),
    rgba(0, 0, 0), rgba(200, 120, 0), rgba(200, 50, 30), rgba(0, 140, 70),
    rgba(0, 140, 100), rgba(200, 20, 20), rgba(0, 114, 178),
    {245 / 255.f, 245 / 255.f, 247 / 255.f}};
}  // namespace

const Palette& palette(ThemeKind k) { return k == ThemeKind::Dark ? kDark : kLight; }

void applyImGuiStyle(ThemeKind k, float scale) {
  ImGuiStyle style;
  if (k == ThemeKind::Dark) ImGui::StyleColorsDark(&style);
  else ImGui::StyleColorsLight(&style);
  style.WindowRounding = 3.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.TabRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.ItemSpacing = ImVec2(8, 5);
  style.Colors[ImGuiCol_WindowBg] = ImGui::ColorConvertU32ToFloat4(palette(k).background);
  // The keyboard's focus ring (issue 12): amber on the dark theme, dark brown on the light one,
  // apart from the blue of ImGui's buttons, tabs and fields on both (keyboard_nav.cpp draws it).
  style.Colors[ImGuiCol_NavHighlight] = ImGui::ColorConvertU32ToFloat4(
      k == ThemeKind::Dark ? rgba(255, 200, 60) : rgba(150, 60, 0));
  // A slider's value is printed across its frame, over the grab: a translucent grab keeps
  // the frame's dark (light) plate behind those letters, so the text stays as legible as a field's.
  style.Colors[ImGuiCol_SliderGrab].w = 0.45f;
  style.Colors[ImGuiCol_SliderGrabActive].w = 0.6f;  // while dragged, a little stronger
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

}  // namespace fivebar::ui
