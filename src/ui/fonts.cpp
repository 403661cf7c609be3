#include "ui/fonts.hpp"

#include <imgui.h>

extern const unsigned char kDejaVuSansSubset[];
extern const unsigned int kDejaVuSansSubset_size;

namespace fivebar::ui {

namespace {
// Keep in sync with FIVEBAR_FONT_UNICODES in cmake/FivebarFont.cmake.
// Only the characters the UI's texts use (every non-ASCII character in src/ and include/ is
// covered), with a small margin: the atlas is rasterised at start-up and at each UI scale
// change, and its cost grows with the glyph count (1075 glyphs → 407).
const ImWchar kGlyphRanges[] = {
    0x0020, 0x007E,  // ASCII
    0x00A0, 0x00FF,  // Latin-1 (°, ±, ², ·, ×, ½, ë, ó)
    0x0117, 0x0117,  // ė
    0x0120, 0x0120,  // Ġ
    0x0300, 0x0308,  // combining grave … diaeresis (dot above for q̇, θ̇)
    0x0391, 0x03C9,  // Greek letters
    0x03D1, 0x03D1,  // ϑ
    0x03D5, 0x03D5,  // ϕ
    0x1D40, 0x1D40,  // ᵀ
    0x1E40, 0x1E40,  // Ṁ
    0x1E8B, 0x1E8B,  // ẋ
    0x2010, 0x2027,  // dashes, quotes, bullets, ellipsis
    0x2030, 0x203A,  // per mille, primes, angle quotes
    0x2070, 0x208E,  // super- and subscripts (⁻¹, ₁, ₂)
    0x20DB, 0x20DB,  // combining three dots above
    0x2190, 0x2195,  // arrows ← ↑ → ↓ ↔ ↕
    0x21D0, 0x21D4,  // double arrows ⇐ ⇒ ⇔
    0x2200, 0x222B,  // mathematical operators ∂ ∈ − ∘ √ ∝ ∞ ∠ ∥ ∩ ∫
    0x2248, 0x2248,  // ≈
    0x2260, 0x2265,  // ≠ ≤ ≥
    0x2272, 0x2273,  // ≲ ≳
    0x22A5, 0x22A5,  // ⊥
    0x22C5, 0x22C5,  // ⋅
    0x25A0, 0x25A1,  // ■ □
    0x25B2, 0x25BE,  // ▲ ▶ ▸ ▼ ▾ (legend fold)
    0x25CB, 0x25CF,  // ○ … ●
    0x2713, 0x2717,  // ✓ ✗
    0,
};
}  // namespace

void loadFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // static data baked into the binary
  cfg.OversampleH = 2;
  cfg.OversampleV = 1;
  cfg.PixelSnapH = false;
  void* data = const_cast<unsigned char*>(kDejaVuSansSubset);
  io.Fonts->AddFontFromMemoryTTF(data, static_cast<int>(kDejaVuSansSubset_size),
                                 kBaseFontPixels * scale, &cfg, kGlyphRanges);
  io.Fonts->Build();
}

}  // namespace fivebar::ui
