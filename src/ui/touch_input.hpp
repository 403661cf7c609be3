// Touch as a first-class input (issue 12, part 2), on top of the one-finger-as-left-button
// the platform gives ImGui:
// - a one-finger vertical swipe scrolls the window under the finger (the control panel, its
//   tab, a list) once it moves kSwipeSlopPx; the item it started on is let go, so a swipe
//   that starts on a button does not press it. A drag that starts on a slider or a drag field
//   edits it at once (ImGui marks it edited) and is left alone, as is a drag in a view panel
//   (they do not scroll) and a horizontal drag;
// - a tap-and-hold of kHoldSeconds (and kHoldMinFrames) without moving lets the item go too:
//   it is not pressed on release, and its tooltip shows while the finger stays (ImGui shows
//   tooltips of hovered items that are not blocked by an active one).
// Call updateTouch() once per frame after ImGui::NewFrame(), before the windows.
#pragma once

namespace fivebar::ui {

constexpr float kSwipeSlopPx = 10.0f;  // CSS px a finger may wander before a press becomes a swipe
constexpr double kHoldSeconds = 0.5;   // a tap held this long without moving shows the tooltip
// ... and over at least this many frames: a press seen in fewer frames is a tap, however long a
// slow page (or a test harness at a few fps) took to draw them.
constexpr int kHoldMinFrames = 10;

struct TouchPress {
  bool tracking = false;   // the finger is down since a press we saw
  bool swiping = false;
  bool held = false;       // tap-and-hold reached
  float startX = 0.0f, startY = 0.0f;
  double startTime = 0.0;
  int startFrame = 0;
  void* window = nullptr;  // ImGuiWindow scrolled by the swipe (nullptr: none scrollable)
};

// `scale`: canvas px per CSS px; `now`: seconds (any steady clock).
void updateTouch(TouchPress& t, float scale, double now);

}  // namespace fivebar::ui
