// The SVG sink and writer (svg_sink.hpp).
#include "ui/svg_sink.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {

// DejaVu Sans: ImGui sizes a font by its pixel height ascent − descent = (1901 + 483) / 2048 em
// (hhea metrics, stb_truetype's ScaleForPixelHeight); SVG's font-size is the em.
constexpr double kDejaVuEmPerPixelHeight = 2048.0 / 2384.0;
constexpr float kNoClip = 1e7f;  // px: "no clip rectangle"
// Paths are cut to the clip rectangle grown by this margin (px): zoomed in, an unbounded
// ellipse or a locus reaches millions of px, where a viewer's dashes and precision break down.
constexpr float kClipMarginPx = 8.0f;
// Merged line runs (plots: many samples per px) skip points closer than this to the last one
// written (px); the run's last point is always written.
constexpr float kMinStepPx = 0.5f;
// Text starting this far outside the clip rectangle cannot show: left out.
constexpr float kTextMarginPx = 600.0f;

std::string escapeXml(const char* s) {
  std::string out;
  for (; *s; ++s) {
    switch (*s) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // control characters are not allowed in XML 1.0 text
        if (static_cast<unsigned char>(*s) >= 0x20 || *s == '\t') out += *s;
    }
  }
  return out;
}

std::string pt(const ImVec2& p) { return svgNumber(p.x) + " " + svgNumber(p.y); }

