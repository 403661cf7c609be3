// Lessons (the paper's experiments in one click, with a live check), and the lab as a
// file, a link, a CSV and a picture. Files and links go through PlatformServices.
#include "io/csv.hpp"
#include "io/permalink.hpp"
#include "io/rrr_lessons.hpp"
#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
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
  const Lesson* l = findAnyLesson(id);  // either robot's (rrr_lessons.hpp)
  if (!l) {
    lab_.post("no lesson '" + id + "'", Severity::Error);
    return false;
  }
  std::vector<std::string> ignored;
  const LabSettings display = readLabSettings(l->scenario.lab, ignored);
  if (!lab_.startLesson(id)) return false;
  showLoaded(l->scenario, display);
  spokenHolds_ = false;  // its check is said when it holds, even at once (rrr-d-units after a held check)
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
  // Wrapped title and check (never cut off): the box is as high as their measured lines.
  const std::string title = lessonText(*l, "title");
  const std::string checkLine =
      attached ? std::string(check.holds ? "✓ " : "… ") + trText(check.text) : trText(kLessonDetachedNote);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float wrapW = ImGui::GetContentRegionAvail().x - 2.0f * style.WindowPadding.x;
  const float boxH = ImGui::CalcTextSize(title.c_str(), nullptr, false, wrapW).y +
                     ImGui::CalcTextSize(checkLine.c_str(), nullptr, false, wrapW).y + ImGui::GetFrameHeight() +
                     2.0f * style.ItemSpacing.y + 2.0f * style.WindowPadding.y + 2.0f;
  ImGui::BeginChild("##lesson", ImVec2(0, boxH), true, ImGuiWindowFlags_NoScrollbar);
  textWrappedF("%s", title.c_str());
  if (attached) {
    const ImU32 col = check.holds ? pal.ok : pal.warning;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(col));
    textWrappedF("%s", checkLine.c_str());
    ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("lesson.live_tip"));
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(pal.warning));
    textWrappedF("%s", checkLine.c_str());
    ImGui::PopStyleColor();
  }
  mark("lesson.check");
  if (smallButton(trLabel("lesson.restart", "restart").c_str())) loadLesson(l->id);
  mark("lesson.restart");
  sameLineIfFits(smallButtonWidth(tr("lesson.close")));
  if (smallButton(trLabel("lesson.close", "close").c_str())) lab_.closeLesson();
  mark("lesson.close");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("lesson.close_tip"));
  countOverflow();
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

// Both robots' lessons (io: lessons(), rrrLessons()), the robot shown first, each group under
// its robot's name; a lesson of the other robot switches the robot when it starts (its file
// holds the robot, as a loaded scenario does).
void App::drawLessonsTab() {
  textWrappedF("%s", tr("lessons.intro"));
  const Robot shown = lab_.robot();
  bool picked = false;  // a lesson chosen this frame: its text and buttons are scrolled into view
  for (const Robot group : {shown, shown == Robot::Rrr ? Robot::FiveBar : Robot::Rrr}) {
    ImGui::Spacing();
    textWrappedDisabledF("%s", tr(group == Robot::Rrr ? "lessons.robot_rrr" : "lessons.robot_fivebar"));
    for (const Lesson* lp : allLessons()) {
      const Lesson& l = *lp;
      if (l.scenario.robot != group) continue;
      const bool active = lab_.lesson() && lab_.lesson()->id == l.id;
      // A wrapped title: the selectable spans the lines it takes.
      const std::string title = lessonText(l, "title");
      const float wrapW = ImGui::GetContentRegionAvail().x;
      const float textH = ImGui::CalcTextSize(title.c_str(), nullptr, false, wrapW).y;
      const ImVec2 size(0.0f, std::max(textH, minItemHeight()));  // finger-sized on a touch screen
      ImGui::PushID(l.id.c_str());
      const ImVec2 at(ImGui::GetCursorScreenPos().x, ImGui::GetCursorScreenPos().y + 0.5f * (size.y - textH));
      if (ImGui::Selectable("##title", active || selectedLesson_ == l.id, 0, size)) {
        picked = selectedLesson_ != l.id;
        selectedLesson_ = l.id;
      }
      ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at,
                                          ImGui::GetColorU32(ImGuiCol_Text), title.c_str(), nullptr, wrapW);
      ImGui::PopID();
      mark("lesson." + l.id);
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) loadLesson(l.id);
    }
  }
  const Lesson* sel = findAnyLesson(selectedLesson_);
  if (!sel) return;
  ImGui::Separator();
  textWrappedF("%s", lessonText(*sel, "text").c_str());
  textWrappedF(tr("lessons.watch"), lessonText(*sel, "watch").c_str());
  if (sel->scenario.robot != shown)
    textWrappedDisabledF("%s", tr(sel->scenario.robot == Robot::Rrr ? "lessons.robot_switch_rrr" : "lessons.robot_switch_fivebar"));
  if (ImGui::Button(trLabel("lessons.start", "lesson_start").c_str())) loadLesson(sel->id);
  mark("lesson.start");
  drawRecordLessonRow(sel->id);  // issue 17
  if (picked) ImGui::SetScrollHereY(1.0f);  // a long list (both robots' lessons) on a short panel
}

