// The App without a window: an ImGui context with no renderer runs whole frames, so the
// save → load round trip, lessons and the state JSON are tested natively.
#include "io/permalink.hpp"
#include "ui/app.hpp"

#include <catch2/catch.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
struct ImGuiFixture {
  ImGuiContext* ctx = nullptr;
  ImGuiFixture() {
    ctx = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::GetIO().DisplaySize = ImVec2(1280, 800);
  }
  ~ImGuiFixture() { ImGui::DestroyContext(ctx); }
};

void runFrames(App& app, int n) {
  app.setScale(1.0f);  // before the first frame; a no-op afterwards
  for (int i = 0; i < n; ++i) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    app.frame(1.0 / 60.0);
    ImGui::Render();
  }
}

// What a saved file or a link must restore, from the state JSON.
nlohmann::json essentials(const App& app) {
  const nlohmann::json s = nlohmann::json::parse(app.stateJson());
  return {s["design"], s["mode"], s["tab"], s["configuration"], s["setpoint"], s["force"], s["views"],
          s["degrees"], s["theme"], s["simulation"]["control"]};
}
}  // namespace

TEST_CASE("app: save → load and link → open restore the lab state exactly") {
  ImGuiFixture imgui;
  App a;
  runFrames(a, 3);
  Design d;
  d.l5 = 0.43;
  REQUIRE(a.lab().setDesign(d));
  a.lab().setMode(KinematicsMode::Inverse);
  REQUIRE(a.lab().moveOutput(a.lab().pose().p + Vec2(-0.02, -0.03)));
  REQUIRE(a.lab().setForce(Vec2(1.5, -2.25)));
  ControlParams c;
  c.P = {12.5, 9.0};
  REQUIRE(a.lab().setControl(c));
  a.options().degrees = true;
  a.selectTab(Tab::Jacobian);
  runFrames(a, 2);
  const std::string file = a.currentScenarioJson();

  App b;
  runFrames(b, 2);
  REQUIRE(b.loadScenarioText(file));
  runFrames(b, 2);
  CHECK(essentials(b) == essentials(a));
  CHECK(b.lab().model().control == a.lab().model().control);

  App viaLink;
  runFrames(viaLink, 2);
  REQUIRE(viaLink.openLink(encodePermalink(a.currentScenario())));
  runFrames(viaLink, 2);
  CHECK(essentials(viaLink) == essentials(a));
}

TEST_CASE("app: a hostile link or file changes nothing and says why") {
  ImGuiFixture imgui;
  App app;
  runFrames(app, 2);
  const nlohmann::json before = essentials(app);
  CHECK_FALSE(app.openLink("#v1=!!!not-base64!!!"));
  CHECK(app.lab().lastMessage()->text.find("link not opened") != std::string::npos);
  CHECK_FALSE(app.openFileText("x.json", "{\"design\": {\"l1\": -1}}", ""));
  CHECK(app.lab().lastMessage()->text.find("design.l1") != std::string::npos);
  CHECK_FALSE(app.openFileText("big.json", "", "the file is too large"));
  runFrames(app, 1);
  CHECK(essentials(app) == before);
}

TEST_CASE("app: every lesson loads and shows its live check") {
  ImGuiFixture imgui;
  App app;
  runFrames(app, 2);
  for (const Lesson& l : lessons()) {
    INFO(l.id);
    REQUIRE(app.loadLesson(l.id));
    runFrames(app, 2);
    REQUIRE(app.activeLesson());
    CHECK(app.activeLesson()->id == l.id);
    CHECK_FALSE(app.lessonCheck().text.empty());
    const nlohmann::json s = nlohmann::json::parse(app.stateJson());
    CHECK(s["lesson"]["id"] == l.id);
  }
}
