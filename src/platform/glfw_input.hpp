// The pointer, the mouse buttons and the keys of the GLFW window, desktop and web alike,
// through one ui::InputQueue (ui/input_queue.hpp, issue 12): ImGui 1.86 reads its input once
// per frame, so a press and a release between two frames (a quick click, a tap at ~15 fps)
// would be lost, and a press in the frame of the move that brought the pointer over a tab is
// dropped. The queue gives ImGui one frame's share of the transitions at a time.
#pragma once

struct GLFWwindow;

namespace fivebar::platform {

// After ImGui_ImplGlfw_InitForOpenGL(window, true): the window's cursor, button, key and
// cursor-enter callbacks feed the queue instead of ImGui (the backend keeps text, the wheel
// and the window focus).
void installQueuedInput(GLFWwindow* window);
// For input that does not come through GLFW (the web's touches): a pointer position in the
// same pixels as GLFW's cursor, and a button transition.
void queuePointer(double x, double y);
void queueButton(int button, bool down);
// Right after ImGui_ImplGlfw_NewFrame: this frame's transitions into ImGuiIO (they replace
// what the backend polled).
void applyInputQueue();

}  // namespace fivebar::platform
