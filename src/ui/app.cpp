#include "ui/app.hpp"

#include "fivebar/jacobian.hpp"
#include "ui/fonts.hpp"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

namespace fivebar::ui {

namespace {

const char* kTabNames[] = {"Kinematics", "Design", "Dynamics", "Control", "Jacobian"};

ImVec2 im(const Vec2& v) { return ImVec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }

Pose initialPose(const Design& d, const Vec2& q) {
  const ForwardSolutions fk = solveForward(d, q);
  return fk.count > 0 ? fk.pose[0] : Pose{};
}

// Reserves the rest of the window as a canvas and returns its screen rectangle.
Rect canvasRect(const char* id) {
  ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImVec2 sz = ImGui::GetContentRegionAvail();
  if (sz.x < 10) sz.x = 10;
  if (sz.y < 10) sz.y = 10;
  ImGui::InvisibleButton(id, sz, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  return Rect{Vec2(p0.x, p0.y), Vec2(p0.x + sz.x, p0.y + sz.y)};
}

}  // namespace

const char* tabName(Tab t) { return kTabNames[static_cast<int>(t)]; }

App::App() {
  lab_.pose = initialPose(lab_.design, Vec2(1.2, 2.0));
  lab_.branch = branchOf(lab_.design, lab_.pose);
}

bool App::setScale(float s) {
  if (!(s > 0.25f) || !(s < 8.0f) || s == scale_) return false;
  scale_ = s;
  loadFonts(s);
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.ScaleAllSizes(s);
  ImGui::GetStyle() = style;
  return true;
}

void App::frame(double elapsedSeconds) {
  const auto t0 = std::chrono::steady_clock::now();
  if (scale_ == 0.0f) setScale(1.0f);
  if (elapsedSeconds > 0.0 && std::isfinite(elapsedSeconds)) {
    const double fps = 1.0 / elapsedSeconds;
    stats_.fps = stats_.frames == 0 ? fps : 0.9 * stats_.fps + 0.1 * fps;
  }
  layoutAndDraw();
  ++stats_.frames;
  stats_.lastFrameCpuMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::layoutAndDraw() {
  const ImVec2 ds = ImGui::GetIO().DisplaySize;
  const float statusH = ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.y;
  const float h = ds.y - statusH;
  const float wMech = ds.x * 0.38f, wJoint = ds.x * 0.32f, wCtrl = ds.x - wMech - wJoint;
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  auto place = [&](float x, float w, float y, float hh) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, hh), ImGuiCond_Always);
  };
  place(0, wMech, 0, h);
  if (ImGui::Begin("Mechanism  (x, y)", nullptr, fixed)) drawMechanismPanel();
  ImGui::End();
  place(wMech, wJoint, 0, h);
  if (ImGui::Begin("Joint space  (θ1, θ2)", nullptr, fixed)) drawJointPanel();
  ImGui::End();
  place(wMech + wJoint, wCtrl, 0, h);
  if (ImGui::Begin("Control panel", nullptr, fixed)) drawControlPanel();
  ImGui::End();
  place(0, ds.x, h, statusH);
  if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) drawStatusLine();
  ImGui::End();
}

