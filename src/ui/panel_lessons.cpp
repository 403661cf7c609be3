// Lessons (the paper's experiments in one click, with a live check), and the lab as a
// file, a link, a CSV and a picture. Files and links go through PlatformServices.
#include "io/csv.hpp"
#include "io/permalink.hpp"
#include "ui/app.hpp"

#include <imgui.h>

#include <cmath>

namespace fivebar::ui {

namespace {
std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
std::string withExtension(const std::string& path, const char* ext) {
  const std::string base = baseName(path);
  const std::size_t dot = base.find_last_of('.');
  return (dot == std::string::npos ? base : base.substr(0, dot)) + ext;
}
}  // namespace

std::string App::exportName(const char* ext) const { return withExtension(filePath_, ext); }

Scenario App::currentScenario() const { return lab_.save(displaySettings()); }

std::string App::currentScenarioJson() const { return serialiseScenario(currentScenario()); }

bool App::openFileText(const std::string& name, const std::string& text, const std::string& error) {
  if (!error.empty()) {
    lab_.post(name + ": " + error, Severity::Error);
    return false;
  }
  if (!loadScenarioText(text, "load " + name)) return false;
  lab_.post("loaded " + name);
  return true;
}

bool App::openLink(const std::string& fragment) {
  const PermalinkDecode d = decodePermalink(fragment);
  if (d.empty) return true;
  if (!d.ok) {
    lab_.post("link not opened: " + d.message + " (the lab keeps its state)", Severity::Error);
    return false;
  }
  LabSettings display;
  if (!lab_.load(d.scenario, "open link", &display)) return false;
  showLoaded(d.scenario, display);
  lab_.post("opened the link");
  return true;
}

bool App::loadLesson(const std::string& id) {
  const Lesson* l = findLesson(id);
  if (!l) {
    lab_.post("no lesson '" + id + "'", Severity::Error);
    return false;
  }
  std::vector<std::string> ignored;
  const LabSettings display = readLabSettings(l->scenario.lab, ignored);
  if (!lab_.startLesson(id)) return false;
  showLoaded(l->scenario, display);
  return true;
}

std::string App::csvText() const {
  std::string out = kCsvHeader;
  out += '\n';
  const Ring<Outputs>& r = lab_.samples();
  CsvRowWriter rows;
  for (std::size_t i = 0; i < r.size(); ++i) rows.append(out, r[i]);
  return out;
}

void App::drawLessonBanner() {
  const Lesson* l = lab_.lesson();
  if (!l) return;
  const Palette& pal = palette(opt_.theme);
  const bool attached = lab_.lessonAttached();
  const LessonCheck& check = lab_.lessonCheck();
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImGui::ColorConvertU32ToFloat4((pal.canvas & 0x00FFFFFFu) | 0xFF000000u));
  ImGui::BeginChild("##lesson", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 3.2f), true);
  ImGui::TextUnformatted(l->title.c_str());
  if (attached) {
    const ImU32 col = check.holds ? pal.ok : pal.warning;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(col), "%s %s", check.holds ? "✓" : "…", check.text.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Computed live from the simulation, not scripted");
  } else {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.warning), "%s", kLessonDetachedNote);
  }
  mark("lesson.check");
  if (ImGui::SmallButton("Restart lesson")) loadLesson(l->id);
  mark("lesson.restart");
  ImGui::SameLine();
  if (ImGui::SmallButton("Close lesson")) lab_.closeLesson();
  mark("lesson.close");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Removes the lesson's timeline (events after t = 0) and its check");
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

