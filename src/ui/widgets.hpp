// Small ImGui widgets shared by the control-panel files: a help marker and a number field
// that commits only when the edit ends.
#pragma once

#include <imgui.h>

#include <array>
#include <functional>

namespace fivebar::ui {

// printf-formatted text that wraps at the window's edge instead of running past it (issue 12:
// nothing cut off on a phone or in a longer language); the colour as ImGui's text colours.
void textWrappedF(const char* fmt, ...) IM_FMTARGS(1);
void textWrappedColoredF(ImU32 col, const char* fmt, ...) IM_FMTARGS(2);
void textWrappedDisabledF(const char* fmt, ...) IM_FMTARGS(1);

// Touch screens (issue 12): hit targets at least kTouchTargetCss CSS px high. Inside an active
// TouchTargets scope (the whole control panel on a touch screen) frames — fields, checkboxes,
// tabs, buttons — are that high, and smallButton is a full button at least that wide.
constexpr float kTouchTargetCss = 40.0f;
class TouchTargets {
 public:
  TouchTargets(bool on, float scale);  // scale: framebuffer px per CSS px
  ~TouchTargets();
  TouchTargets(const TouchTargets&) = delete;
  TouchTargets& operator=(const TouchTargets&) = delete;

 private:
  bool on_;  // this scope pushed the padding (false when off, or inside another scope)
};
// ImGui::SmallButton, or inside an active TouchTargets scope a full Button at least as wide as
// it is high (smallButtonWidth says its width either way).
bool smallButton(const char* label);
// The least height of an item (a list entry) in px: kTouchTargetCss inside an active
// TouchTargets scope, else 0.
float minItemHeight();

// "(?)" after the last item, with a wrapped tooltip; on touch a 40 CSS px square.
void helpMarker(const char* text);
float helpMarkerWidth();  // px, its width where it is drawn

// A number field that commits when the edit ends (Enter, Tab or a click elsewhere), so
// half-typed numbers ("0.") never reach the lab; shows 0 for a non-finite value.
bool numberField(const char* label, double& v, const char* fmt = "%.6g", float widthEm = 7.5f);

// Three number fields of one quantity (one per leg or joint of the 3-RRR), after a title line:
// field i labelled labels[i] (its ImGui id from `id` and i), on one line when they fit, else
// wrapped. `after(i)` runs right after field i (to mark it). True when one was committed.
bool numberFields3(const char* title, const char* id, std::array<double, 3>& v, const char* const labels[3],
                   const char* fmt = "%.4g", float widthEm = 5.0f, const std::function<void(int)>& after = {});

// SameLine() when an item `width` px wide still fits on the current line, else a new line:
// rows of toggles that wrap on a narrow control panel instead of being cut off.
void sameLineIfFits(float width);
// The same test alone: an item `width` px wide still fits on the current line.
bool fitsOnLine(float width);
// The width of a checkbox / a small button with this label (its visible part: "##id" is not shown).
float checkboxWidth(const char* label);
float smallButtonWidth(const char* label);
// The width of numberField(label, …, widthEm) with its label.
float numberFieldWidth(const char* label, float widthEm = 7.5f);
// The width of an item's text (a unit after a field) and the spacing before it.
float sameLineTextWidth(const char* text);

// Enter (or keypad Enter) was pressed this frame: an edit that ended now ended with Enter.
bool enterPressed();

}  // namespace fivebar::ui
