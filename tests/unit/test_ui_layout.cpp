// Issue 12, parts 1 and 7: the state JSON's "lang", "ui" and widget rectangles, the language as
// a lab setting in saved files, and the layout's own counts — texts cut off by their box,
// legends over a marker — in every tab of both robots, at every test viewport, in both languages.
#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <imgui.h>
#include <nlohmann/json.hpp>

using namespace fivebar;
using namespace fivebar::ui;

namespace {
struct Viewport {
  float width, height;  // device px
  float scale;          // devicePixelRatio
  bool touch = false;   // a touch screen (finger-sized control panel)
};
// The test screens: phone (390×844 CSS, DPR 3), tablet (820×1180, DPR 2), laptop, desktop.
// The browser suite's four (390×844 DPR 3, 820×1180 DPR 2, 1280×800, 1920×1080) and issue 12's
// extremes: 360×640 at DPR 3, 2560×1440, and a laptop at DPR 2.
constexpr Viewport kViewports[] = {{1170, 2532, 3.0f, true}, {1640, 2360, 2.0f, true}, {1280, 800, 1.0f}, {1920, 1080, 1.0f},
                                   {1080, 1920, 3.0f, true}, {2560, 1440, 1.0f}, {2560, 1600, 2.0f}};

struct ImGuiFixture {
  ImGuiContext* ctx = nullptr;
  explicit ImGuiFixture(const Viewport& v = {1280, 800, 1.0f}) {
    ctx = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::GetIO().DisplaySize = ImVec2(v.width, v.height);
  }
  ~ImGuiFixture() {
    ImGui::DestroyContext(ctx);
    setLanguage("en");
  }
};

void runFrames(App& app, int n, float scale = 1.0f) {
  app.setScale(scale);
  for (int i = 0; i < n; ++i) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    app.frame(1.0 / 60.0);
    ImGui::Render();
  }
}

nlohmann::json state(const App& app) { return nlohmann::json::parse(app.stateJson()); }
}  // namespace

TEST_CASE("layout: the state JSON has lang, ui and the legend and field rectangles") {
  ImGuiFixture imgui;
  App app;
  runFrames(app, 3);
  nlohmann::json s = state(app);
  CHECK(s["lang"] == "en");
  REQUIRE(s["ui"].is_object());
  CHECK(s["ui"]["clipped_texts"].is_number_integer());
  CHECK(s["ui"]["covered_markers"].is_number_integer());
  CHECK(s["ui"]["nav_focus"].is_string());
  CHECK(s["ui"]["text_input"] == false);
  // A five-bar lab's 3-RRR part is set, not left as memory (it was 6.9e-310 garbage once).
  for (const auto& row : s["rrr"]["sigma_scan"])
    for (const auto& v : row["sigma"]) CHECK((v.get<double>() == 0.0 || std::abs(v.get<double>()) > 1e-12));
  for (const char* w : {"legend.mechanism", "legend.joint", "field.theta1", "field.theta2", "field.x", "field.y"}) {
    INFO(w);
    REQUIRE(s["widgets"].contains(w));
    CHECK(s["widgets"][w][2].get<double>() > s["widgets"][w][0].get<double>());
  }
  app.selectTab(Tab::Control);
  runFrames(app, 2);
  s = state(app);
  for (const char* w : {"field.fx", "field.fy"}) {
    INFO(w);
    CHECK(s["widgets"].contains(w));
  }
  CHECK(s["tab"] == "Control");  // the stable id, whatever the language
}

TEST_CASE("layout: a window title too long for its bar shows its name and the whole title as a tooltip") {
  ImGuiFixture imgui(kViewports[0]);  // 390×844 at DPR 3: the joint plane is 0.46 of 390 CSS px wide
  REQUIRE(setLanguage("es"));
  App app;
  runFrames(app, 3, kViewports[0].scale);
  nlohmann::json s = state(app);
  const auto shortTitles = s["ui"]["short_titles"].get<std::vector<std::string>>();
  CHECK(std::find(shortTitles.begin(), shortTitles.end(), "joint") != shortTitles.end());
  CHECK(s["ui"]["clipped_texts"] == 0);
  REQUIRE(setLanguage("en"));
  ImGuiFixture wide(kViewports[3]);  // 1920×1080: every title whole
  App desk;
  runFrames(desk, 3, kViewports[3].scale);
  s = state(desk);
  CHECK(s["ui"]["short_titles"].empty());
}

