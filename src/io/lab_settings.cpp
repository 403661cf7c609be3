// The "lab" object ↔ LabSettings (lab_settings.hpp).
#include "io/lab_settings.hpp"

#include "io/json_reader.hpp"
#include "io/json_writer.hpp"

#include <cmath>
#include <cstring>

namespace fivebar {

namespace {

using json::Json;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameView(const std::optional<ViewSetting>& a, const std::optional<ViewSetting>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (sameBits(a->center.x(), b->center.x()) && sameBits(a->center.y(), b->center.y()) &&
                sameBits(a->ppu, b->ppu));
}

bool sameNumber(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || sameBits(*a, *b));
}

bool readView(const Json& j, ViewSetting& v) {
  if (!j.is_object() || j.size() != 2 || !j.contains("center") || !j.contains("ppu")) return false;
  const Json& c = j["center"];
  if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number() || !j["ppu"].is_number())
    return false;
  const double x = c[0].get<double>(), y = c[1].get<double>(), ppu = j["ppu"].get<double>();
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(ppu) || !(ppu > 0.0)) return false;
  v.center = Vec2(x, y);
  v.ppu = ppu;
  return true;
}

void writeView(json::Writer& w, const char* name, const ViewSetting& v) {
  w.key(name).beginObject().key("center").vec2(v.center).field("ppu", v.ppu).endObject();
}

bool oneOf(const Json& v, std::initializer_list<const char*> names) {
  if (!v.is_string()) return false;
  for (const char* n : names)
    if (v.get<std::string>() == n) return true;
  return false;
}

// A primary language subtag (BCP 47): 2 or 3 lowercase letters.
bool isLanguageCode(const Json& v) {
  if (!v.is_string()) return false;
  const std::string c = v.get<std::string>();
  if (c.size() < 2 || c.size() > 3) return false;
  for (char ch : c)
    if (ch < 'a' || ch > 'z') return false;
  return true;
}

}  // namespace

bool operator==(const LabSettings& a, const LabSettings& b) {
  return a.mode == b.mode && a.tab == b.tab && a.degrees == b.degrees && a.theme == b.theme && a.lang == b.lang &&
         sameNumber(a.speed, b.speed) && a.running == b.running && a.showPlots == b.showPlots &&
         a.showEllipses == b.showEllipses && a.showLoci == b.showLoci && a.showWorkspace == b.showWorkspace &&
         sameView(a.mechanismView, b.mechanismView) && sameView(a.jointView, b.jointView) &&
         a.lesson == b.lesson && a.lessonAttached == b.lessonAttached;
}

LabSettings readLabSettings(const std::string& text, std::vector<std::string>& ignored) {
  LabSettings s;
  if (text.empty()) return s;
  Json j;
  if (!json::parse(text, json::kMaxJsonDepth, j).ok() || !j.is_object()) {
    ignored.push_back("lab ignored (must be an object)");
    return s;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const Json& v = it.value();
    bool ok = true;
    auto flag = [&](std::optional<bool>& out) { if (v.is_boolean()) out = v.get<bool>(); else ok = false; };
    if (k == "mode") {
      if (oneOf(v, {"forward", "inverse"})) s.mode = v.get<std::string>(); else ok = false;
    } else if (k == "tab") {
      if (v.is_string() && !v.get<std::string>().empty()) s.tab = v.get<std::string>(); else ok = false;
    } else if (k == "theme") {
      if (oneOf(v, {"dark", "light"})) s.theme = v.get<std::string>(); else ok = false;
    } else if (k == "lang") {
      if (isLanguageCode(v)) s.lang = v.get<std::string>(); else ok = false;
    } else if (k == "speed") {
      if (v.is_number() && std::isfinite(v.get<double>())) s.speed = v.get<double>(); else ok = false;
    } else if (k == "degrees") { flag(s.degrees);
    } else if (k == "running") { flag(s.running);
    } else if (k == "show_plots") { flag(s.showPlots);
    } else if (k == "show_ellipses") { flag(s.showEllipses);
    } else if (k == "show_loci") { flag(s.showLoci);
    } else if (k == "show_workspace") { flag(s.showWorkspace);
    } else if (k == "lesson_attached") { flag(s.lessonAttached);
    } else if (k == "lesson") {
      if (v.is_string()) s.lesson = v.get<std::string>(); else ok = false;
    } else if (k == "views" && v.is_object()) {
      for (auto w = v.begin(); w != v.end(); ++w) {
        ViewSetting view;
        const bool known = w.key() == "mechanism" || w.key() == "joint";
        if (known && readView(w.value(), view)) (w.key() == "mechanism" ? s.mechanismView : s.jointView) = view;
        else ignored.push_back("lab.views." + w.key() + " ignored (unknown or invalid)");
      }
    } else {
      ok = false;
    }
    if (!ok) ignored.push_back("lab." + k + " ignored (unknown or invalid)");
  }
  return s;
}

std::string writeLabSettings(const LabSettings& s) {
  json::Writer w;
  w.beginObject();
  if (s.mode) w.field("mode", *s.mode);
  if (s.tab) w.field("tab", *s.tab);
  if (s.degrees) w.field("degrees", *s.degrees);
  if (s.theme) w.field("theme", *s.theme);
  if (s.lang) w.field("lang", *s.lang);
  if (s.speed) w.field("speed", *s.speed);
  if (s.running) w.field("running", *s.running);
  if (s.showPlots) w.field("show_plots", *s.showPlots);
  if (s.showEllipses) w.field("show_ellipses", *s.showEllipses);
  if (s.showLoci) w.field("show_loci", *s.showLoci);
  if (s.showWorkspace) w.field("show_workspace", *s.showWorkspace);
  if (s.mechanismView || s.jointView) {
    w.key("views").beginObject();
    if (s.mechanismView) writeView(w, "mechanism", *s.mechanismView);
    if (s.jointView) writeView(w, "joint", *s.jointView);
    w.endObject();
  }
  if (s.lesson) w.field("lesson", *s.lesson);
  if (s.lessonAttached) w.field("lesson_attached", *s.lessonAttached);
  w.endObject();
  const std::string text = w.take();
  return text == "{}" ? std::string() : text;
}

}  // namespace fivebar
