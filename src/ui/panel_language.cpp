// The language of the UI (issue 12): the menu in the control panel's top row, the choice at
// start (?lang=es beats the opened link's or file's "lab.lang", which beats the remembered
// menu choice, which beats navigator.language; English when none is in the table), and the
// shown names of tabs, classifications and lessons.
#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

namespace fivebar::ui {

namespace {
constexpr const char* kLanguageSetting = "lang";
}  // namespace

const char* tabLabel(Tab t, bool shortName) {
  static const char* const kKeys[kTabCount][2] = {
      {"tab.kinematics", "tab.kinematics_short"}, {"tab.design", "tab.design_short"},
      {"tab.dynamics", "tab.dynamics_short"},     {"tab.control", "tab.control_short"},
      {"tab.jacobian", "tab.jacobian_short"},     {"tab.lessons", "tab.lessons_short"}};
  return tr(kKeys[static_cast<int>(t)][shortName ? 1 : 0]);
}

const char* classificationText(SingularityKind k) {
  switch (k) {
    case SingularityKind::Regular: return tr("class.regular");
    case SingularityKind::Serial: return tr("class.serial");
    case SingularityKind::Parallel: return tr("class.parallel");
    case SingularityKind::Both: return tr("class.both");
  }
  return tr("class.regular");
}

std::string lessonText(const Lesson& l, const char* field) {
  const std::string key = "lesson." + l.id + "." + field;
  const char* t = tr(key.c_str());
  if (t != key) return t;  // tr() gives the key back when no language has it
  const std::string f = field;
  return f == "title" ? l.title : f == "text" ? l.text : l.watch;
}

void App::chooseStartLanguage() {
  languageChecked_ = true;
  const std::string url = services_->urlLanguage();
  if (!url.empty() && !setLanguage(url))
    lab_.post("?lang=" + url + " ignored (no such language)", Severity::Warning);
  if (url.empty() || matchLanguage(url).empty()) {
    if (!languageFromDocument_) {
      const std::string saved = services_->remembersSettings() ? services_->loadSetting(kLanguageSetting, "") : "";
      if (saved.empty() || !setLanguage(saved)) setLanguage(services_->systemLanguage());
    }
  }
  services_->showLanguage(language());
}

void App::drawLanguageMenu() {
  const std::string current = languageName(language());
  const float w = ImGui::CalcTextSize(current.c_str()).x + ImGui::GetFrameHeight() +
                  2.0f * ImGui::GetStyle().FramePadding.x;
  sameLineIfFits(w);
  ImGui::SetNextItemWidth(w);
  if (ImGui::BeginCombo("##language", current.c_str())) {
    for (const std::string& code : languageCodes()) {
      const bool sel = code == language();
      if (ImGui::Selectable(languageName(code).c_str(), sel) && !sel) {
        setLanguage(code);
        if (services_) {
          services_->saveSetting(kLanguageSetting, code);
          services_->showLanguage(code);
        }
      }
    }
    ImGui::EndCombo();
  }
  mark("options.language");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("opt.language_tip"));
}

}  // namespace fivebar::ui
