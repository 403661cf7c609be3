// The "lab" object ↔ LabSettings (lab_settings.hpp).
#include "io/lab_settings.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace fivebar {

namespace {

using Json = nlohmann::ordered_json;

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

Json viewJson(const ViewSetting& v) {
  return Json{{"center", Json::array({v.center.x(), v.center.y()})}, {"ppu", v.ppu}};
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
  const std::string& c = v.get_ref<const std::string&>();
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
  const Json j = Json::parse(text, nullptr, false);
  if (!j.is_object()) {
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
  Json j = Json::object();
  if (s.mode) j["mode"] = *s.mode;
  if (s.tab) j["tab"] = *s.tab;
  if (s.degrees) j["degrees"] = *s.degrees;
  if (s.theme) j["theme"] = *s.theme;
  if (s.lang) j["lang"] = *s.lang;
  if (s.speed) j["speed"] = *s.speed;
  if (s.running) j["running"] = *s.running;
  if (s.showPlots) j["show_plots"] = *s.showPlots;
  if (s.showEllipses) j["show_ellipses"] = *s.showEllipses;
  if (s.showLoci) j["show_loci"] = *s.showLoci;
  if (s.showWorkspace) j["show_workspace"] = *s.showWorkspace;
  if (s.mechanismView || s.jointView) {
    Json v = Json::object();
    if (s.mechanismView) v["mechanism"] = viewJson(*s.mechanismView);
    if (s.jointView) v["joint"] = viewJson(*s.jointView);
    j["views"] = v;
  }
  if (s.lesson) j["lesson"] = *s.lesson;
  if (s.lessonAttached) j["lesson_attached"] = *s.lessonAttached;
  return j.empty() ? std::string() : j.dump();
}

}  // namespace fivebar
