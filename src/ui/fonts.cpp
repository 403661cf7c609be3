#include "ui/fonts.hpp"

#include <imgui.h>

extern const unsigned char kDejaVuSansSubset[];
extern const unsigned int kDejaVuSansSubset_size;

namespace fivebar::ui {

namespace {
// Keep in sync with FIVEBAR_FONT_UNICODES in cmake/FivebarFont.cmake.
const ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF,  // ASCII and Latin-1 (°, ±, ·, ×)
    0x0300, 0x036F,  // combining marks (dot above for q̇, θ̇)
    0x0370, 0x03FF,  // Greek
    0x1E8B, 0x1E8B,  // ẋ
    0x2010, 0x205E,  // dashes, bullets, ellipsis, primes
    0x2070, 0x209F,  // super- and subscripts (⁻¹, ₁, ₂)
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators (−, ∞, ≈, ≤, ≥, ∈)
    0x2300, 0x23FF,  // technical (⏸)
    0x25A0, 0x25FF,  // geometric shapes (▶, ■, ●)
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
