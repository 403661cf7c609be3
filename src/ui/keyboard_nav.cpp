// Keyboard access on ImGui 1.86 (keyboard_nav.hpp): widen its tabbing request to every item,
// let Enter press the focused item, and draw a focus ring that scales with the UI.
#include "ui/keyboard_nav.hpp"

#include <imgui.h>
#include <imgui_internal.h>

namespace fivebar::ui {

bool focusRingShown() {
  const ImGuiContext* g = GImGui;
  return g && g->NavId != 0 && !g->NavDisableHighlight && g->NavWindow != nullptr;
}

void tabAndEnter(const char* homeWindowName) {
  ImGuiContext& g = *GImGui;
  ImGuiIO& io = g.IO;
  // ImGui asserts at the next NewFrame that a navigating context maps Space: a backend
  // without keys (the headless renders, the UI tests' contexts) does not navigate.
  if (io.KeyMap[ImGuiKey_Space] >= 0) io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  const bool tab = ImGui::IsKeyPressed(io.KeyMap[ImGuiKey_Tab], true) && !io.KeyCtrl && !io.KeyAlt;
  ImGuiWindow* home = ImGui::FindWindowByName(homeWindowName);
  if (tab && home && home->WasActive && (!g.NavWindow || g.NavWindow->RootWindowForNav != home)) {
    // The keyboard is not in the home window yet (nothing focused, or a view panel that has
    // no controls to tab to): the first Tab enters it, at its first control.
    ImGui::NavMoveRequestCancel();
    ImGui::FocusWindow(home);
    g.NavTabbingDir = io.KeyShift ? -1 : 0;
    ImGui::NavMoveRequestSubmit(ImGuiDir_None, io.KeyShift ? ImGuiDir_Up : ImGuiDir_Down, ImGuiNavMoveFlags_Tabbing,
                                ImGuiScrollFlags_KeepVisibleEdgeX | ImGuiScrollFlags_KeepVisibleEdgeY);
    g.NavTabbingResultFirst.Clear();
    g.NavTabbingCounter = -1;
  }
  if (g.NavMoveScoringItems && (g.NavMoveFlags & ImGuiNavMoveFlags_Tabbing) && tab) {
    // Every item is a stop (FocusApi: buttons, checkboxes, tabs too, not only fields), and Tab
    // moves on from the focused item (1.86 restarts at the first field when none is active).
    g.NavMoveFlags |= ImGuiNavMoveFlags_FocusApi;
    if (g.NavTabbingDir == 0 && g.NavId != 0 && g.NavWindow && g.NavWindow->RootWindowForNav == home) g.NavTabbingDir = +1;
  }
  // Enter on a focused control presses it, as Space does (1.86: ImGuiNavInput_Activate).
  const bool enter = ImGui::IsKeyPressed(io.KeyMap[ImGuiKey_Enter], false) ||
                     ImGui::IsKeyPressed(io.KeyMap[ImGuiKey_KeyPadEnter], false);
  if (enter && g.ActiveId == 0 && focusRingShown() && !io.WantTextInput) {
    g.NavActivateId = g.NavActivateDownId = g.NavActivatePressedId = g.NavId;
    g.NavActivateFlags = ImGuiActivateFlags_None;
  }
  // Esc takes the focus ring away at once (1.86 would first move it from a control inside the
  // tab to the tab's child window); Space is then run / pause again. A field keeps its own Esc.
  if (ImGui::IsKeyPressed(io.KeyMap[ImGuiKey_Escape], false) && !io.WantTextInput) g.NavDisableHighlight = true;
}

void drawFocusRing(float scale, unsigned color) {
  if (!focusRingShown()) return;
  const ImGuiContext& g = *GImGui;
  const ImGuiWindow* w = g.NavWindow;
  if (w->Hidden || !(w->Active || w->WasActive)) return;
  ImRect r = ImGui::WindowRectRelToAbs(const_cast<ImGuiWindow*>(w), w->NavRectRel[g.NavLayer]);
  if (r.GetWidth() <= 0.0f || r.GetHeight() <= 0.0f) return;
  const float thickness = 2.0f * scale + 1.0f;  // ImGui's own ring is 2 px at every DPR
  r.Expand(1.5f * scale + 0.5f * thickness);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImRect clip = w->ClipRect;
  clip.Expand(thickness + 2.0f * scale);
  dl->PushClipRect(clip.Min, clip.Max, false);
  dl->AddRect(r.Min, r.Max, color, g.Style.FrameRounding + 2.0f * scale, 0, thickness);
  dl->PopClipRect();
}

}  // namespace fivebar::ui
