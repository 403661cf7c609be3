// The plane panels' label layout (draw2d's LabelLayout, issue 12: no two texts overlap): free
// labels move off the placed ones, fixed ones stay, optional ones are left out where no place
// is free, and a label with no free place stays and is counted.
#include "ui/draw2d.hpp"

#include <catch2/catch.hpp>
#include <imgui.h>

#include <string>
#include <vector>

using namespace fivebar;
using namespace fivebar::ui;

namespace {

struct ImGuiFrame {
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiFrame() {
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::GetIO().DisplaySize = ImVec2(800, 600);
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&px, &w, &h);
    ImGui::NewFrame();
  }
  ~ImGuiFrame() {
    ImGui::EndFrame();
    ImGui::DestroyContext(ctx);
  }
};

// Keeps the texts drawn and where; ignores the rest.
struct TextSink final : DrawSink {
  struct Text {
    ImVec2 at;
    std::string text;
  };
  std::vector<Text> texts;
  void AddLine(const ImVec2&, const ImVec2&, ImU32, float) override {}
  void AddRect(const ImVec2&, const ImVec2&, ImU32, float, ImDrawFlags, float) override {}
  void AddRectFilled(const ImVec2&, const ImVec2&, ImU32, float) override {}
  void AddTriangleFilled(const ImVec2&, const ImVec2&, const ImVec2&, ImU32) override {}
  void AddCircle(const ImVec2&, float, ImU32, int, float) override {}
  void AddCircleFilled(const ImVec2&, float, ImU32) override {}
  void AddText(const ImVec2& pos, ImU32, const char* text) override { texts.push_back({pos, text}); }
  void PushClipRect(const ImVec2&, const ImVec2&, bool) override {}
  void PopClipRect() override {}
  ImVec2 GetClipRectMin() const override { return ImVec2(0, 0); }
  ImVec2 GetClipRectMax() const override { return ImVec2(800, 600); }
  void strokePolyline(const ImVec2*, int, ImU32, float, LineStyle, float) override {}
};

Rect boxOf(const TextSink::Text& t) {
  const ImVec2 s = ImGui::CalcTextSize(t.text.c_str());
  return Rect{Vec2(t.at.x, t.at.y), Vec2(t.at.x + s.x, t.at.y + s.y)};
}

// An ImGui frame and a canvas `size` px large whose labels go through a LabelLayout.
struct Plane {
  ImGuiFrame frame;
  TextSink sink;
  LabelLayout layout;
  Canvas c;
  explicit Plane(const Vec2& size) : c{&sink, Rect{Vec2(0, 0), size}, nullptr, 1.0f} { c.labels = &layout; }
};

}  // namespace

TEST_CASE("labels: two at one point are drawn apart - the first where it was asked - none counted") {
  Plane plane(Vec2(400, 300));
  auto& [frame, sink, layout, c] = plane;
  drawLabel(c, Vec2(100, 100), 0xFFFFFFFFu, "C1");
  drawLabel(c, Vec2(100, 100), 0xFFFFFFFFu, "C2");
  CHECK(sink.texts.empty());  // queued until placeLabels
  placeLabels(c);
  REQUIRE(sink.texts.size() == 2);
  CHECK(sink.texts[0].at.x == 100.0f);
  CHECK(sink.texts[0].at.y == 100.0f);
  CHECK_FALSE(boxOf(sink.texts[0]).overlaps(boxOf(sink.texts[1])));
  // the nearest free place: one line below (the text's height + 2 px)
  CHECK(sink.texts[1].at.x == 100.0f);
  CHECK(sink.texts[1].at.y == Approx(100.0f + ImGui::GetFontSize() + 2.0f));
  CHECK(layout.overlaps == 0);
  // drawn after placeLabels: placed at once, off the others
  drawLabel(c, Vec2(100, 100), 0xFFFFFFFFu, "C3");
  REQUIRE(sink.texts.size() == 3);
  for (int i = 0; i < 2; ++i) CHECK_FALSE(boxOf(sink.texts[2]).overlaps(boxOf(sink.texts[static_cast<std::size_t>(i)])));
  CHECK(layout.overlaps == 0);
}

TEST_CASE("labels: a fixed block is placed first and stays - a free label asked on it moves") {
  Plane plane(Vec2(400, 300));
  auto& [frame, sink, layout, c] = plane;
  drawLabel(c, Vec2(10, 10), 0xFFFFFFFFu, "A3");                                    // asked first…
  drawLabel(c, Vec2(8, 8), 0xFFFFFFFFu, "workspace at φ = 0.1 rad", LabelPlace::Fixed);  // …drawn over it
  placeLabels(c);
  REQUIRE(sink.texts.size() == 2);
  CHECK(sink.texts[0].text == "workspace at φ = 0.1 rad");
  CHECK(sink.texts[0].at.x == 8.0f);
  CHECK(sink.texts[0].at.y == 8.0f);
  CHECK(sink.texts[1].text == "A3");
  CHECK_FALSE(boxOf(sink.texts[0]).overlaps(boxOf(sink.texts[1])));
  CHECK(layout.overlaps == 0);
}

TEST_CASE("labels: with no free place a label stays and counts - an optional one is left out") {
  Plane plane(Vec2(400, 300));
  auto& [frame, sink, layout, c] = plane;
  // a canvas one label high and wide: no place below, above or beside
  const ImVec2 size = ImGui::CalcTextSize("B1");
  c.rect = Rect{Vec2(0, 0), Vec2(size.x + 1, size.y + 1)};
  drawLabel(c, Vec2(0, 0), 0xFFFFFFFFu, "B1");
  drawLabel(c, Vec2(0, 0), 0xFFFFFFFFu, "B1");
  drawLabel(c, Vec2(0, 0), 0xFFFFFFFFu, "∞", LabelPlace::Optional);
  placeLabels(c);
  REQUIRE(sink.texts.size() == 2);  // the optional one left out
  CHECK(sink.texts[1].at.x == 0.0f);
  CHECK(sink.texts[1].at.y == 0.0f);
  CHECK(layout.overlaps == 1);
  layout.clear();
  CHECK(layout.overlaps == 0);
  CHECK(layout.placed.empty());
}
