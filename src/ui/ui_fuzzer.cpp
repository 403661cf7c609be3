#include "ui/ui_fuzzer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace fivebar::ui {

void UiFuzzer::inject(ImGuiIO& io, App& app) {
  const Vec2 size(std::max(1.0f, io.DisplaySize.x), std::max(1.0f, io.DisplaySize.y));
  // Pointer: jump somewhere new, or keep dragging from where it is.
  if (dragFrames_ > 0) {
    pointer_ += Vec2(uniform(-40, 40), uniform(-40, 40));
    --dragFrames_;
  } else if (chance(0.3)) {
    pointer_ = Vec2(uniform(-20, size.x() + 20), uniform(-20, size.y() + 20));
  }
  io.MousePos = ImVec2(static_cast<float>(pointer_.x()), static_cast<float>(pointer_.y()));
  // Buttons: left mostly, right/middle sometimes (pan).
  if (!down_ && chance(0.25)) {
    down_ = true;
    dragFrames_ = static_cast<int>(uniform(0, 12));
  } else if (down_ && dragFrames_ == 0 && chance(0.5)) {
    down_ = false;
  }
  io.MouseDown[0] = down_;
  io.MouseDown[1] = chance(0.03);
  io.MouseDown[2] = chance(0.01);
  if (chance(0.08)) io.MouseWheel += static_cast<float>(uniform(-3, 3));
  // Keys and characters: shortcuts, digits, signs, exponents, garbage, Enter / Tab / Escape.
  if (chance(0.15)) {
    static const char kChars[] = " rRfFmM12345.-+e0123456789xX%";
    io.AddInputCharacter(static_cast<unsigned>(kChars[static_cast<int>(uniform(0, sizeof kChars - 1))]));
  }
  if (chance(0.05)) {
    const ImGuiKey keys[] = {ImGuiKey_Enter, ImGuiKey_Tab, ImGuiKey_Escape, ImGuiKey_Backspace,
                             ImGuiKey_LeftArrow, ImGuiKey_RightArrow};
    const int k = io.KeyMap[keys[static_cast<int>(uniform(0, 6)) % 6]];
    if (k >= 0 && k < static_cast<int>(sizeof io.KeysDown / sizeof io.KeysDown[0])) io.KeysDown[k] = chance(0.5);
  }
  // Undo and redo chords now and then: Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y.
  {
    const bool chord = chance(0.02);
    io.KeyCtrl = chord;
    io.KeyShift = chord && chance(0.5);
    const int n = static_cast<int>(sizeof io.KeysDown / sizeof io.KeysDown[0]);
    const int z = io.KeyMap[ImGuiKey_Z], y = io.KeyMap[ImGuiKey_Y];
    const bool useZ = chance(0.7);
    if (z >= 0 && z < n) io.KeysDown[z] = chord && useZ;
    if (y >= 0 && y < n) io.KeysDown[y] = chord && !useZ;
  }
  // Switch robots now and then (issue 15), as the selector does, so every panel, tab and drag
  // of both robots gets the same nonsense.
  if (chance(0.004)) app.lab().setRobot(app.lab().robot() == Robot::FiveBar ? Robot::Rrr : Robot::FiveBar);
  // Jump to a tab now and then (the tab row is one thin strip a random click rarely hits), so
  // every tab of either robot — the 3-RRR's Dynamics and Control tabs too (issue 16) — gets
  // its share of clicks and typing.
  if (chance(0.01)) app.selectTab(static_cast<Tab>(static_cast<int>(uniform(0, kTabCount)) % kTabCount));
  // Two-pointer gestures: pan and pinch about a random point.
  if (chance(0.04)) {
    const Vec2 c(uniform(0, size.x()), uniform(0, size.y()));
    app.gesture({c, Vec2(uniform(-30, 30), uniform(-30, 30)), std::exp(uniform(-0.3, 0.3))});
  }
  ++events_;
}

}  // namespace fivebar::ui
