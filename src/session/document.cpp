// Document equality and its t = 0 conditions (document.hpp).
#include "session/document.hpp"

#include "io/timeline.hpp"

#include <cstring>

namespace fivebar {

const char* modeName(KinematicsMode m) { return m == KinematicsMode::Forward ? "forward" : "inverse"; }

bool operator==(const Document& a, const Document& b) {
  return a.setup == b.setup && a.mode == b.mode && std::memcmp(&a.speed, &b.speed, sizeof a.speed) == 0 &&
         a.lesson == b.lesson && a.lessonAttached == b.lessonAttached;
}

StartConditions startConditions(const Scenario& s) {
  StartConditions c;
  for (const Event& e : s.events) {
    if (eventStep(s, e) > 0) break;
    if (e.hasSetpoint) { c.hasSetpoint = true; c.setpoint = e.setpoint; }
    if (e.hasForce) { c.hasForce = true; c.force = e.force; }
  }
  return c;
}

namespace {
// Index of the last step-0 event with the field, or -1; `end` = index after the step-0 events.
long lastStartEvent(const Scenario& s, bool setpoint, std::size_t& end) {
  long found = -1;
  end = 0;
  for (std::size_t i = 0; i < s.events.size() && eventStep(s, s.events[i]) <= 0; ++i) {
    end = i + 1;
    if (setpoint ? s.events[i].hasSetpoint : s.events[i].hasForce) found = static_cast<long>(i);
  }
  return found;
}

Event& startEvent(Scenario& s, bool setpoint) {
  std::size_t end = 0;
  const long i = lastStartEvent(s, setpoint, end);
  if (i >= 0) return s.events[static_cast<std::size_t>(i)];
  Event e;
  e.t = 0.0;
  return *s.events.insert(s.events.begin() + static_cast<std::ptrdiff_t>(end), e);
}
}  // namespace

void setStartSetpoint(Scenario& s, const Vec2& setpoint) {
  Event& e = startEvent(s, true);
  e.hasSetpoint = true;
  e.setpoint = setpoint;
}

void setStartForce(Scenario& s, const Vec2& force) {
  Event& e = startEvent(s, false);
  e.hasForce = true;
  e.force = force;
}

}  // namespace fivebar
