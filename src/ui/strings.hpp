// The string table: every text the UI shows, in every language of src/ui/lang/*.json (one file
// per language, named by its code: en.json, es.json; adding a language is one new file).
//
//   tr("tab.kinematics")        the text of a key in the current language (English when the
//                               language lacks it, the key itself when English does too)
//   trLabel("btn.fit", "fit")   "Ajustar###fit": an ImGui label whose id does not change with
//                               the language
//   trText(message)             a message or a lesson check built in English by the session and
//                               io (they know no languages): every English phrase of a "msg.*"
//                               key is replaced by its translation, longest first; numbers are
//                               untouched (the decimal point stays, as in the paper)
//
// Keys hold printf formats where the UI formats numbers ("%.3f"); every language has the same
// conversions in the same order (tests/unit/test_ui_strings.cpp).
#pragma once

#include <string>
#include <vector>

namespace fivebar::ui {

const char* tr(const char* key);
std::string trLabel(const char* key, const char* id);
std::string trText(const std::string& english);

// "en", "es", "es-ES", "ES_mx" → the language; false (nothing changes) when not in the table.
bool setLanguage(const std::string& code);
const std::string& language();           // "en" at start
std::string matchLanguage(const std::string& code);  // the table's code for it, or ""
std::vector<std::string> languageCodes();  // "en" first
std::string languageName(const std::string& code);  // its own name: "English", "Español"

// For tests: the keys of a language's file ("" = none such), and its text of a key.
std::vector<std::string> languageKeys(const std::string& code);
const char* lookup(const std::string& code, const char* key);  // nullptr when missing

}  // namespace fivebar::ui
