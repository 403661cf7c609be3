// Vector figures of the panels: the capture of one frame and the print theme (figure_export.hpp).
#include "ui/figure_export.hpp"

#include "ui/proximity_shading.hpp"

#include <cstring>

namespace fivebar::ui {

namespace {

// Every colour of a palette, in one fixed order (the two palettes correspond entry by entry).
std::array<ImU32, 28> paletteEntries(const Palette& p) {
  return {p.background, p.canvas, p.grid, p.gridMajor, p.axis, p.text, p.textDim, p.link, p.base, p.joint,
          p.jointOutline, p.ghost, p.serial, p.parallel, p.velocity, p.forceEll, p.workspace, p.forceArrow,
          p.setpoint, p.trace, p.robot, p.highlight, p.warning, p.error, p.ok, p.plotSetpoint, p.plotTheta,
          p.plotTau};
}

constexpr ImU32 kRgbMask = ~IM_COL32_A_MASK;

}  // namespace

const char* figurePanelName(FigurePanel p) {
  switch (p) {
    case FigurePanel::Mechanism: return "mechanism";
    case FigurePanel::Joint: return "joint";
    case FigurePanel::Plots: return "plots";
  }
  return "?";
}

bool parseFigurePanel(const std::string& name, FigurePanel& out) {
  for (int i = 0; i < kFigurePanelCount; ++i) {
    const FigurePanel p = static_cast<FigurePanel>(i);
    if (name == figurePanelName(p)) { out = p; return true; }
  }
  return false;
}

ImU32 printColour(ImU32 col, ThemeKind from) {
  if (from == ThemeKind::Light) return col;
  const auto src = paletteEntries(palette(from)), dst = paletteEntries(palette(ThemeKind::Light));
  for (std::size_t i = 0; i < src.size(); ++i)
    if (src[i] == col) return dst[i];
  for (int k = 0; k < kProximityBands; ++k)
    if (bandColour(k, from) == col) return bandColour(k, ThemeKind::Light);
  // A palette colour with its own alpha (faint loci, label plates): the light RGB, same alpha.
  for (std::size_t i = 0; i < src.size(); ++i)
    if ((src[i] & kRgbMask) == (col & kRgbMask)) return (dst[i] & kRgbMask) | (col & IM_COL32_A_MASK);
  return col;
}

void FigureCapture::arm(unsigned panels, bool print, const std::string& fileName) {
  armed_ = panels & kAllFigurePanels;
  print_ = print;
  fileName_ = fileName;
}

void FigureCapture::beginFrame(ThemeKind screenTheme, const SvgFont& font) {
  active_ = armed_;
  activePrint_ = print_;
  armed_ = 0;
  drawn_ = 0;
  theme_ = screenTheme;
  for (int i = 0; i < kFigurePanelCount; ++i) {
    tee_[i].reset();
    svg_[i].reset();
    if (active_ & (1u << i)) {
      const ThemeKind from = screenTheme;
      const bool print = activePrint_;
      svg_[i].emplace(font, [from, print](ImU32 c) { return print ? printColour(c, from) : c; });
      svg_[i]->setIdPrefix(std::string(figurePanelName(static_cast<FigurePanel>(i))) + "-clip");
    }
  }
}

DrawSink* FigureCapture::sinkFor(FigurePanel p, ImDrawList* dl, const Rect& rect) {
  const int i = static_cast<int>(p);
  screen_[i].reset(dl);
  if (!svg_[i]) return &screen_[i];
  rect_[i] = rect;
  drawn_ |= figureBit(p);
  tee_[i].emplace(screen_[i], *svg_[i]);
  return &*tee_[i];
}

std::string FigureCapture::endFrame(const std::string& title) {
  std::string doc;
  if (drawn_ != 0) {
    std::vector<SvgPanel> panels;
    for (int i = 0; i < kFigurePanelCount; ++i) {
      if (!(drawn_ & (1u << i))) continue;
      const Rect& r = rect_[i];
      panels.push_back({figurePanelName(static_cast<FigurePanel>(i)),
                        ImVec4(static_cast<float>(r.min.x()), static_cast<float>(r.min.y()),
                               static_cast<float>(r.max.x()), static_cast<float>(r.max.y())),
                        &*svg_[i]});
    }
    const ImU32 bg = palette(theme_).background;
    doc = svgDocument(panels, activePrint_ ? printColour(bg, theme_) : bg, title);
  }
  for (int i = 0; i < kFigurePanelCount; ++i) { tee_[i].reset(); svg_[i].reset(); }
  active_ = drawn_ = 0;
  return doc;
}

}  // namespace fivebar::ui