TEST_CASE("layout: lab.lang es in a file shows Spanish — a saved file keeps it — xx is refused") {
  ImGuiFixture imgui;
  App app;
  runFrames(app, 2);
  const std::string file = app.currentScenarioJson();
  nlohmann::json j = nlohmann::json::parse(file);
  CHECK(j["lab"]["lang"] == "en");
  j["lab"]["lang"] = "es";
  REQUIRE(app.loadScenarioText(j.dump()));
  runFrames(app, 2);
  CHECK(state(app)["lang"] == "es");
  CHECK(language() == "es");
  CHECK(nlohmann::json::parse(app.currentScenarioJson())["lab"]["lang"] == "es");
  j["lab"]["lang"] = "xx";
  REQUIRE(app.loadScenarioText(j.dump()));
  CHECK(language() == "es");  // unchanged
  CHECK(app.lab().lastMessage()->text == "scenario: lab.lang ignored (no language 'xx')");
}

TEST_CASE("layout: no text cut off, no legend over a marker, no label over a label — every tab — every viewport — both languages") {
  for (const Viewport& v : kViewports)
    for (const char* lang : {"en", "es"}) {
      ImGuiFixture imgui(v);
      REQUIRE(setLanguage(lang));
      App app;
      app.setTouchScreen(v.touch);
      runFrames(app, 2, v.scale);
      for (int t = 0; t < kTabCount; ++t) {
        app.selectTab(static_cast<Tab>(t));
        runFrames(app, 3, v.scale);
        const nlohmann::json s = state(app);
        INFO(v.width << "×" << v.height << " DPR " << v.scale << (v.touch ? " touch" : "") << ", " << lang << ", tab " << s["tab"] << ", cut in " << s["ui"]["clipped_in"] << ", labels over labels in " << s["ui"]["overlapping_in"]);
        CHECK(s["ui"]["clipped_texts"] == 0);
        CHECK(s["ui"]["covered_markers"] == 0);
        CHECK(s["ui"]["overlapping_labels"] == 0);
      }
      // The paper's figures as lessons (their tabs and poses), too; then the 3-RRR's (issue 16:
      // each switches the robot; its plots show, 2 × 4 boxes).
      for (const Lesson* lp : allLessons()) {
        const Lesson& l = *lp;
        REQUIRE(app.loadLesson(l.id));
        runFrames(app, 3, v.scale);
        const nlohmann::json s = state(app);
        INFO(v.width << "×" << v.height << " DPR " << v.scale << ", " << lang << ", lesson " << l.id << ", cut in " << s["ui"]["clipped_in"]
                     << ", covered in " << s["ui"]["covered_in"] << ", labels over labels in " << s["ui"]["overlapping_in"]);
        CHECK(s["ui"]["clipped_texts"] == 0);
        CHECK(s["ui"]["covered_markers"] == 0);
        CHECK(s["ui"]["overlapping_labels"] == 0);
      }
      // The 3-RRR's tabs and planes, in both kinematics modes (the inverse one lists 8 solutions).
      REQUIRE(app.lab().setRobot(Robot::Rrr));
      for (const KinematicsMode m : {KinematicsMode::Forward, KinematicsMode::Inverse}) {
        app.lab().setMode(m);
        for (int t = 0; t < kTabCount; ++t) {
          app.selectTab(static_cast<Tab>(t));
          runFrames(app, 3, v.scale);
          const nlohmann::json s = state(app);
          INFO(v.width << "×" << v.height << " DPR " << v.scale << ", " << lang << ", 3-RRR, "
                       << (m == KinematicsMode::Forward ? "forward" : "inverse") << ", tab " << s["tab"] << ", cut in "
                       << s["ui"]["clipped_in"] << ", labels over labels in " << s["ui"]["overlapping_in"]);
          CHECK(s["robot"] == "3-RRR");
          CHECK(s["ui"]["clipped_texts"] == 0);
          CHECK(s["ui"]["covered_markers"] == 0);
          CHECK(s["ui"]["overlapping_labels"] == 0);
        CHECK(s["ui"]["overlapping_labels"] == 0);
        }
      }
    }
}

TEST_CASE("layout: a 3-RRR lesson's check is said when it turns true - a new lesson's at once too - in Spanish") {
  for (const char* lang : {"en", "es"}) {
    ImGuiFixture imgui;
    REQUIRE(setLanguage(lang));
    App app;
    runFrames(app, 2);
    REQUIRE(app.loadLesson("rrr-a-serial-force"));
    runFrames(app, 2);
    nlohmann::json s = state(app);
    CHECK(s["robot"] == "3-RRR");
    CHECK(s["lesson"]["holds"] == false);
    REQUIRE(app.lab().runUntil(app.lab().rrrSetup().duration));
    runFrames(app, 2);
    s = state(app);
    INFO(lang << ": " << s["ui"]["announced"] << " / " << s["lesson"]["check"]);
    REQUIRE(s["lesson"]["holds"] == true);
    const std::string said = s["ui"]["announced"];
    CHECK(said == trText(s["lesson"]["check"].get<std::string>()));
    CHECK(said.find(std::string(lang) == "es" ? "|τ| = " : "τ → 0: ") != std::string::npos);
    // the units lesson holds at once, after a held check: said all the same
    REQUIRE(app.loadLesson("rrr-d-units"));
    runFrames(app, 2);
    s = state(app);
    REQUIRE(s["lesson"]["holds"] == true);
    const std::string units = s["ui"]["announced"];
    CHECK(units.find(std::string(lang) == "es" ? "según L" : "depending on L") != std::string::npos);
  }
}

