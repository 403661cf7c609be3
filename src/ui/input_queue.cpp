// InputQueue (input_queue.hpp): the transitions of one frame at a time.
#include "ui/input_queue.hpp"

namespace fivebar::ui {

void InputQueue::push(const Event& e) {
  if (e.kind == Kind::Move && !events_.empty() && events_.back().kind == Kind::Move) {
    events_.back() = e;  // consecutive moves: only the last position matters
    return;
  }
  events_.push_back(e);
  while (events_.size() > kMaxEvents) {  // a stalled page: drop the oldest move, keep transitions
    bool dropped = false;
    for (auto it = events_.begin(); it != events_.end(); ++it)
      if (it->kind == Kind::Move) { events_.erase(it); dropped = true; break; }
    if (!dropped) events_.pop_front();
  }
}

void InputQueue::move(float x, float y) { push({Kind::Move, 0, false, x, y}); }

void InputQueue::button(int index, bool down) {
  if (index >= 0 && index < kButtons) push({Kind::Button, index, down, 0.0f, 0.0f});
}

void InputQueue::key(int index, bool down) {
  if (index >= 0 && index < kKeys) push({Kind::Key, index, down, 0.0f, 0.0f});
}

void InputQueue::releaseFrame(State& s) {
  bool moved = false;
  std::array<bool, kKeys> keyChanged{};
  while (!events_.empty()) {
    const Event e = events_.front();
    if (e.kind == Kind::Move) {
      s.x = e.x;
      s.y = e.y;
      moved = true;
    } else if (e.kind == Kind::Key) {
      const auto k = static_cast<std::size_t>(e.index);
      if (keyChanged[k]) break;  // this key's next transition: next frame
      keyChanged[k] = s.keys[k] != e.down;
      s.keys[k] = e.down;
    } else {
      if (moved) break;  // the pointer first arrives over the item, then it is pressed
      s.buttons[static_cast<std::size_t>(e.index)] = e.down;
      events_.pop_front();
      break;  // one button transition per frame
    }
    events_.pop_front();
  }
}

}  // namespace fivebar::ui