void App::drawMechanismPanel() {
  const Rect r = canvasRect("##mechanism");
  if (!viewsFitted_) {
    lab_.mechanismView.fit(Box{Vec2(-0.3, -0.45), Vec2(0.78, 0.45)}, r);
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(im(r.min), im(r.max), true);
  const View2D& v = lab_.mechanismView;
  // Metric grid every 0.1 m, axes through A1.
  const Box vis = v.visible(r);
  const ImU32 grid = IM_COL32(255, 255, 255, 24), axis = IM_COL32(255, 255, 255, 90);
  for (double gx = std::floor(vis.min.x() * 10) / 10; gx <= vis.max.x(); gx += 0.1)
    dl->AddLine(im(v.toScreen(Vec2(gx, vis.min.y()), r)), im(v.toScreen(Vec2(gx, vis.max.y()), r)), grid);
  for (double gy = std::floor(vis.min.y() * 10) / 10; gy <= vis.max.y(); gy += 0.1)
    dl->AddLine(im(v.toScreen(Vec2(vis.min.x(), gy), r)), im(v.toScreen(Vec2(vis.max.x(), gy), r)), grid);
  dl->AddLine(im(v.toScreen(Vec2(vis.min.x(), 0), r)), im(v.toScreen(Vec2(vis.max.x(), 0), r)), axis);
  dl->AddLine(im(v.toScreen(Vec2(0, vis.min.y()), r)), im(v.toScreen(Vec2(0, vis.max.y()), r)), axis);

  const Pose& s = lab_.pose;
  const Vec2 a1(0, 0), a2(lab_.design.l5, 0);
  const float th = 4.0f * scale_;
  const ImU32 link = IM_COL32(225, 225, 230, 255);
  dl->AddLine(im(v.toScreen(a1, r)), im(v.toScreen(a2, r)), IM_COL32(140, 140, 150, 255), th);
  dl->AddLine(im(v.toScreen(a1, r)), im(v.toScreen(s.b1, r)), link, th);
  dl->AddLine(im(v.toScreen(s.b1, r)), im(v.toScreen(s.p, r)), link, th);
  dl->AddLine(im(v.toScreen(a2, r)), im(v.toScreen(s.b2, r)), link, th);
  dl->AddLine(im(v.toScreen(s.b2, r)), im(v.toScreen(s.p, r)), link, th);
  const struct { const char* name; Vec2 at; } joints[] = {
      {"A1", a1}, {"A2", a2}, {"B1", s.b1}, {"B2", s.b2}, {"P", s.p}};
  for (const auto& j : joints) {
    const ImVec2 c = im(v.toScreen(j.at, r));
    dl->AddCircleFilled(c, 5.0f * scale_, IM_COL32(250, 200, 60, 255));
    dl->AddText(ImVec2(c.x + 7 * scale_, c.y - 18 * scale_), IM_COL32(255, 255, 255, 230), j.name);
  }
  dl->PopClipRect();
}

void App::drawJointPanel() {
  const Rect r = canvasRect("##joint");
  if (!viewsFitted_) {
    lab_.jointView.fit(Box{Vec2(0, 0), Vec2(kTwoPi, kTwoPi)}, r);
    viewsFitted_ = true;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(im(r.min), im(r.max), true);
  const View2D& v = lab_.jointView;
  dl->AddRect(im(v.toScreen(Vec2(0, kTwoPi), r)), im(v.toScreen(Vec2(kTwoPi, 0), r)),
              IM_COL32(255, 255, 255, 90));
  const ImVec2 robot = im(v.toScreen(lab_.pose.q, r));
  dl->AddCircle(robot, 7.0f * scale_, IM_COL32(250, 200, 60, 255), 0, 2.0f * scale_);
  dl->AddText(ImVec2(robot.x + 9 * scale_, robot.y - 18 * scale_), IM_COL32(255, 255, 255, 230), "ROBOT");
  dl->PopClipRect();
}

void App::drawControlPanel() {
  if (!ImGui::BeginTabBar("tabs")) return;
  for (int i = 0; i < 5; ++i) {
    if (ImGui::BeginTabItem(kTabNames[i])) {
      lab_.tab = static_cast<Tab>(i);
      ImGui::Text("θ1 = %.4f rad   θ2 = %.4f rad", lab_.pose.q.x(), lab_.pose.q.y());
      ImGui::Text("x = %.4f m   y = %.4f m", lab_.pose.p.x(), lab_.pose.p.y());
      ImGui::EndTabItem();
    }
  }
  ImGui::EndTabBar();
}

void App::drawStatusLine() {
  const VelocityMatrices m = computeVelocityMatrices(lab_.design, lab_.pose);
  ImGui::Text("det A = %+.3e   det B = %+.3e   t = %.3f s   %.0f FPS", m.detA, m.detB,
              lab_.simTime, stats_.fps);
}

std::string App::stateJson() const {
  using nlohmann::json;
  const Design& d = lab_.design;
  const Pose& s = lab_.pose;
  auto sign = [](Sign g) { return std::string(1, signChar(g)); };
  json j;
  j["design"] = {{"l1", d.l1}, {"l2", d.l2}, {"l3", d.l3}, {"l4", d.l4}, {"l5", d.l5}};
  j["mode"] = lab_.mode == KinematicsMode::Forward ? "forward" : "inverse";
  j["configuration"] = {{"theta", {s.q.x(), s.q.y()}},   {"P", {s.p.x(), s.p.y()}},
                        {"B1", {s.b1.x(), s.b1.y()}},    {"B2", {s.b2.x(), s.b2.y()}},
                        {"assembly", sign(lab_.branch.assembly)},
                        {"working", {sign(lab_.branch.working1), sign(lab_.branch.working2)}}};
  j["setpoint"] = {lab_.setpoint.x(), lab_.setpoint.y()};
  j["force"] = {lab_.force.x(), lab_.force.y()};
  j["time"] = lab_.simTime;
  j["tab"] = tabName(lab_.tab);
  j["frames"] = stats_.frames;
  const ImVec2 ds = ImGui::GetCurrentContext() ? ImGui::GetIO().DisplaySize : ImVec2(0, 0);
  j["display"] = {ds.x, ds.y};
  j["ui_scale"] = scale_;
  return j.dump();
}

}  // namespace fivebar::ui
