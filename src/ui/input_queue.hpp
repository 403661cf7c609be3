// An input queue for Dear ImGui 1.86, which has none (issue 12, part 2): the platform pushes
// the pointer's moves, its button and the keys' transitions as they arrive; once per frame
// releaseFrame() applies the transitions of one frame to the state ImGui is given. A press and
// a release that arrive between two frames (a quick tap, a click at ~15 fps) are then seen in
// two frames, never merged into nothing, and a press never comes in the same frame as the
// move that brought the pointer over its item (1.86 drops that click on items that allow
// overlap, the tabs among them: their hover needs the previous frame's).
// Per frame: moves are merged (the last one counts); a button transition waits for the next
// frame when a move came first in this frame, and ends the frame (what follows it waits);
// a key changes at most once per frame. Pure: no ImGui, no platform.
#pragma once

#include <array>
#include <cstddef>
#include <deque>

namespace fivebar::ui {

class InputQueue {
 public:
  static constexpr int kButtons = 5;
  static constexpr int kKeys = 512;              // ImGuiIO::KeysDown (1.86)
  static constexpr std::size_t kMaxEvents = 256;  // beyond: the oldest moves are merged away

  struct State {
    float x = -1e30f, y = -1e30f;  // pointer (px); far away = no pointer
    std::array<bool, kButtons> buttons{};
    std::array<bool, kKeys> keys{};
  };

  void move(float x, float y);
  void button(int index, bool down);  // index out of [0, kButtons): ignored
  void key(int index, bool down);     // index out of [0, kKeys): ignored
  // Applies this frame's share of the queue to `s` (the previous frame's state).
  void releaseFrame(State& s);
  std::size_t pending() const { return events_.size(); }

 private:
  enum class Kind { Move, Button, Key };
  struct Event {
    Kind kind;
    int index;
    bool down;
    float x, y;
  };
  void push(const Event& e);
  std::deque<Event> events_;
};

}  // namespace fivebar::ui
