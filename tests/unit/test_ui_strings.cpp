// The string table (src/ui/strings.hpp, src/ui/lang/*.json): every language has every key,
// the same printf conversions per key, every lesson's texts; every key the UI's sources name
// exists; every English message phrase still occurs in the sources; translated messages keep
// their numbers (decimal point) and the lab setting "lang" round-trips.
#include "io/lab_settings.hpp"
#include "io/lessons.hpp"
#include "io/rrr_lessons.hpp"
#include "io/timeline.hpp"
#include "ui/app.hpp"
#include "ui/strings.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

using namespace fivebar;
using namespace fivebar::ui;

namespace {

const std::string kSource = FIVEBAR_SOURCE_DIR;

// Keys of a lesson's own texts: "lesson.<id>.title" (English: io/lessons.cpp, their one owner).
bool isLessonKey(const std::string& k) { return k.rfind("lesson.", 0) == 0 && std::count(k.begin(), k.end(), '.') == 2; }

// The printf conversions of a format, in order ("%.3f %s %%" → "f s").
std::string conversions(const std::string& s) {
  static const std::regex conv("%[-+ #0]*[0-9*]*(\\.[0-9*]+)?(hh|h|ll|l|z|j|t|L)?([diouxXeEfFgGaAcsp%])");
  std::string out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), conv); it != std::sregex_iterator(); ++it)
    if ((*it)[3] != "%") out += (*it)[0].str().back() + std::string((*it)[2]) + " ";
  return out;
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The C++ sources under src/ and include/ and the page's scripts (web/*.js), with adjacent string literals joined ("ab" "cd" → "abcd").
std::string allSources() {
  std::string all;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kSource + "/src")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".cpp" || ext == ".hpp") all += readAll(e.path()) + "\n";
  }
  for (const auto& e : std::filesystem::recursive_directory_iterator(kSource + "/include"))
    all += readAll(e.path()) + "\n";
  // The page's scripts give reasons the UI shows as messages too (fileio.js: why it cannot record).
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/web"))
    if (e.path().extension() == ".js") all += readAll(e.path()) + "\n";
  return std::regex_replace(all, std::regex("\"\\s*\n\\s*\""), "");
}

struct LanguageGuard {  // every test leaves the lab in English
  ~LanguageGuard() { setLanguage("en"); }
};

}  // namespace

TEST_CASE("strings: English and Spanish are in the table — English first") {
  const std::vector<std::string> codes = languageCodes();
  REQUIRE(codes.size() >= 2);
  CHECK(codes.front() == "en");
  CHECK(std::find(codes.begin(), codes.end(), "es") != codes.end());
  CHECK(languageName("es") == "Español");
  CHECK(languageKeys("en").size() > 300);
}

TEST_CASE("strings: every language has every key of English and no other — none empty") {
  const std::vector<std::string> en = languageKeys("en");
  const std::set<std::string> enSet(en.begin(), en.end());
  for (const std::string& code : languageCodes()) {
    INFO("language " << code);
    for (const std::string& k : en) {
      INFO("key " << k);
      const char* t = lookup(code, k.c_str());
      REQUIRE(t != nullptr);
      CHECK(std::string(t).size() > 0);
    }
    for (const std::string& k : languageKeys(code)) {
      INFO("key " << k);
      CHECK((enSet.count(k) == 1 || (code != "en" && isLessonKey(k))));
    }
  }
}

TEST_CASE("strings: each key has the same printf conversions in every language") {
  for (const std::string& k : languageKeys("en")) {
    const std::string want = conversions(lookup("en", k.c_str()));
    for (const std::string& code : languageCodes()) {
      const char* t = lookup(code, k.c_str());
      if (!t) continue;  // the test above names it
      INFO("language " << code << ", key " << k << ": " << t);
      CHECK(conversions(t) == want);
    }
  }
}