TEST_CASE("layout: on a touch screen the tabs' and the header's fields and buttons are 40 CSS px high - 21 with a mouse") {
  constexpr double kHalfPixel = 0.5;         // item rectangles are rounded to whole device px
  constexpr double kMouseItemMaxCss = 30.0;  // a one-line item with a mouse: 21 CSS px, well under 40
  for (const Viewport& v : {kViewports[0], kViewports[1], kViewports[4]}) {
    for (const bool touch : {true, false}) {
      ImGuiFixture imgui(v);
      App app;
      app.setTouchScreen(touch);
      runFrames(app, 2, v.scale);
      int seen = 0;
      for (int t = 0; t < kTabCount; ++t) {
        app.selectTab(static_cast<Tab>(t));
        runFrames(app, 3, v.scale);
        const nlohmann::json s = state(app);
        for (const auto& [name, r] : s["widgets"].items()) {
          // the tabs' fields and buttons, and the header's (on touch: undo, redo, the menu)
          const bool control = (name.rfind("field.", 0) == 0 && name != "field.path") || name.rfind("tab.", 0) == 0 ||
                               name.rfind("setpoint.", 0) == 0 || name.rfind("force.", 0) == 0 ||
                               name.rfind("lesson.", 0) == 0 || name.rfind("run.", 0) == 0 ||
                               name.rfind("edit.", 0) == 0 || name == "menu.open";
          const double cssH = (r[3].get<double>() - r[1].get<double>()) / v.scale;
          if (!control || cssH == 0.0) continue;  // 0: not shown this frame (scrolled away)
          INFO(v.width << "×" << v.height << (touch ? " touch" : " mouse") << ", tab " << s["tab"] << ", " << name << ": " << cssH << " CSS px");
          if (touch) {
            CHECK(cssH >= kTouchTargetCss - kHalfPixel);
            CHECK((r[2].get<double>() - r[0].get<double>()) / v.scale >= kTouchTargetCss - kHalfPixel);
          }
          else if (name.rfind("lesson.", 0) != 0) CHECK(cssH < kMouseItemMaxCss);  // (a title may wrap)
          ++seen;
        }
      }
      CHECK(seen > 20);
    }
  }
}

TEST_CASE("layout: on a touch screen the rows above the tabs fold into a menu of 40 CSS px targets that fits") {
  constexpr double kHalfPixel = 0.5;
  const char* const kInMenu[] = {"options.map", "options.help", "options.keys", "options.language", "robot.fivebar",
                                 "robot.rrr", "file.csv", "file.png", "file.svg", "file.save", "file.load", "file.link",
                                 "field.path", "record.toggle"};
  for (const Viewport& v : {kViewports[0], kViewports[1], kViewports[4]}) {
    for (const char* lang : {"en", "es"}) {
      ImGuiFixture imgui(v);
      setLanguage(lang);
      App app;
      app.setTouchScreen(true);
      runFrames(app, 3, v.scale);
      nlohmann::json s = state(app);
      INFO(v.width << "×" << v.height << " " << lang);
      CHECK(s["ui"]["header_folded"] == true);
      CHECK(s["ui"]["menu_open"] == false);
      for (const char* w : kInMenu) CHECK_FALSE(s["widgets"].contains(w));  // folded away
      REQUIRE(s["widgets"].contains("menu.open"));
      const double tabsTop = s["widgets"]["tab.Kinematics"][1].get<double>();
      const double menuBottom = s["widgets"]["menu.open"][3].get<double>();
      CHECK(tabsTop - menuBottom < 2.0 * kTouchTargetCss * v.scale);  // one row between them

      app.openHeaderMenu();
      runFrames(app, 3, v.scale);
      s = state(app);
      CHECK(s["ui"]["menu_open"] == true);
      CHECK(s["ui"]["clipped_texts"] == 0);
      for (const char* w : kInMenu) {
        INFO(w);
        REQUIRE(s["widgets"].contains(w));
        const auto& r = s["widgets"][w];
        CHECK((r[3].get<double>() - r[1].get<double>()) / v.scale >= kTouchTargetCss - kHalfPixel);
        CHECK((r[2].get<double>() - r[0].get<double>()) / v.scale >= kTouchTargetCss - kHalfPixel);  // "?" too
        CHECK(r[0].get<double>() >= 0.0);  // on screen
        CHECK(r[2].get<double>() <= v.width);
        CHECK(r[1].get<double>() >= 0.0);
        CHECK(r[3].get<double>() <= v.height);
      }
    }
  }
}
