// Keyboard access without a window (issue 12, part 4): Tab reaches every control of the
// control panel (not only fields), Enter and Space press the focused control, Space runs /
// pauses only without a focus ring, ? opens the list of keys and Esc closes it.
#include "ui/app.hpp"

#include <catch2/catch.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr int kMaxTabs = 60;  // presses allowed to reach a control from the top of the panel
enum KeyIndex { kTab = 1, kLeft, kRight, kUp, kDown, kEnter, kEscape, kSpace };

struct KeyboardFixture {
  ImGuiContext* ctx = ImGui::CreateContext();
  App app;
  KeyboardFixture() {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.KeyMap[ImGuiKey_Tab] = kTab;
    io.KeyMap[ImGuiKey_LeftArrow] = kLeft;
    io.KeyMap[ImGuiKey_RightArrow] = kRight;
    io.KeyMap[ImGuiKey_UpArrow] = kUp;
    io.KeyMap[ImGuiKey_DownArrow] = kDown;
    io.KeyMap[ImGuiKey_Enter] = kEnter;
    io.KeyMap[ImGuiKey_Escape] = kEscape;
    io.KeyMap[ImGuiKey_Space] = kSpace;
    app.setScale(1.0f);
    frames(3);
  }
  ~KeyboardFixture() { ImGui::DestroyContext(ctx); }
  void frames(int n, char typed = 0) {
    for (int i = 0; i < n; ++i) {
      ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
      if (typed && i == 0) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(typed));
      ImGui::NewFrame();
      app.frame(1.0 / 60.0);
      ImGui::Render();
    }
  }
  void press(int k, char typed = 0) {
    ImGui::GetIO().KeysDown[k] = true;
    frames(2, typed);
    ImGui::GetIO().KeysDown[k] = false;
    frames(2);
  }
  nlohmann::json state() const { return nlohmann::json::parse(app.stateJson()); }
  std::string focus() const { return state()["ui"]["nav_focus"]; }
  std::vector<std::string> tabTo(const std::string& name) {
    std::vector<std::string> seen;
    for (int i = 0; i < kMaxTabs; ++i) {
      press(kTab);
      seen.push_back(focus());
      if (seen.back() == name) return seen;
    }
    FAIL("Tab never reached " << name);
    return seen;
  }
};
}  // namespace

TEST_CASE("keyboard: Tab walks the control panel's checkboxes, buttons and tabs") {
  KeyboardFixture k;
  const std::vector<std::string> seen = k.tabTo("tab.Kinematics");
  const std::set<std::string> distinct(seen.begin(), seen.end());
  CHECK(distinct.size() == seen.size());
  CHECK(distinct.count("options.map") == 1);
  CHECK(distinct.count("options.help") == 1);
  CHECK(distinct.count("options.keys") == 1);
  k.press(kRight);
  CHECK(k.focus() == "tab.Design");
  k.press(kEnter);
  CHECK(k.state()["tab"] == "Design");
  k.press(kLeft);
  k.press(kSpace, ' ');
  CHECK(k.state()["tab"] == "Kinematics");
}

TEST_CASE("keyboard: Space presses the focused button, else it runs and pauses") {
  KeyboardFixture k;
  const bool running = k.state()["simulation"]["running"];
  k.tabTo("mode.inverse");
  k.press(kSpace, ' ');
  CHECK(k.state()["mode"] == "inverse");
  CHECK(k.state()["simulation"]["running"] == running);
  k.press(kEscape);
  CHECK(k.focus().empty());
  k.press(kSpace, ' ');
  CHECK(k.state()["simulation"]["running"] != running);
}

TEST_CASE("keyboard: ? lists the keys without a clipped text, Esc closes the list") {
  KeyboardFixture k;
  k.frames(1, '?');
  k.frames(2);
  nlohmann::json s = k.state();
  CHECK(s["ui"]["keys_help"] == true);
  CHECK(s["widgets"].contains("keys.window"));
  CHECK(s["ui"]["clipped_texts"] == 0);
  k.press(kEscape);
  CHECK(k.state()["ui"]["keys_help"] == false);
}