TEST_CASE("strings: every lesson has its title, text and watch in every language") {
  LanguageGuard guard;
  for (const std::string& code : languageCodes()) {
    REQUIRE(setLanguage(code));
    for (const Lesson* lp : allLessons())  // both robots' (the 3-RRR's: rrr_lessons.hpp)
      for (const char* field : {"title", "text", "watch"}) {
        const Lesson& l = *lp;
        INFO("language " << code << ", lesson " << l.id << "." << field);
        const std::string key = "lesson." + l.id + "." + field;
        if (code == "en") {  // English is the catalogue's own text
          CHECK(lookup("en", key.c_str()) == nullptr);
          const std::string own = std::string(field) == "title" ? l.title : std::string(field) == "text" ? l.text : l.watch;
          CHECK(lessonText(l, field) == own);
        } else {
          REQUIRE(lookup(code, key.c_str()) != nullptr);
          CHECK(lessonText(l, field) == lookup(code, key.c_str()));
        }
      }
  }
}

TEST_CASE("strings: every key the UI sources name is in the English table") {
  static const std::regex key(
      "\"((panel|tab|class|word|opt|btn|mech|joint|legend|help|welcome|prop|kin|design|dyn|ctrl|sp|sps|force|"
      "jac|lesson|lessons|edit|file|plots|map|status|msg|rec|rrr|a11y)\\.[A-Za-z0-9_]+)\"");
  // Widget names of the state JSON (mark("tab.Design"), widgets_["legend.joint"], the names in
  // clippedWhere_) are not keys.
  static const std::regex widgetNames("(mark|clippedWhere_\\.push_back|coveredWhere_\\.push_back)\\([^;]*\\);|widgets_\\[[^\\]]*\\]");
  int named = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/src/ui")) {
    const std::string text = std::regex_replace(readAll(e.path()), widgetNames, "");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), key); it != std::sregex_iterator(); ++it) {
      const std::string k = (*it)[1];
      ++named;
      INFO(e.path().filename().string() << " names " << k);
      CHECK(lookup("en", k.c_str()) != nullptr);
    }
  }
  CHECK(named > 150);
}

TEST_CASE("strings: every English message phrase still occurs in the sources") {
  const std::string src = allSources();
  int phrases = 0;
  for (const std::string& k : languageKeys("en")) {
    if (k.rfind("msg.", 0) != 0) continue;
    ++phrases;
    INFO(k << ": '" << lookup("en", k.c_str()) << "'");
    CHECK(src.find(lookup("en", k.c_str())) != std::string::npos);
  }
  CHECK(phrases > 100);
}

TEST_CASE("strings: every edit name the session and the UI give undo is translated") {
  // The names given to Session::edit and its 3-RRR and load variants, as string literals
  static const std::regex named(
      "(\\bedit|rrrLiveEdit|rrrSetStart|rrrApplyDrag\\(r, (true|false),|\\bload\\([a-z.]+,|loadScenarioText\\(text,)\\s*\\(?\"([^\"]+)\"");
  std::set<std::string> translated;
  for (const char* prefix : {"msg.", "editname."})
    for (const std::string& k : languageKeys("en"))
      if (k.rfind(prefix, 0) == 0) translated.insert(lookup("en", k.c_str()));
  int names = 0;
  for (const char* dir : {"/src/session", "/src/ui"})
    for (const auto& e : std::filesystem::directory_iterator(kSource + dir)) {
      if (e.path().extension() != ".cpp") continue;  // the calls, not the headers' comments
      const std::string text = readAll(e.path());
      for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[3];
        ++names;
        INFO(e.path().filename().string() << " names an edit '" << name << "'");
        CHECK(translated.count(name) == 1);
      }
    }
  CHECK(names >= 20);
}

