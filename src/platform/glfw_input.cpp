// The GLFW window's input through the queue (glfw_input.hpp).
#include "platform/glfw_input.hpp"

#include "ui/input_queue.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cfloat>
#include <cstddef>

namespace fivebar::platform {

namespace {

ui::InputQueue g_input;
ui::InputQueue::State g_state;
bool g_pointerSeen = false;  // before the first move the backend's polled position stays

void onCursor(GLFWwindow*, double x, double y) { queuePointer(x, y); }
void onButton(GLFWwindow*, int button, int action, int) { queueButton(button, action == GLFW_PRESS); }
void onKey(GLFWwindow*, int key, int, int action, int) {
  if (action != GLFW_REPEAT) g_input.key(key, action == GLFW_PRESS);  // ImGui repeats held keys itself
}
void onCursorEnter(GLFWwindow* w, int entered) {
  ImGui_ImplGlfw_CursorEnterCallback(w, entered);
  if (!entered && g_pointerSeen) g_input.move(-FLT_MAX, -FLT_MAX);  // gone: nothing stays hovered
}

}  // namespace

void queuePointer(double x, double y) {
  g_input.move(static_cast<float>(x), static_cast<float>(y));
  g_pointerSeen = true;
}

void queueButton(int button, bool down) { g_input.button(button, down); }

void installQueuedInput(GLFWwindow* window) {
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetKeyCallback(window, onKey);
  glfwSetCursorEnterCallback(window, onCursorEnter);
}

void applyInputQueue() {
  ImGuiIO& io = ImGui::GetIO();
  g_input.releaseFrame(g_state);
  if (g_pointerSeen) io.MousePos = ImVec2(g_state.x, g_state.y);
  for (int i = 0; i < ui::InputQueue::kButtons; ++i) io.MouseDown[i] = g_state.buttons[static_cast<std::size_t>(i)];
  const auto down = [](int k) { return g_state.keys[static_cast<std::size_t>(k)]; };
  for (int k = 0; k < ui::InputQueue::kKeys; ++k) io.KeysDown[k] = down(k);
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT) || down(GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER) || down(GLFW_KEY_RIGHT_SUPER);
}

}  // namespace fivebar::platform
