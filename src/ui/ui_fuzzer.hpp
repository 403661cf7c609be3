// UI fuzzing, after PhET's ?fuzz: every frame, synthesise random input — the robot (five-bar /
// 3-RRR) switched now and then, one or two
// pointers (press, drag, release, anywhere: panels, tabs, sliders, fields), wheel
// notches, key presses and typed characters (digits, letters, '.', '-', 'e', Enter) —
// so thousands of frames exercise every widget and Lab action with nonsense a student
// would never type. Deterministic per seed. Call inject() between the platform
// backend's NewFrame and ImGui::NewFrame.
#pragma once

#include "ui/app.hpp"

#include <cstdint>
#include <random>

struct ImGuiIO;

namespace fivebar::ui {

class UiFuzzer {
 public:
  explicit UiFuzzer(std::uint32_t seed = 1) : rng_(seed) {}
  void inject(ImGuiIO& io, App& app);
  long events() const { return events_; }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }

  std::mt19937 rng_;
  Vec2 pointer_ = Vec2(100, 100);
  bool down_ = false;
  int dragFrames_ = 0;
  long events_ = 0;
};

}  // namespace fivebar::ui
