// The "lab" object of a scenario file: how the lab shows a scenario (README, "The lab
// object"). This is its one reader and its one writer; the session (mode, speed, running,
// lesson) and the UI (tab, theme, views, …) each take the fields they own.
//
// Every field is optional: a file sets what it names and leaves the rest as the lab has it.
// The reader is lenient by design (the "lab" part never changes the simulation): an unknown
// key or a value of the wrong type or out of its set is skipped and reported in `ignored`
// ("lab.theme ignored (unknown or invalid)"). Ranges that depend on the UI (speed, zoom) are
// checked by their owners when they apply the value.
#pragma once

#include "fivebar/types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace fivebar {

struct ViewSetting {
  Vec2 center = Vec2::Zero();  // view centre, m (mechanism) or rad (joint plane)
  double ppu = 0.0;            // screen pixels per unit, > 0
};

struct LabSettings {
  std::optional<std::string> mode;   // "forward" | "inverse"
  std::optional<std::string> tab;    // a tab name of the UI ("Kinematics", "Control", …)
  std::optional<bool> degrees;       // angles shown in degrees
  std::optional<std::string> theme;  // "dark" | "light"
  std::optional<std::string> lang;   // language of the UI's texts: a lowercase code, "en", "es" (the UI
                                     // admits the codes of its string table, src/ui/lang/*.json)
  std::optional<double> speed;       // simulated s per wall s
  std::optional<bool> running;       // the simulation runs when loaded
  std::optional<bool> showPlots, showEllipses, showLoci, showWorkspace;
  std::optional<ViewSetting> mechanismView, jointView;
  std::optional<std::string> lesson;  // id of the lesson the setup came from
  std::optional<bool> lessonAttached; // its live check is on (false once the setup was edited)
};
bool operator==(const LabSettings& a, const LabSettings& b);  // exact
inline bool operator!=(const LabSettings& a, const LabSettings& b) { return !(a == b); }

// Reads the JSON text of a "lab" object ("" = absent: nothing set). Never throws.
LabSettings readLabSettings(const std::string& json, std::vector<std::string>& ignored);
// Compact JSON with the present fields in a fixed order; "" when none is present.
// readLabSettings(writeLabSettings(s)) == s (numbers in shortest round-trip form).
std::string writeLabSettings(const LabSettings& s);

}  // namespace fivebar
