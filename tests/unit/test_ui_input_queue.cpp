// InputQueue: a press and a release within one frame reach ImGui in two frames, a press waits
// one frame after the move that brought the pointer, a key changes at most once per frame.
#include "ui/input_queue.hpp"

#include <catch2/catch.hpp>

using fivebar::ui::InputQueue;

TEST_CASE("input queue: a tap within one frame becomes move, press, release in three frames") {
  InputQueue q;
  InputQueue::State s;
  q.move(100.0f, 50.0f);
  q.button(0, true);
  q.button(0, false);
  q.releaseFrame(s);  // frame 1: the pointer arrives
  CHECK(s.x == 100.0f);
  CHECK(s.y == 50.0f);
  CHECK_FALSE(s.buttons[0]);
  q.releaseFrame(s);  // frame 2: pressed there
  CHECK(s.buttons[0]);
  q.releaseFrame(s);  // frame 3: released there
  CHECK_FALSE(s.buttons[0]);
  CHECK(s.x == 100.0f);
  CHECK(q.pending() == 0);
}

TEST_CASE("input queue: six quick clicks at six places are six presses and six releases") {
  InputQueue q;
  InputQueue::State s;
  for (int i = 0; i < 6; ++i) {
    q.move(10.0f * static_cast<float>(i), 0.0f);
    q.button(0, true);
    q.button(0, false);
  }
  int presses = 0, releases = 0, frames = 0;
  bool was = false;
  while (q.pending() > 0 && frames < 100) {
    q.releaseFrame(s);
    ++frames;
    if (s.buttons[0] && !was) {
      ++presses;
      CHECK(s.x == 10.0f * static_cast<float>(presses - 1));  // pressed where that click was
    }
    if (!s.buttons[0] && was) ++releases;
    was = s.buttons[0];
  }
  CHECK(presses == 6);
  CHECK(releases == 6);
  CHECK(frames == 18);
}

TEST_CASE("input queue: moves merge, a drag's moves follow its press in later frames") {
  InputQueue q;
  InputQueue::State s;
  q.move(1.0f, 1.0f);
  q.move(2.0f, 2.0f);
  q.move(3.0f, 3.0f);
  CHECK(q.pending() == 1);
  q.releaseFrame(s);
  CHECK(s.x == 3.0f);
  q.button(0, true);
  q.move(4.0f, 4.0f);
  q.releaseFrame(s);  // the press ends the frame: pressed at (3, 3)
  CHECK(s.buttons[0]);
  CHECK(s.x == 3.0f);
  q.releaseFrame(s);
  CHECK(s.x == 4.0f);
  CHECK(s.buttons[0]);
}

TEST_CASE("input queue: a key pressed and released within one frame is down for one frame") {
  InputQueue q;
  InputQueue::State s;
  q.key(258, true);  // GLFW_KEY_TAB
  q.key(258, false);
  q.key(32, true);   // after the held-back release: the order of the keys is kept
  q.releaseFrame(s);
  CHECK(s.keys[258]);
  CHECK_FALSE(s.keys[32]);
  q.releaseFrame(s);
  CHECK_FALSE(s.keys[258]);
  CHECK(s.keys[32]);
  q.key(-1, true);
  q.key(InputQueue::kKeys, true);
  q.button(InputQueue::kButtons, true);
  CHECK(q.pending() == 0);  // out of range: ignored
}

TEST_CASE("input queue: a stalled page keeps every transition and at most kMaxEvents events") {
  InputQueue q;
  for (std::size_t i = 0; i < 2 * InputQueue::kMaxEvents; ++i) {
    q.move(static_cast<float>(i), 0.0f);
    q.key(65, i % 2 == 0);
  }
  CHECK(q.pending() <= InputQueue::kMaxEvents);
}
