// Touch without a window (issue 12, part 2): on a phone-sized display a one-finger swipe up that
// starts on a button scrolls the control panel's tab and presses nothing; a tap-and-hold shows
// the tooltip of the item under the finger and presses nothing; the header's menu opens with a
// tap and closes after an action in it.
#include "ui/app.hpp"

#include <catch2/catch.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
constexpr float kScale = 3.0f;           // a phone at DPR 3: 390x844 CSS px
constexpr float kSwipePx = 150.0f * kScale;
constexpr int kSwipeSteps = 10;
constexpr double kDt = 1.0 / 30.0;       // s per frame
constexpr float kMinScrollPx = 60.0f * kScale;

struct TouchFixture {
  ImGuiContext* ctx = ImGui::CreateContext();
  App app;
  TouchFixture() {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(390 * kScale, 844 * kScale);
    app.setScale(kScale);
    app.setTouchScreen(true);
    frames(3);
  }
  ~TouchFixture() { ImGui::DestroyContext(ctx); }
  void frames(int n) {
    for (int i = 0; i < n; ++i) {
      ImGui::GetIO().DeltaTime = static_cast<float>(kDt);
      ImGui::NewFrame();
      app.frame(kDt);
      ImGui::Render();
    }
  }
  void finger(float x, float y, bool down) {
    ImGui::GetIO().MousePos = ImVec2(x, y);
    ImGui::GetIO().MouseDown[0] = down;
  }
  nlohmann::json state() const { return nlohmann::json::parse(app.stateJson()); }
  nlohmann::json rect(const char* name) const { return state()["widgets"][name]; }
};
}  // namespace

TEST_CASE("touch: a swipe up from a button scrolls the tab and does not press the button") {
  TouchFixture t;
  const nlohmann::json button = t.rect("mode.inverse"), field = t.rect("field.theta1");
  REQUIRE(button.is_array());
  REQUIRE(field.is_array());
  const float x = 0.5f * (button[0].get<float>() + button[2].get<float>());
  const float y = 0.5f * (button[1].get<float>() + button[3].get<float>());
  t.finger(x, y, false);
  t.frames(1);
  t.finger(x, y, true);
  t.frames(2);
  for (int i = 1; i <= kSwipeSteps; ++i) {
    t.finger(x, y - kSwipePx * static_cast<float>(i) / kSwipeSteps, true);
    t.frames(1);
  }
  t.finger(x, y - kSwipePx, false);
  t.frames(2);
  const nlohmann::json s = t.state();
  CHECK(s["mode"] == "forward");
  CHECK(field[1].get<float>() - s["widgets"]["field.theta1"][1].get<float>() >= kMinScrollPx);
}

TEST_CASE("touch: a tap-and-hold shows the tooltip and presses nothing") {
  TouchFixture t;
  const nlohmann::json button = t.rect("menu.open");  // the header's menu (panel_menu.cpp)
  REQUIRE(button.is_array());
  const float x = 0.5f * (button[0].get<float>() + button[2].get<float>());
  const float y = 0.5f * (button[1].get<float>() + button[3].get<float>());
  t.finger(x, y, false);
  t.frames(1);
  t.finger(x, y, true);
  t.frames(static_cast<int>(kHoldSeconds / kDt) + 3);
  CHECK(t.state()["ui"]["tooltip"] == true);
  t.finger(x, y, false);
  t.frames(2);
  CHECK(t.state()["ui"]["menu_open"] == false);
}

TEST_CASE("touch: a tap opens the header's menu, a tap on ? in it opens the keys and closes the menu") {
  TouchFixture t;
  auto tap = [&t](const char* name) {
    const nlohmann::json r = t.rect(name);
    REQUIRE(r.is_array());
    const float x = 0.5f * (r[0].get<float>() + r[2].get<float>());
    const float y = 0.5f * (r[1].get<float>() + r[3].get<float>());
    t.finger(x, y, false);
    t.frames(1);
    t.finger(x, y, true);
    t.frames(2);
    t.finger(x, y, false);
    t.frames(3);
  };
  CHECK(t.state()["ui"]["header_folded"] == true);
  CHECK_FALSE(t.state()["widgets"].contains("options.keys"));
  tap("menu.open");
  CHECK(t.state()["ui"]["menu_open"] == true);
  tap("options.keys");
  const nlohmann::json s = t.state();
  CHECK(s["ui"]["keys_help"] == true);
  CHECK(s["ui"]["menu_open"] == false);
}
