// The string table (strings.hpp): src/ui/lang/*.json, embedded by scripts/embed_languages.py as
// one byte string of rows (key, then a text per language), read once, on first use.
#include "ui/strings.hpp"

#include "fivebar/small_sort.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <string_view>
#include <utility>

namespace fivebar::ui {

extern const char kLanguageTable[];
extern const std::size_t kLanguageTableSize;

namespace {

using PhraseList = std::vector<std::pair<std::string, std::string>>;

struct Table {
  std::string code, name;
  std::map<std::string, std::string> text;
  // The "msg.*" entries as (English phrase, this language's phrase), longest English first.
  PhraseList phrases;
  // The "editname.*" entries (the session's one-word edit names: "design", "L", "load "), the
  // same way; replaced only right after "undone: " or "redone: ", where the session puts an
  // edit's name (as phrases anywhere, "L" or "mode" would hit inside other messages). Names of
  // several words ("drag θ", "assembly mode") are "msg.*" phrases.
  PhraseList editNames;
};

struct Tables {
  std::vector<Table> all;  // "en" first
  const Table* en = nullptr;
  const Table* current = nullptr;
  std::string currentCode = "en";
  std::vector<std::string> editNamePrefixes;  // English "undone: ", "redone: "
};

void addPhrases(const Table& en, Table& tab, const char* prefix, PhraseList& out) {
  for (const auto& [key, english] : en.text) {
    if (key.rfind(prefix, 0) != 0 || english.empty()) continue;
    const auto it = tab.text.find(key);
    out.emplace_back(english, it != tab.text.end() ? it->second : english);
  }
  smallSort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
}

// The table's fields, one after the other (each ends with 0x1F; a text a language lacks is 0x1E).
class Fields {
 public:
  Fields() : p_(kLanguageTable), end_(kLanguageTable + kLanguageTableSize) {}
  bool done() const { return p_ >= end_; }
  std::string_view next() {
    const char* start = p_;
    while (p_ < end_ && *p_ != '\x1f') ++p_;
    const std::string_view f(start, static_cast<std::size_t>(p_ - start));
    if (p_ < end_) ++p_;
    return f;
  }

 private:
  const char* p_;
  const char* end_;
};

Tables build() {
  Tables t;
  Fields fields;
  for (std::string_view code = fields.next(); !code.empty(); code = fields.next()) {
    Table tab;
    tab.code = std::string(code);
    t.all.push_back(std::move(tab));
  }
  while (!fields.done()) {
    const std::string key(fields.next());
    for (Table& tab : t.all) {
      const std::string_view text = fields.next();
      if (text != "\x1e") tab.text[key] = std::string(text);
    }
  }
  for (Table& tab : t.all) tab.name = tab.text.count("_name") ? tab.text["_name"] : tab.code;
  smallSort(t.all.begin(), t.all.end(), [](const Table& a, const Table& b) {
    return (a.code == "en") > (b.code == "en");
  });
  if (t.all.empty() || t.all.front().code != "en") t.all.insert(t.all.begin(), Table{"en", "English", {}, {}, {}});
  t.en = &t.all.front();
  for (Table& tab : t.all) {
    addPhrases(*t.en, tab, "msg.", tab.phrases);
    addPhrases(*t.en, tab, "editname.", tab.editNames);
  }
  for (const char* key : {"msg.undone", "msg.redone"}) {
    const auto it = t.en->text.find(key);
    if (it != t.en->text.end() && !it->second.empty()) t.editNamePrefixes.push_back(it->second);
  }
  t.current = t.en;
  return t;
}

Tables& tables() {
  static Tables t = build();
  return t;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const Table* find(const std::string& code) {
  for (const Table& tab : tables().all)
    if (tab.code == code) return &tab;
  return nullptr;
}

}  // namespace

const char* lookup(const std::string& code, const char* key) {
  const Table* tab = find(code);
  if (!tab) return nullptr;
  const auto it = tab->text.find(key);
  return it == tab->text.end() ? nullptr : it->second.c_str();
}

const char* tr(const char* key) {
  const Tables& t = tables();
  auto it = t.current->text.find(key);
  if (it != t.current->text.end()) return it->second.c_str();
  it = t.en->text.find(key);
  return it != t.en->text.end() ? it->second.c_str() : key;
}

std::string trLabel(const char* key, const char* id) { return std::string(tr(key)) + "###" + id; }

namespace {

// The longest edit name at english[i] that ends there as a word (at the end, before a space,
// or itself ending in one): appended translated; i moves past it.
void translateEditName(const Table& cur, const std::string& english, std::size_t& i, std::string& out) {
  for (const auto& [from, to] : cur.editNames) {
    if (english.compare(i, from.size(), from) != 0) continue;
    const std::size_t end = i + from.size();
    if (end < english.size() && english[end] != ' ' && from.back() != ' ') continue;
    out += to;
    i = end;
    return;
  }
}

}  // namespace

std::string trText(const std::string& english) {
  const Tables& t = tables();
  const Table& cur = *t.current;
  if (cur.code == "en" || english.empty()) return english;
  std::string out;
  out.reserve(english.size() + english.size() / 4);
  std::size_t i = 0;
  while (i < english.size()) {
    bool hit = false;
    for (const auto& [from, to] : cur.phrases) {
      if (english.compare(i, from.size(), from) == 0) {
        out += to;
        i += from.size();
        hit = true;
        if (std::find(t.editNamePrefixes.begin(), t.editNamePrefixes.end(), from) != t.editNamePrefixes.end())
          translateEditName(cur, english, i, out);
        break;
      }
    }
    if (!hit) out += english[i++];
  }
  return out;
}

std::string matchLanguage(const std::string& code) {
  std::string c = lower(code);
  const std::size_t cut = c.find_first_of("-_");
  if (cut != std::string::npos) c.resize(cut);
  return find(c) ? c : std::string();
}

bool setLanguage(const std::string& code) {
  const std::string c = matchLanguage(code);
  if (c.empty()) return false;
  tables().current = find(c);
  tables().currentCode = c;
  return true;
}

const std::string& language() { return tables().currentCode; }

std::vector<std::string> languageCodes() {
  std::vector<std::string> v;
  for (const Table& tab : tables().all) v.push_back(tab.code);
  return v;
}

std::string languageName(const std::string& code) {
  const Table* tab = find(code);
  return tab ? tab->name : code;
}

std::vector<std::string> languageKeys(const std::string& code) {
  std::vector<std::string> v;
  if (const Table* tab = find(code))
    for (const auto& kv : tab->text) v.push_back(kv.first);
  return v;
}

}  // namespace fivebar::ui