bool finite(const ImVec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

std::string svgNumber(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::round(v * 100.0) / 100.0 + 0.0);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

SvgSink::SvgSink(SvgFont font, std::function<ImU32(ImU32)> recolour)
    : font_(font), recolour_(std::move(recolour)) {}

std::string SvgSink::paint(const char* attr, ImU32 col) const {
  const ImU32 c = map(col);
  const unsigned r = (c >> IM_COL32_R_SHIFT) & 0xFF, g = (c >> IM_COL32_G_SHIFT) & 0xFF,
                 b = (c >> IM_COL32_B_SHIFT) & 0xFF, a = (c >> IM_COL32_A_SHIFT) & 0xFF;
  char buf[64];
  std::snprintf(buf, sizeof buf, " %s=\"#%02x%02x%02x\"", attr, r, g, b);
  std::string s = buf;
  if (a < 255) s += std::string(" ") + attr + "-opacity=\"" + svgNumber(a / 255.0) + "\"";
  return s;
}

void SvgSink::flush() {
  if (!pendingStroke_.empty()) {
    if (strokeLast_) pendingStroke_ += " L" + pt(*strokeLast_);
    strokeLast_.reset();
    body_ += "<path d=\"" + pendingStroke_ + "\" fill=\"none\"" + paint("stroke", strokeCol_) + " stroke-width=\"" +
             svgNumber(strokeWidth_) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n";
    pendingStroke_.clear();
  }
  if (!pendingFill_.empty()) {
    body_ += "<path d=\"" + pendingFill_ + "\"" + paint("fill", fillCol_) + "/>\n";
    pendingFill_.clear();
  }
}

void SvgSink::AddLine(const ImVec2& a0, const ImVec2& b0, ImU32 col, float thickness) {
  if (!finite(a0) || !finite(b0) || (col & IM_COL32_A_MASK) == 0) return;
  ImVec2 a = a0, b = b0;
  if (!clipSegment(a, b, grownClip())) return;
  const bool continues = pendingFill_.empty() && !pendingStroke_.empty() && col == strokeCol_ &&
                         thickness == strokeWidth_ && a0.x == strokeEnd_.x && a0.y == strokeEnd_.y &&
                         a.x == a0.x && a.y == a0.y;
  if (!continues) {
    flush();
    pendingStroke_ = "M" + pt(a);
    strokeCol_ = col;
    strokeWidth_ = thickness;
    strokeWritten_ = a;
  }
  strokeEnd_ = b0;
  if (b.x != b0.x || b.y != b0.y) {  // cut by the clip: the run ends here
    pendingStroke_ += " L" + pt(b);
    strokeEnd_ = ImVec2(NAN, NAN);
    strokeLast_.reset();
    return;
  }
  if (std::hypot(b.x - strokeWritten_.x, b.y - strokeWritten_.y) < kMinStepPx) {
    strokeLast_ = b;  // written at the end of the run if no later point is
    return;
  }
  pendingStroke_ += " L" + pt(b);
  strokeWritten_ = b;
  strokeLast_.reset();
}

ImVec4 SvgSink::grownClip() const {
  const ImVec2 lo = GetClipRectMin(), hi = GetClipRectMax();
  return ImVec4(lo.x - kClipMarginPx, lo.y - kClipMarginPx, hi.x + kClipMarginPx, hi.y + kClipMarginPx);
}

void SvgSink::strokePolyline(const ImVec2* p, int n, ImU32 col, float width, LineStyle style, float scale) {
  if (n < 2 || (col & IM_COL32_A_MASK) == 0) return;
  flush();
  // Cut to the (grown) clip rectangle: a new subpath wherever the line leaves and re-enters it.
  const ImVec4 clip = grownClip();
  std::string d;
  bool open = false;
  ImVec2 last(NAN, NAN);
  for (int i = 1; i < n; ++i) {
    ImVec2 a = p[i - 1], b = p[i];
    if (!finite(a) || !finite(b) || !clipSegment(a, b, clip)) { open = false; continue; }
    if (!open || a.x != last.x || a.y != last.y) d += (d.empty() ? "M" : " M") + pt(a);
    d += " L" + pt(b);
    open = b.x == p[i].x && b.y == p[i].y;
    last = b;
  }
  if (d.empty()) return;
  body_ += "<path d=\"" + d + "\" fill=\"none\"" + paint("stroke", col) + " stroke-width=\"" + svgNumber(width) + "\"";
  if (style != LineStyle::Solid) {
    float on = 0, off = 0;
    dashPattern(style, scale, on, off);
    body_ += " stroke-dasharray=\"" + svgNumber(on) + " " + svgNumber(off) + "\"";
  }
  body_ += " stroke-linejoin=\"round\"/>\n";
}

void SvgSink::AddRect(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding, ImDrawFlags, float thickness) {
  if (!finite(a) || !finite(b) || (col & IM_COL32_A_MASK) == 0) return;
  flush();
  // ImGui strokes a rectangle half a pixel inside its corners.
  body_ += "<rect x=\"" + svgNumber(std::min(a.x, b.x) + 0.5) + "\" y=\"" + svgNumber(std::min(a.y, b.y) + 0.5) +
           "\" width=\"" + svgNumber(std::max(0.0, std::fabs(b.x - a.x) - 1.0)) + "\" height=\"" +
           svgNumber(std::max(0.0, std::fabs(b.y - a.y) - 1.0)) + "\"" +
           (rounding > 0 ? " rx=\"" + svgNumber(rounding) + "\"" : std::string()) + " fill=\"none\"" +
           paint("stroke", col) + " stroke-width=\"" + svgNumber(thickness) + "\"/>\n";
}

void SvgSink::AddRectFilled(const ImVec2& a, const ImVec2& b, ImU32 col, float rounding) {
  if (!finite(a) || !finite(b) || (col & IM_COL32_A_MASK) == 0) return;
  const double x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y), w = std::fabs(b.x - a.x), h = std::fabs(b.y - a.y);
  if (!(w > 0.0) || !(h > 0.0)) return;
  if (rounding > 0.0f) {
    flush();
    body_ += "<rect x=\"" + svgNumber(x0) + "\" y=\"" + svgNumber(y0) + "\" width=\"" + svgNumber(w) + "\" height=\"" +
             svgNumber(h) + "\" rx=\"" + svgNumber(rounding) + "\"" + paint("fill", col) + "/>\n";
    return;
  }
  if (!pendingStroke_.empty() || (!pendingFill_.empty() && col != fillCol_)) flush();
  fillCol_ = col;
  pendingFill_ += (pendingFill_.empty() ? "M" : " M") + svgNumber(x0) + " " + svgNumber(y0) + "h" + svgNumber(w) +
                  "v" + svgNumber(h) + "h" + svgNumber(-w) + "z";
}

void SvgSink::AddTriangleFilled(const ImVec2& a, const ImVec2& b, const ImVec2& c, ImU32 col) {
  if (!finite(a) || !finite(b) || !finite(c) || (col & IM_COL32_A_MASK) == 0) return;
  flush();
  body_ += "<path d=\"M" + pt(a) + " L" + pt(b) + " L" + pt(c) + "z\"" + paint("fill", col) + "/>\n";
}

void SvgSink::AddCircle(const ImVec2& center, float radius, ImU32 col, int, float thickness) {
  if (!finite(center) || !(radius > 0.0f) || (col & IM_COL32_A_MASK) == 0) return;
  flush();
  body_ += "<circle cx=\"" + svgNumber(center.x) + "\" cy=\"" + svgNumber(center.y) + "\" r=\"" + svgNumber(radius) +
           "\" fill=\"none\"" + paint("stroke", col) + " stroke-width=\"" + svgNumber(thickness) + "\"/>\n";
}

