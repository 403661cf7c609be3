// Browser specifics: canvas sized from its CSS box × devicePixelRatio (never through
// glfwSetWindowSize, which goes fullscreen when the size equals the screen's), and the
// functions the page and the browser tests call.
#pragma once

namespace fivebar::platform {

float devicePixelRatio();
// Resizes the canvas backing store to CSS size × DPR when it changed; returns it.
void syncCanvasSize(int& width, int& height);
void installWebHandlers();

}  // namespace fivebar::platform
