// Browser specifics: canvas sized from its CSS box × devicePixelRatio (never through
// glfwSetWindowSize, which goes fullscreen when the size equals the screen's), and the
// functions the page and the browser tests call.
#pragma once

#include "ui/platform_services.hpp"

namespace fivebar::platform {

float devicePixelRatio();
// Resizes the canvas backing store to CSS size × DPR when it changed; returns it.
void syncCanvasSize(int& width, int& height);
void installWebHandlers();
// Touch: one finger acts as the left mouse button, two fingers pan and pinch-zoom the
// panel under them. Emscripten 3.1.6's GLFW mishandles touch (no position), so we
// detach its touch listeners and feed ImGui ourselves. The fingers go through the same input
// queue as the mouse and the keys (glfw_input.hpp).
// The on-screen keyboard (web/textproxy.js): before ImGui::NewFrame, the DOM text proxy's
// keys and text go to ImGui (the canvas' own key events are dropped while it has the focus, so
// nothing is typed twice); after App::frame, the proxy opens for a field that became active and
// closes when the edit ended.
void applyTextProxy();
void syncTextProxy();
// ?fuzz in the page's URL: the seed of the UI fuzzer (?fuzz=SEED, 1 when no value), or 0 = off.
unsigned fuzzSeedFromUrl();

// Files, links and pictures through web/fileio.js; opens the page's fragment at start.
ui::PlatformServices& webServices();
void openInitialFragment();
// After a frame is drawn: saves it as PNG if the UI asked for that.
void afterFrameDrawn();

}  // namespace fivebar::platform
