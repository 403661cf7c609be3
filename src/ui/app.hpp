// The lab's UI: one App drives every target (web, desktop, headless).
// Per frame the platform calls, between ImGui::NewFrame() and ImGui::Render():
//   app.frame(elapsedWallSeconds)
// which first updates the lab state (input → state → core computation) and then draws.
#pragma once

#include "fivebar/design.hpp"
#include "fivebar/kinematics.hpp"
#include "ui/view.hpp"

#include <array>
#include <string>

namespace fivebar::ui {

enum class Tab { Kinematics = 0, Design, Dynamics, Control, Jacobian };
const char* tabName(Tab t);

enum class KinematicsMode { Forward, Inverse };

// Everything the lab shows and edits. Data flows one way: input edits this, the core
// computes from it, drawing only reads it.
struct LabState {
  Design design;
  KinematicsMode mode = KinematicsMode::Forward;
  Pose pose;                          // current configuration
  Branch branch;                      // its labels
  Vec2 setpoint = Vec2(1.2, 2.0);     // (θ1d, θ2d), rad
  Vec2 force = Vec2::Zero();          // external force at P, N
  double simTime = 0.0;               // s
  Tab tab = Tab::Kinematics;
  View2D mechanismView;
  View2D jointView;
};

struct FrameStats {
  long frames = 0;
  double lastFrameCpuMs = 0.0;  // time spent in App::frame, ms
  double fps = 0.0;             // smoothed
};

class App {
 public:
  App();

  // HiDPI × user scale. Returns true when the font atlas was rebuilt and the renderer
  // must upload it again.
  bool setScale(float scale);
  float scale() const { return scale_; }

  void frame(double elapsedSeconds);

  const LabState& state() const { return lab_; }
  std::string stateJson() const;
  const FrameStats& stats() const { return stats_; }
  // Background behind the panels (RGB, 0..1), for the renderer's clear.
  std::array<float, 3> clearColor() const { return {0.10f, 0.10f, 0.12f}; }

 private:
  void layoutAndDraw();
  void drawMechanismPanel();
  void drawJointPanel();
  void drawControlPanel();
  void drawStatusLine();

  LabState lab_;
  FrameStats stats_;
  float scale_ = 0.0f;
  bool viewsFitted_ = false;
};

}  // namespace fivebar::ui