void App::drawUndoRedo() {
  ImGui::BeginDisabled(lab_.undoCount() == 0);
  if (smallButton(trLabel("edit.undo", "undo").c_str())) lab_.undo();
  ImGui::EndDisabled();
  mark("edit.undo");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tr("edit.undo_tip"));
  ImGui::SameLine();
  ImGui::BeginDisabled(lab_.redoCount() == 0);
  if (smallButton(trLabel("edit.redo", "redo").c_str())) lab_.redo();
  ImGui::EndDisabled();
  mark("edit.redo");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tr("edit.redo_tip"));
}

bool App::drawExportsAndFile(bool besideUndo) {
  bool acted = false;
  // The exports (time series, picture, vector figure, video) on the Undo row: the file row below
  // is full at 1280 px. Each goes to the next line when the panel is too narrow for it.
  ImGui::BeginDisabled(services_ == nullptr);
  const float gap = ImGui::GetFontSize() * 1.5f;
  if (besideUndo && ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + gap + ImGui::CalcTextSize(tr("file.export")).x <=
      ImGui::GetWindowContentRegionMax().x)
    ImGui::SameLine(0.0f, gap);
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s", tr("file.export"));
  sameLineIfFits(smallButtonWidth("CSV"));
  if (smallButton("CSV") && services_) {  // disabled without one; a nav press too
    acted = true;
    const std::string where = services_->saveText(withExtension(filePath_, ".csv"), "text/csv", csvText());
    lab_.post(where.empty() ? "could not export the CSV" : "time series exported: " + where,
              where.empty() ? Severity::Error : Severity::Info);
  }
  mark("file.csv");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.csv_tip"));
  sameLineIfFits(smallButtonWidth("PNG"));
  if (smallButton("PNG") && services_) {
    acted = true;
    // In the touch menu, the picture is taken once the menu has closed (the next frame).
    if (menuOpen_) pngAfterMenu_ = withExtension(filePath_, ".png");
    else services_->requestPng(withExtension(filePath_, ".png"));
  }
  mark("file.png");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.png_tip"));
  sameLineIfFits(smallButtonWidth("SVG"));
  if (smallButton("SVG")) {
    acted = true;
    requestSvg(kAllFigurePanels, true, withExtension(filePath_, ".svg"));
  }
  mark("file.svg");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.svg_tip"));
  ImGui::EndDisabled();
  drawRecordButton();  // issue 17
  // The file row below on a line of its own: it already fills a narrow panel.
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9);
  ImGui::InputText("##path", filePath_, sizeof filePath_);
  mark("field.path");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.path_tip"));
  ImGui::BeginDisabled(services_ == nullptr);
  ImGui::SameLine();
  if (smallButton(trLabel("file.save", "save").c_str()) && services_) {
    acted = true;
    const std::string where = services_->saveText(withExtension(filePath_, ".json"), "application/json", currentScenarioJson());
    lab_.post(where.empty() ? "could not save the scenario" : "scenario saved: " + where,
              where.empty() ? Severity::Error : Severity::Info);
  }
  mark("file.save");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.save_tip"));
  sameLineIfFits(smallButtonWidth(tr("file.load")));
  if (smallButton(trLabel("file.load", "load").c_str()) && services_) {
    acted = true;
    services_->requestOpenFile(filePath_);
  }
  mark("file.load");
  sameLineIfFits(smallButtonWidth(tr("file.link")));
  if (smallButton(trLabel("file.link", "link").c_str()) && services_) {
    acted = true;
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
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("file.link_tip"));
  ImGui::EndDisabled();
  return acted;
}

}  // namespace fivebar::ui