void SvgSink::AddCircleFilled(const ImVec2& center, float radius, ImU32 col) {
  if (!finite(center) || !(radius > 0.0f) || (col & IM_COL32_A_MASK) == 0) return;
  flush();
  body_ += "<circle cx=\"" + svgNumber(center.x) + "\" cy=\"" + svgNumber(center.y) + "\" r=\"" + svgNumber(radius) +
           "\"" + paint("fill", col) + "/>\n";
}

void SvgSink::AddText(const ImVec2& pos, ImU32 col, const char* text) {
  if (!text || !*text || !finite(pos) || (col & IM_COL32_A_MASK) == 0) return;
  const ImVec2 lo = GetClipRectMin(), hi = GetClipRectMax();
  if (pos.x < lo.x - kTextMarginPx || pos.y < lo.y - kTextMarginPx || pos.x > hi.x || pos.y > hi.y) return;
  flush();
  body_ += "<text x=\"" + svgNumber(pos.x) + "\" y=\"" + svgNumber(pos.y + font_.ascent) + "\" font-size=\"" +
           svgNumber(font_.pixelHeight * kDejaVuEmPerPixelHeight) + "\"" + paint("fill", col) + ">" +
           escapeXml(text) + "</text>\n";
}

void SvgSink::PushClipRect(const ImVec2& min, const ImVec2& max, bool intersect) {
  flush();
  ImVec4 r(min.x, min.y, max.x, max.y);
  if (intersect && !clips_.empty()) {
    const ImVec4& t = clips_.back();
    r = ImVec4(std::max(r.x, t.x), std::max(r.y, t.y), std::min(r.z, t.z), std::min(r.w, t.w));
  }
  clips_.push_back(r);
  const std::string id = idPrefix_ + std::to_string(clipCount_++);
  defs_ += "<clipPath id=\"" + id + "\"><rect x=\"" + svgNumber(r.x) + "\" y=\"" + svgNumber(r.y) + "\" width=\"" +
           svgNumber(std::max(0.0f, r.z - r.x)) + "\" height=\"" + svgNumber(std::max(0.0f, r.w - r.y)) +
           "\"/></clipPath>\n";
  body_ += "<g clip-path=\"url(#" + id + ")\">\n";
}

void SvgSink::PopClipRect() {
  if (clips_.empty()) return;
  flush();
  clips_.pop_back();
  body_ += "</g>\n";
}

ImVec2 SvgSink::GetClipRectMin() const { return clips_.empty() ? ImVec2(-kNoClip, -kNoClip) : ImVec2(clips_.back().x, clips_.back().y); }
ImVec2 SvgSink::GetClipRectMax() const { return clips_.empty() ? ImVec2(kNoClip, kNoClip) : ImVec2(clips_.back().z, clips_.back().w); }

std::string SvgSink::body() const {
  SvgSink copy = *this;
  copy.flush();
  std::string b = copy.body_;
  for (std::size_t i = 0; i < clips_.size(); ++i) b += "</g>\n";
  return b;
}

std::string svgDocument(const std::vector<SvgPanel>& panels, ImU32 background, const std::string& title) {
  float x0 = kNoClip, y0 = kNoClip, x1 = -kNoClip, y1 = -kNoClip;
  for (const SvgPanel& p : panels) {
    x0 = std::min(x0, p.rect.x); y0 = std::min(y0, p.rect.y);
    x1 = std::max(x1, p.rect.z); y1 = std::max(y1, p.rect.w);
  }
  if (panels.empty()) x0 = y0 = x1 = y1 = 0.0f;
  const std::string w = svgNumber(x1 - x0), h = svgNumber(y1 - y0);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" + h +
                    "\" viewBox=\"" + svgNumber(x0) + " " + svgNumber(y0) + " " + w + " " + h +
                    "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" xml:space=\"preserve\">\n";
  out += "<title>" + escapeXml(title.c_str()) + "</title>\n<defs>\n";
  for (const SvgPanel& p : panels) out += p.sink->defs();
  out += "</defs>\n";
  SvgSink bg;
  bg.AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), background);
  out += bg.body();
  for (const SvgPanel& p : panels) out += "<g id=\"" + p.id + "\">\n" + p.sink->body() + "</g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace fivebar::ui