TEST_CASE("strings: Spanish messages and checks are translated — numbers keep the decimal point") {
  LanguageGuard guard;
  REQUIRE(setLanguage("es-ES"));
  CHECK(language() == "es");
  CHECK(trText("det A = 0: the robot is at a parallel singularity (det A = 1.25·10⁻⁹ m², φ = 1.3508 rad)") ==
        "det A = 0: el robot está en una singularidad paralela (det A = 1.25·10⁻⁹ m², φ = 1.3508 rad)");
  CHECK(trText("design not applied: l2 = 0.001 m is shorter than the minimum 0.01 m") ==
        "diseño no aplicado: l2 = 0.001 m es menor que el mínimo 0.01 m");
  CHECK(trText("unknown words stay 3.5") == "unknown words stay 3.5");
  CHECK(std::string(tr("tab.kinematics")) == "Cinemática");
  CHECK(trLabel("btn.fit", "fit") == "Encuadrar###fit");
  // The 3-RRR's messages (session, core) and the browser's reason why it cannot record.
  CHECK(trText("drag stopped at the edge: stopped at the workspace boundary: leg 2 cannot reach: |C2 - A2| = 0.3512 m > "
               "l1 + l2 = 0.35 m") ==
        "arrastre detenido en el borde: detenido en el borde del espacio de trabajo: pata 2 no alcanza: |C2 - A2| = "
        "0.3512 m > l1 + l2 = 0.35 m");
  CHECK(trText("cannot record: this browser cannot record video (no MediaRecorder)") ==
        "no se puede grabar: este navegador no puede grabar vídeo (no tiene MediaRecorder)");
  CHECK(trText("undone: rotate platform") == "deshecho: girar la plataforma");
  // one-word edit names, only where the session names an edit
  CHECK(trText("undone: design — paused at t = 1.250 s") == "deshecho: diseño — en pausa en t = 1.250 s");
  CHECK(trText("redone: L") == "rehecho: L");
  CHECK(trText("redone: setpoint — paused at t = 0.000 s") == "rehecho: consigna — en pausa en t = 0.000 s");
  CHECK(trText("undone: load fig3.json") == "deshecho: cargar fig3.json");
  CHECK(trText("undone: load scenario") == "deshecho: cargar escenario");
  CHECK(trText("undone: designs") == "deshecho: designs");  // a whole name only
  REQUIRE(setLanguage("EN"));
  CHECK(trText("nothing to undo") == "nothing to undo");
  CHECK_FALSE(setLanguage("xx"));
  CHECK(language() == "en");
  CHECK(std::string(tr("no.such.key")) == "no.such.key");
}

TEST_CASE("strings: the lab setting lang round-trips — a bad code is ignored with a reason") {
  LabSettings s;
  s.lang = "es";
  std::vector<std::string> ignored;
  CHECK(readLabSettings(writeLabSettings(s), ignored) == s);
  CHECK(ignored.empty());
  const LabSettings bad = readLabSettings(R"({"lang": "Spanish!"})", ignored);
  CHECK_FALSE(bad.lang.has_value());
  REQUIRE(ignored.size() == 1);
  CHECK(ignored[0] == "lab.lang ignored (unknown or invalid)");
}

TEST_CASE("strings: the 3-RRR lessons' live checks read in Spanish - no English word left") {
  LanguageGuard guard;
  // Every shape of check text each lesson shows on its own run (before the force, while the
  // robot is disturbed, at the end), with the units lesson at three L.
  std::set<std::string> texts;
  for (const Lesson& l : rrrLessons()) {
    RrrLessonWatch w(l);
    if (l.kinematic) {
      const rrr::Model m = rrrModel(l.scenario.rrr);
      rrr::State s;
      std::size_t next = 0;
      REQUIRE(rrrStartState(l.scenario.rrr, s, next).ok);
      for (double L : {0.0, kRrrUnitsShortL, 0.2}) texts.insert(w.update(m, s, nullptr, L).text);
      continue;
    }
    const Check c = runRrrScenario(l.scenario.rrr, [&](const rrr::Model& m, const rrr::State& s) {
      const LessonCheck k = w.update(m, s);
      const double ms = std::round(s.t * 100.0);
      if (static_cast<long>(ms) % 100 == 0) texts.insert(k.text);  // once a simulated second
    });
    REQUIRE(c.ok);
  }
  REQUIRE(texts.size() > 8);
  static const std::regex english(
      "\\b(the|not|yet|force|comes|need|growing|keeps|over|last|reached|balances|balanced|can|this|wrench|"
      "setpoint|torque|distance|looks|near|every|tried|below|depending|changed|three|all|is|at|of|on|and|with|"
      "from|judged|growth|in)\\b");
  REQUIRE(setLanguage("es"));
  for (const std::string& t : texts) {
    const std::string es = trText(t);
    INFO(t << "\n→ " << es);
    CHECK_FALSE(std::regex_search(es, english));
  }
  WARN("3-RRR checks translated: " << texts.size());
}
