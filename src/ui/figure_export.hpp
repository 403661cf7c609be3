// Vector figures of the panels (issue 17): which sink each panel draws into this frame, and
// the SVG document of a capture. A capture is armed for one frame; during that frame the
// panels draw through a TeeSink into the screen AND an SvgSink (the very same drawing code),
// so the screen never blinks; after the frame the figure is assembled (svg_sink.hpp).
// The "print" theme recolours the figure from the screen's palette to the light one.
#pragma once

#include "ui/draw_sink.hpp"
#include "ui/svg_sink.hpp"
#include "ui/theme.hpp"
#include "ui/view.hpp"

#include <array>
#include <optional>
#include <string>

namespace fivebar::ui {

enum class FigurePanel { Mechanism = 0, Joint = 1, Plots = 2 };
constexpr int kFigurePanelCount = 3;
constexpr unsigned kAllFigurePanels = 0b111u;
constexpr unsigned figureBit(FigurePanel p) { return 1u << static_cast<unsigned>(p); }
const char* figurePanelName(FigurePanel p);  // "mechanism", "joint", "plots"
bool parseFigurePanel(const std::string& name, FigurePanel& out);

// A screen colour of theme `from` in the light (print) palette; alpha kept unless the colour
// is a palette entry (then the light entry's own alpha). Identity when `from` is Light.
ImU32 printColour(ImU32 col, ThemeKind from);

class FigureCapture {
 public:
  // Captures `panels` (figureBit mask) in the next frame; `print`: light print colours.
  void arm(unsigned panels, bool print, const std::string& fileName);
  bool armed() const { return armed_ != 0; }
  const std::string& fileName() const { return fileName_; }
  // Call at the start of each frame: a capture armed before it becomes active in it.
  void beginFrame(ThemeKind screenTheme, const SvgFont& font);
  // The sink a panel draws into now (the screen's draw list, teed to SVG while capturing);
  // `rect` is the panel's screen rectangle (the figure's extent).
  DrawSink* sinkFor(FigurePanel p, ImDrawList* dl, const Rect& rect);
  // After the panels of the frame: the finished document ("" when nothing was captured).
  std::string endFrame(const std::string& title);

 private:
  unsigned armed_ = 0, active_ = 0, drawn_ = 0;
  bool print_ = true, activePrint_ = true;
  ThemeKind theme_ = ThemeKind::Dark;
  std::string fileName_;
  std::array<ImGuiSink, kFigurePanelCount> screen_;
  std::array<std::optional<SvgSink>, kFigurePanelCount> svg_;
  std::array<std::optional<TeeSink>, kFigurePanelCount> tee_;
  std::array<Rect, kFigurePanelCount> rect_{};
};

}  // namespace fivebar::ui
