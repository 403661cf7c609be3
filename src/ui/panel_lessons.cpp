// Lessons (the paper's experiments in one click, with a live check), and the lab as a
// file, a link, a CSV and a picture. Files and links go through PlatformServices.
#include "io/csv.hpp"
#include "io/permalink.hpp"
#include "ui/app.hpp"

#include <imgui.h>
#include <nlohmann/json.hpp>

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

std::string App::labJson() const {
  nlohmann::json j;
  j["mode"] = modeName(lab_.mode());
  j["tab"] = tabName(tab_);
  j["degrees"] = opt_.degrees;
  j["theme"] = opt_.theme == ThemeKind::Dark ? "dark" : "light";
  j["speed"] = lab_.speed();
  j["show_plots"] = opt_.showPlots;
  j["show_ellipses"] = opt_.showEllipses;
  j["show_loci"] = opt_.showLoci;
  j["show_workspace"] = opt_.showWorkspace;
  j["views"] = {{"mechanism", {{"center", {mechView_.center.x(), mechView_.center.y()}}, {"ppu", mechView_.pixelsPerUnit}}},
                {"joint", {{"center", {jointView_.center.x(), jointView_.center.y()}}, {"ppu", jointView_.pixelsPerUnit}}}};
  if (lessonWatch_.lesson()) j["lesson"] = lessonWatch_.lesson()->id;
  return j.dump();
}

Scenario App::currentScenario() const {
  Scenario s;
  s.model = lab_.model();
  s.model.design = lab_.design();
  InitialState& in = s.initial;
  // The variables the student sets are stored exactly: θ in forward mode, P in inverse
  // mode (the others are recomputed by the same kinematics, hence identical on load).
  const Branch& b = lab_.branch();
  auto nonZero = [](Sign g) { return g == Sign::Zero ? Sign::Plus : g; };
  const double twoPiTurns = std::floor(lab_.pose().q.x() / kTwoPi) + std::floor(lab_.pose().q.y() / kTwoPi);
  if (lab_.mode() == KinematicsMode::Inverse && !lab_.simulationActive() && twoPiTurns == 0.0 &&
      lab_.poseLabels().working1 != Sign::Zero && lab_.poseLabels().working2 != Sign::Zero) {
    in.kind = InitialState::Kind::Point;
    in.p = lab_.pose().p;
    in.working1 = b.working1;
    in.working2 = b.working2;
  } else {
    in.kind = InitialState::Kind::Angles;
  }
  in.theta = lab_.pose().q;
  in.assembly = nonZero(b.assembly);
  in.omega = lab_.simulationActive() ? lab_.simOutputs().omega : Vec2::Zero();
  Event e;
  e.t = 0.0;
  e.hasSetpoint = true;
  e.setpoint = lab_.setpoint();
  e.hasForce = true;
  e.force = lab_.force();
  s.events.push_back(e);
  s.duration = 20.0;
  s.outputDt = 0.01;
  s.lab = labJson();
  return s;
}

std::string App::currentScenarioJson() const { return serialiseScenario(currentScenario()); }

bool App::openFileText(const std::string& name, const std::string& text, const std::string& error) {
  if (!error.empty()) {
    lab_.post(name + ": " + error, Severity::Error);
    return false;
  }
  if (!loadScenarioText(text)) return false;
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
  if (!loadScenarioText(serialiseScenario(d.scenario))) return false;
  lab_.post("opened the link");
  return true;
}

bool App::loadLesson(const std::string& id) {
  const Lesson* l = findLesson(id);
  if (!l) {
    lab_.post("no lesson '" + id + "'", Severity::Error);
    return false;
  }
  if (!loadScenarioText(serialiseScenario(l->scenario))) return false;
  lessonWatch_ = LessonWatch(*l);
  lessonCheck_ = lessonWatch_.update(lab_.model(), lab_.simState(), &lab_.pose());
  selectedLesson_ = l->id;
  lab_.post("lesson: " + l->title);
  return true;
}

std::string App::csvText() const {
  std::string out = kCsvHeader;
  out += '\n';
  const Ring<Outputs>& r = lab_.samples();
  for (std::size_t i = 0; i < r.size(); ++i) appendCsvRow(out, r[i]);
  return out;
}

void App::drawLessonBanner() {
  const Lesson* l = lessonWatch_.lesson();
  if (!l) return;
  const Palette& pal = palette(opt_.theme);
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImGui::ColorConvertU32ToFloat4((pal.canvas & 0x00FFFFFFu) | 0xFF000000u));
  ImGui::BeginChild("##lesson", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 3.2f), true);
  ImGui::TextUnformatted(l->title.c_str());
  const ImU32 col = lessonCheck_.holds ? pal.ok : pal.warning;
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(col), "%s %s", lessonCheck_.holds ? "✓" : "…",
                     lessonCheck_.text.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Computed live from the simulation, not scripted");
  if (ImGui::SmallButton("Restart lesson")) loadLesson(l->id);
  mark("lesson.restart");
  ImGui::SameLine();
  if (ImGui::SmallButton("Close lesson")) { lessonWatch_ = LessonWatch(); lessonCheck_ = LessonCheck{}; }
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

void App::drawLessonsTab() {
  ImGui::TextWrapped("Each lesson loads a full scenario — robot, controller, setpoints and forces on a "
                     "timeline — and says what to watch; the check above turns true when it happens.");
  for (const Lesson& l : lessons()) {
    const bool active = lessonWatch_.lesson() && lessonWatch_.lesson()->id == l.id;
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
}

void App::drawFileSection() {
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
  ImGui::EndDisabled();
}

}  // namespace fivebar::ui
