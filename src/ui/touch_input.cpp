// Swipe to scroll and tap-and-hold on a touch screen (touch_input.hpp).
#include "ui/touch_input.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>

namespace fivebar::ui {

namespace {
// The window a vertical swipe scrolls: the one under the finger or the first parent that can.
ImGuiWindow* scrollableAt(ImGuiWindow* w) {
  for (; w; w = w->ParentWindow)
    if (w->ScrollMax.y > 0.0f && !(w->Flags & ImGuiWindowFlags_NoScrollWithMouse)) return w;
  return nullptr;
}
}  // namespace

void updateTouch(TouchPress& t, float scale, double now) {
  ImGuiContext& g = *GImGui;
  const ImGuiIO& io = g.IO;
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    t = TouchPress{};
    t.tracking = true;
    t.startX = io.MousePos.x;
    t.startY = io.MousePos.y;
    t.startTime = now;
    t.startFrame = g.FrameCount;
    t.window = scrollableAt(g.HoveredWindow);
    return;
  }
  if (!t.tracking) return;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    t.tracking = false;
    return;
  }
  const float dx = io.MousePos.x - t.startX, dy = io.MousePos.y - t.startY;
  const float slop = kSwipeSlopPx * scale;
  // The item the finger pressed edits with its motion (a slider, a drag): not a swipe.
  const bool editing = g.ActiveId != 0 && (g.ActiveIdHasBeenEditedBefore || g.InputTextState.ID == g.ActiveId);
  if (!t.swiping && !t.held && t.window && !editing && std::fabs(dy) > slop && std::fabs(dy) > std::fabs(dx)) {
    t.swiping = true;
    if (g.ActiveId != 0) ImGui::ClearActiveID();  // a swipe that starts on a button does not press it
  }
  if (t.swiping) {
    auto* w = static_cast<ImGuiWindow*>(t.window);
    ImGui::SetScrollY(w, std::fmax(0.0f, std::fmin(w->ScrollMax.y, w->Scroll.y - io.MouseDelta.y)));
    return;
  }
  if (!t.held && !editing && now - t.startTime >= kHoldSeconds && g.FrameCount - t.startFrame >= kHoldMinFrames &&
      std::hypot(dx, dy) <= slop) {
    t.held = true;  // the tooltip shows (hover not blocked), and the release presses nothing
    if (g.ActiveId != 0) ImGui::ClearActiveID();
  }
}

}  // namespace fivebar::ui