void App::drawLessonsTab() {
  ImGui::TextWrapped("Each lesson loads a full scenario — robot, controller, setpoints and forces on a "
                     "timeline — and says what to watch; the check above turns true when it happens.");
  for (const Lesson& l : lessons()) {
    const bool active = lab_.lesson() && lab_.lesson()->id == l.id;
    if (ImGui::Selectable(l.title.c_str(), active || selectedLesson_ == l.id)) selectedLesson_ = l.id;
    mark("lesson." + l.id);
    if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) loadLesson(l.id);
  }
  const Lesson* sel = findLesson(selectedLesson_);
  if (!sel) return;
  ImGui::Separator();
  ImGui::TextWrapped("%s", sel->text.c_str());
  ImGui::TextWrapped("Watch: %s", sel->watch.c_str());
  if (ImGui::Button("Start this lesson")) loadLesson(sel->id);
  mark("lesson.start");
  drawRecordLessonRow(sel->id);  // issue 17
}

void App::drawFileSection() {
  ImGui::BeginDisabled(lab_.undoCount() == 0);
  if (ImGui::SmallButton("Undo")) lab_.undo();
  ImGui::EndDisabled();
  mark("edit.undo");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Undo the last edit (Ctrl+Z)");
  ImGui::SameLine();
  ImGui::BeginDisabled(lab_.redoCount() == 0);
  if (ImGui::SmallButton("Redo")) lab_.redo();
  ImGui::EndDisabled();
  mark("edit.redo");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Redo (Ctrl+Shift+Z or Ctrl+Y)");
  // The exports (time series, picture, vector figure) on the Undo row: the file row below is
  // full at 1280 px. issue 17: SVG (plain English text: the string table comes at the merge).
  ImGui::BeginDisabled(services_ == nullptr);
  ImGui::SameLine(0.0f, ImGui::GetFontSize() * 1.5f);
  ImGui::TextDisabled("export");
  ImGui::SameLine();
  if (ImGui::SmallButton("CSV")) {
    const std::string where = services_->saveText(withExtension(filePath_, ".csv"), "text/csv", csvText());
    lab_.post(where.empty() ? "could not export the CSV" : "time series exported: " + where,
              where.empty() ? Severity::Error : Severity::Info);
  }
  mark("file.csv");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The recorded time series, same columns as the command line");
  ImGui::SameLine();
  if (ImGui::SmallButton("PNG")) services_->requestPng(withExtension(filePath_, ".png"));
  mark("file.png");
  ImGui::SameLine();
  if (ImGui::SmallButton("SVG")) requestSvg(kAllFigurePanels, true, withExtension(filePath_, ".svg"));
  mark("file.svg");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The mechanism, joint and plot panels as one vector figure (SVG, light print colours) "
                      "for slides and handouts");
  ImGui::EndDisabled();
  drawRecordButton();  // issue 17
  // The file row below on a line of its own: it already fills a narrow panel.
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9);
  ImGui::InputText("##path", filePath_, sizeof filePath_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("File name (in the browser) or path (desktop) for Save, Load and exports");
  ImGui::BeginDisabled(services_ == nullptr);
  ImGui::SameLine();
  if (ImGui::SmallButton("Save")) {
    const std::string where = services_->saveText(withExtension(filePath_, ".json"), "application/json", currentScenarioJson());
    lab_.post(where.empty() ? "could not save the scenario" : "scenario saved: " + where,
              where.empty() ? Severity::Error : Severity::Info);
  }
  mark("file.save");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Save the whole lab as a scenario file (the command line runs it too)");
  ImGui::SameLine();
  if (ImGui::SmallButton("Load")) services_->requestOpenFile(filePath_);
  mark("file.load");
  ImGui::SameLine();
  if (ImGui::SmallButton("Link")) {
    const Scenario s = currentScenario();
    const std::string fragment = encodePermalink(s);
    if (!permalinkFits(fragment)) {
      lab_.post("the lab state is too large for a link: save a file instead", Severity::Error);
    } else {
      services_->showLink(fragment);
      const bool copied = services_->copyText(services_->linkFor(fragment));
      lab_.post(copied ? "link copied: the address bar holds it too" : "link in the address bar (copy it from there)");
    }
  }
  mark("file.link");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Copy a link that restores this exact lab state");
  ImGui::EndDisabled();
  drawRecordProgress();  // issue 17
}

}  // namespace fivebar::ui
