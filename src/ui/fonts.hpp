// The UI font: DejaVu Sans (subset baked into the build), so the panels can write
// θ1, τ2, φ, ẋ, ∞, ± as the paper does. ImGui's built-in font has no Greek.
#pragma once

namespace fivebar::ui {

// Base text size in logical pixels, before the HiDPI/user scale.
constexpr float kBaseFontPixels = 15.0f;

// Replaces the atlas of the current ImGui context with DejaVu Sans rasterised at
// kBaseFontPixels * scale, only the glyph ranges the UI uses. The renderer must
// (re)upload the atlas texture afterwards.
void loadFonts(float scale);

}  // namespace fivebar::ui
