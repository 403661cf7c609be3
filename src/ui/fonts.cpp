#include "ui/fonts.hpp"

#include <imgui.h>

extern const unsigned char kDejaVuSansSubset[];
extern const unsigned int kDejaVuSansSubset_size;

namespace fivebar::ui {

namespace {
// Keep in sync with FIVEBAR_FONT_UNICODES in cmake/FivebarFont.cmake (ctest lint:font_glyphs checks
// both against every string literal and language table): the characters the texts use, and
// ASCII and Latin-1 for what a user types. Each glyph costs wasm bytes (the subset TTF) and
// start-up time (the atlas is rasterised at start-up and at each UI scale change).
const ImWchar kGlyphRanges[] = {
    0x0020, 0x007E,  // ASCII
    0x00A0, 0x00FF,  // Latin-1: °, ±, ², ·, ×, and what a user types (á, ñ, ¿)
    0x0307, 0x0307,  // combining dot above (q̇, θ̇)
    0x03B8, 0x03B8,  // θ
    0x03C0, 0x03C0,  // π
    0x03C3, 0x03C4,  // σ τ
    0x03C6, 0x03C6,  // φ
    0x03C9, 0x03C9,  // ω
    0x1D40, 0x1D40,  // ᵀ
    0x1E8B, 0x1E8B,  // ẋ
    0x2013, 0x2014,  // – —
    0x2026, 0x2026,  // …
    0x2070, 0x2070,  // ⁰
    0x2074, 0x2079,  // ⁴ … ⁹
    0x207B, 0x207B,  // ⁻
    0x2190, 0x2193,  // ← ↑ → ↓
    0x2202, 0x2202,  // ∂
    0x2212, 0x2212,  // −
    0x221E, 0x221E,  // ∞
    0x2220, 0x2220,  // ∠
    0x222B, 0x222B,  // ∫
    0x2248, 0x2248,  // ≈
    0x2261, 0x2261,  // ≡ (the touch menu)
    0x2264, 0x2265,  // ≤ ≥
    0x25A0, 0x25A0,  // ■
    0x25B6, 0x25B6,  // ▶
    0x25B8, 0x25B8,  // ▸
    0x25BE, 0x25BE,  // ▾
    0x25CF, 0x25CF,  // ●
    0x2713, 0x2713,  // ✓
    0xFFFD, 0xFFFD,  // � (the JSON writer's replacement for ill-formed UTF-8, io/utf8.hpp)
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
