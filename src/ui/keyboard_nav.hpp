// Keyboard access (issue 12, part 4) on top of Dear ImGui 1.86's keyboard navigation:
// - Tab / Shift+Tab step through *every* control of the keyboard's window in submission order
//   (1.86 stops only at text fields, sliders and drags: ImGuiItemFlags_Inputable), and the
//   first Tab from any other window enters `home` (the control panel, or an open overlay);
// - Enter presses the focused control as Space does (1.86 maps Enter to "input" only, which
//   starts editing a field but does not press a button or a tab);
// - Esc takes the focus ring away (a field's own Esc cancels its edit first);
// - a focus ring thick enough to read at every DPR, drawn over the focused control.
// Call tabAndEnter() after ImGui::NewFrame() and before the windows are submitted;
// drawFocusRing() after them.
#pragma once

struct ImGuiWindow;

namespace fivebar::ui {

// The focus ring is on a control: the keyboard is navigating (a mouse click hides the ring).
bool focusRingShown();
void tabAndEnter(const char* homeWindowName);
void drawFocusRing(float scale, unsigned color);

}  // namespace fivebar::ui
