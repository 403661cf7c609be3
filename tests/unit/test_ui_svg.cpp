// Vector figures (src/ui/svg_sink.*, figure_export.*): the writer's paths, clipping, merging
// and escaping; the print theme; and a capture of the App's panels through the very drawing
// code of the screen, which leaves the screen's draw list unchanged.
#include "ui/app.hpp"
#include "ui/figure_export.hpp"
#include "ui/svg_sink.hpp"

#include <catch2/catch.hpp>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstring>
#include <string>

using namespace fivebar;
using namespace fivebar::ui;

namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size())) ++n;
  return n;
}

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
  app.setScale(1.0f);
  for (int i = 0; i < n; ++i) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    app.frame(1.0 / 60.0);
    ImGui::Render();
  }
}

// The vertices the screen got from the mechanism window in the last frame.
int mechanismVertices() {
  const ImDrawData* dd = ImGui::GetDrawData();
  for (int i = 0; i < dd->CmdListsCount; ++i) {
    const ImDrawList* dl = dd->CmdLists[i];
    if (dl->_OwnerName && std::strncmp(dl->_OwnerName, "Mechanism", 9) == 0) return dl->VtxBuffer.Size;
  }
  return -1;
}

std::string hex(ImU32 c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", (c >> IM_COL32_R_SHIFT) & 0xFF, (c >> IM_COL32_G_SHIFT) & 0xFF,
                (c >> IM_COL32_B_SHIFT) & 0xFF);
  return buf;
}

}  // namespace

TEST_CASE("svg: numbers have at most two decimals and no trailing zeros") {
  CHECK(svgNumber(1.0) == "1");
  CHECK(svgNumber(2.5) == "2.5");
  CHECK(svgNumber(-0.001) == "0");
  CHECK(svgNumber(3.14159) == "3.14");
  CHECK(svgNumber(NAN) == "0");
}

TEST_CASE("svg: touching lines of one colour become one path and a far line is cut at the clip") {
  SvgSink s;
  s.PushClipRect(ImVec2(0, 0), ImVec2(100, 100));
  s.AddLine(ImVec2(10, 10), ImVec2(20, 10), IM_COL32(255, 0, 0, 255), 2.0f);
  s.AddLine(ImVec2(20, 10), ImVec2(20, 30), IM_COL32(255, 0, 0, 255), 2.0f);
  s.AddLine(ImVec2(20, 30), ImVec2(40, 30), IM_COL32(0, 0, 255, 128), 2.0f);  // another colour
  const ImVec2 far[2] = {ImVec2(-1e7f, 50), ImVec2(1e7f, 50)};
  s.strokePolyline(far, 2, IM_COL32(0, 255, 0, 255), 1.0f, LineStyle::Dashed, 1.0f);
  s.AddText(ImVec2(5, 5), IM_COL32(0, 0, 0, 255), "a<b & \"c\"");
  s.PopClipRect();
  const std::string b = s.body();
  CHECK(count(b, "<path") == 3);
  CHECK(b.find("M10 10 L20 10 L20 30\"") != std::string::npos);
  CHECK(b.find("stroke=\"#0000ff\" stroke-opacity=\"0.5\"") != std::string::npos);
  CHECK(b.find("M-8 50 L108 50") != std::string::npos);  // cut to the clip, grown by 8 px
  CHECK(b.find("stroke-dasharray=\"9 6\"") != std::string::npos);
  CHECK(b.find(">a&lt;b &amp; &quot;c&quot;</text>") != std::string::npos);
  CHECK(count(b, "<g clip-path") == 1);
  CHECK(count(b, "</g>") == 1);
  CHECK(count(s.defs(), "<clipPath") == 1);
}

TEST_CASE("svg: samples closer than half a pixel are merged and the last point is kept") {
  SvgSink s;
  for (int i = 0; i < 100; ++i)
    s.AddLine(ImVec2(0.01f * static_cast<float>(i), 5), ImVec2(0.01f * static_cast<float>(i + 1), 5), IM_COL32_WHITE, 1.0f);
  const std::string b = s.body();
  CHECK(count(b, " L") == 2);  // 0.5 px, then the end at 1 px
  CHECK(b.find("L1 5\"") != std::string::npos);
}

TEST_CASE("svg: the print theme maps each dark colour to its light twin and keeps faint alphas") {
  const Palette& dark = palette(ThemeKind::Dark);
  const Palette& light = palette(ThemeKind::Light);
  CHECK(printColour(dark.serial, ThemeKind::Dark) == light.serial);
  CHECK(printColour(dark.canvas, ThemeKind::Dark) == light.canvas);
  CHECK(printColour(dark.text, ThemeKind::Dark) == light.text);
  const ImU32 faint = (dark.parallel & 0x00FFFFFFu) | (70u << 24);
  CHECK(printColour(faint, ThemeKind::Dark) == ((light.parallel & 0x00FFFFFFu) | (70u << 24)));
  CHECK(printColour(dark.serial, ThemeKind::Light) == dark.serial);  // light is already print
}

TEST_CASE("svg: a capture of the App's panels holds loci, robot, ellipses and labels, the screen unchanged") {
  ImGuiFixture imgui;
  App app;
  REQUIRE(app.loadLesson("fig3-parallel-inverse"));
  app.lab().pause();
  app.options().showPlots = true;  // this lesson hides them
  runFrames(app, 4);
  const int before = mechanismVertices();
  REQUIRE(before > 0);
  app.requestSvg(kAllFigurePanels, true);
  runFrames(app, 1);
  CHECK(mechanismVertices() == before);  // the tee draws the screen exactly as without it
  const std::string svg = app.lastSvg();
  REQUIRE(!svg.empty());
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  for (const char* g : {"<g id=\"mechanism\">", "<g id=\"joint\">", "<g id=\"plots\">"}) CHECK(count(svg, g) == 1);
  for (const char* label : {">A1</text>", ">A2</text>", ">B1</text>", ">B2</text>", ">P</text>", ">ROBOT</text>",
                            ">E_ẋ</text>", ">E_f</text>", ">E_q̇</text>", ">E_τ</text>"})
    CHECK(count(svg, label) >= 1);
  const Palette& print = palette(ThemeKind::Light);
  // loci: serial solid, parallel dashed, in the print colours
  CHECK(count(svg, "stroke=\"" + hex(print.serial) + "\"") >= 2);
  CHECK(svg.find("stroke=\"" + hex(print.parallel) + "\" stroke-width=\"2.2\" stroke-dasharray=\"9 6\"") !=
        std::string::npos);
  CHECK(count(svg, "stroke=\"" + hex(print.velocity) + "\"") >= 2);  // E_ẋ and E_q̇ (and the legend)
  CHECK(count(svg, "stroke=\"" + hex(print.link) + "\"") >= 1);      // the robot's bars
  CHECK(count(svg, "fill=\"" + hex(print.joint) + "\"") >= 5);       // its joints
  CHECK(svg.find(hex(palette(ThemeKind::Dark).canvas)) == std::string::npos);  // no dark canvas left

  // one panel only, in the screen's colours
  app.requestSvg(figureBit(FigurePanel::Joint), false);
  runFrames(app, 1);
  const std::string joint = app.lastSvg();
  CHECK(count(joint, "<g id=\"joint\">") == 1);
  CHECK(count(joint, "<g id=\"mechanism\">") == 0);
  CHECK(joint.find(hex(palette(ThemeKind::Dark).canvas)) != std::string::npos);
  // and no capture when none is asked for
  runFrames(app, 1);
  CHECK(app.lastSvg() == joint);
}
