// App: the frame loop of the UI, layout and keyboard (the state JSON: state_json.cpp).
#include "ui/app.hpp"

#include "io/scenario.hpp"
#include "ui/fonts.hpp"
#include "ui/interaction.hpp"
#include "ui/keyboard_nav.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the current window's extent and the nav focus (issue 12)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

namespace fivebar::ui {

namespace {
constexpr const char* kWelcomeKey = "welcome";
const char* kTabNames[kTabCount] = {"Kinematics", "Design", "Dynamics", "Control", "Jacobian", "Lessons"};

}  // namespace

const char* tabName(Tab t) { return kTabNames[static_cast<int>(t)]; }

double FrameStats::percentile(double q) const {
  if (recentCpuMs.empty()) return 0.0;
  std::vector<double> v(recentCpuMs.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = recentCpuMs[i];
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

App::App() = default;

bool App::setScale(float s) {
  if (!(s >= 0.5f) || !(s <= 6.0f) || s == scale_) return false;
  const float old = scale_;
  scale_ = s;
  loadFonts(s);
  applyImGuiStyle(opt_.theme, s);
  if (old > 0.0f) {  // keep what the views show: zoom scales with the pixels
    mechView_.pixelsPerUnit *= s / old;
    jointView_.pixelsPerUnit *= s / old;
  }
  return true;
}

void App::setTouchScreen(bool on) { touch_ = on; }

std::array<float, 3> App::clearColor() const {
  const Palette& p = palette(opt_.theme);
  return {p.clear[0], p.clear[1], p.clear[2]};
}

void App::gesture(const Gesture& g) {
  if (gestures_.size() < 64 && std::isfinite(g.zoom) && g.zoom > 0.0 && std::isfinite(g.pan.x()) &&
      std::isfinite(g.pan.y()) && std::isfinite(g.centroid.x()) && std::isfinite(g.centroid.y()))
    gestures_.push_back(g);
}

void App::frame(double elapsedSeconds) {
  const auto t0 = std::chrono::steady_clock::now();
  IM_ASSERT(scale_ > 0.0f && "call App::setScale before the first ImGui::NewFrame");
  if (elapsedSeconds > 0.0 && std::isfinite(elapsedSeconds)) {
    const double fps = 1.0 / elapsedSeconds;
    stats_.fps = stats_.frames == 0 ? fps : 0.95 * stats_.fps + 0.05 * fps;
  }
  // Update, then draw: the simulation advances here, on its fixed step, before any panel.
  updatePlayback(elapsedSeconds);  // a lesson played to its end stops there exactly (issue 17)
  lab_.advance(elapsedSeconds);
  trackGesture();
  updateClassification();
  if (!welcomeChecked_ && services_) {  // first visit (web): the welcome card, until dismissed
    welcomeChecked_ = true;
    welcomeOpen_ = services_->remembersSettings() && services_->loadSetting(kWelcomeKey, "") != "dismissed";
  }
  if (!languageChecked_ && services_) chooseStartLanguage();
  if (pendingText_) {  // before the panels: the active field draws (and keeps) the proxy's text
    applyActiveText(*pendingText_);
    pendingText_.reset();
  }
  handleKeyboard();
  // Touch (issue 12): swipe, tap-and-hold; never while the finger drags a handle of a view.
  if (drag_ != Drag::None) touchPress_.tracking = false;
  else if (touch_) updateTouch(touchPress_, scale_, lab_.wallClock());
  widgets_.clear();
  widgetIds_.clear();
  clippedTexts_ = coveredMarkers_ = 0;
  clippedWhere_.clear();
  coveredWhere_.clear();
  for (LabelLayout& l : planeLabels_) l.clear();
  figure_.beginFrame(opt_.theme, SvgFont{ImGui::GetFontSize(), ImGui::GetFont()->Ascent *
                                         (ImGui::GetFontSize() / ImGui::GetFont()->FontSize)});
  layoutAndDraw();
  for (int i = 0; i < 2; ++i)
    if (planeLabels_[i].clipped) {
      clippedTexts_ += planeLabels_[i].clipped;
      clippedWhere_.push_back(i == 0 ? "labels.mechanism" : "labels.joint");
    }
  shownClippedWhere_ = clippedWhere_;
  shownCoveredWhere_ = coveredWhere_;
  shownClippedTexts_ = clippedTexts_;
  shownCoveredMarkers_ = coveredMarkers_;
  shownOverlappingLabels_ = planeLabels_[0].overlaps + planeLabels_[1].overlaps;
  shownOverlappingIn_.clear();
  if (planeLabels_[0].overlaps) shownOverlappingIn_.push_back("mechanism");
  if (planeLabels_[1].overlaps) shownOverlappingIn_.push_back("joint");
  if (std::string svg = figure_.endFrame("Five-Bar Lab"); !svg.empty()) {
    lastSvg_ = std::move(svg);
    if (!figure_.fileName().empty() && services_) {
      const std::string where = services_->saveText(figure_.fileName(), "image/svg+xml", lastSvg_);
      lab_.post(where.empty() ? "could not export the SVG" : "vector figure exported: " + where,
                where.empty() ? Severity::Error : Severity::Info);
    }
  }
  if (pendingViews_ && mechFitted_ && jointFitted_) {
    applyDisplay(*pendingViews_, true);  // views in a scenario need the panels' rectangles first
    pendingViews_.reset();
  }
  speakChanges();
  gestures_.clear();
  ++stats_.frames;
  stats_.lastFrameCpuMs = deterministic_ ? 0.0 :
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  stats_.recentCpuMs.push(stats_.lastFrameCpuMs);
}

void App::requestSvg(unsigned panels, bool print, const std::string& fileName) {
  figure_.arm(panels, print, fileName);
}

DrawSink* App::panelSink(FigurePanel p, const Rect& rect) {
  return figure_.sinkFor(p, ImGui::GetWindowDrawList(), rect);
}

void App::mark(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  widgets_[name] = Rect{Vec2(a.x, a.y), Vec2(b.x, b.y)};
  widgetIds_[ImGui::GetItemID()] = name;
}

// Screen readers (issue 12, part 5): the classification when it changes, a lesson check when
// it turns true, every refusal (error or warning) message, in the current language; and the
// state as text at most once a second (kDescribeEverySeconds of wall time).
void App::speakChanges() {
  constexpr double kDescribeEverySeconds = 1.0;
  std::string say;
  const bool rrrRobot = lab_.robot() == Robot::Rrr;
  const SingularityKind kind = rrrRobot ? lab_.rrrKinetostatics().h.kind : status_.kind;
  if (!spokenKind_ || *spokenKind_ != kind) {
    if (spokenKind_) say = classificationText(kind);
    spokenKind_ = kind;
  }
  const bool holds = lab_.lesson() && lab_.lessonAttached() && lab_.lessonCheck().holds;
  if (holds && !spokenHolds_) say += (say.empty() ? "" : ". ") + trText(lab_.lessonCheck().text);
  spokenHolds_ = holds;
  if (const Message* m = lab_.lastMessage(); m && m->wallTime != spokenMessageTime_) {
    if (m->severity != Severity::Info && spokenMessageTime_ >= 0.0) say += (say.empty() ? "" : ". ") + trText(m->text);
    spokenMessageTime_ = m->wallTime;
  }
  if (!say.empty()) {
    lastAnnouncement_ = say;
    if (services_) services_->announce(say);
  }
  const double now = lab_.wallClock();
  if (services_ && now - describedAt_ >= kDescribeEverySeconds) {
    describedAt_ = now;
    char buf[512];
    if (rrrRobot) {  // the 3-RRR: its inputs, its pose and its dets
      const rrr::Pose& rp = lab_.rrrPose();
      const rrr::Kinetostatics& rk = lab_.rrrKinetostatics();
      std::snprintf(buf, sizeof buf, tr("a11y.describe_rrr"),
                    tr(lab_.mode() == KinematicsMode::Forward ? "kin.forward" : "kin.inverse"), classificationText(kind),
                    rp.q(0), rp.q(1), rp.q(2), rp.x(0), rp.x(1), rp.x(2), rk.m.detA, rk.m.detB);
      services_->describeState(buf);
      return;
    }
    const Pose& p = lab_.pose();
    const Kinetostatics& k = lab_.kinetostatics();
    const Vec2 tau = lab_.simState().tau;
    std::snprintf(buf, sizeof buf, tr("a11y.describe"),
                  tr(lab_.mode() == KinematicsMode::Forward ? "kin.forward" : "kin.inverse"), classificationText(status_.kind),
                  p.q.x(), p.q.y(), p.p.x(), p.p.y(), k.m.detA, k.m.detB, tau.x(), tau.y());
    services_->describeState(buf);
  }
}

// A tooltip was drawn in the last frame (ImGui's tooltip windows are "##Tooltip_NN").
bool App::tooltipShown() const {
  if (!GImGui) return false;
  for (const ImGuiWindow* w : GImGui->Windows)
    if ((w->Flags & ImGuiWindowFlags_Tooltip) && w->Active) return true;
  return false;
}

App::TextField App::activeTextField() const {
  TextField f;
  const ImGuiContext* g = GImGui;
  if (!g || !g->ActiveId || g->InputTextState.ID != g->ActiveId) return f;
  f.id = g->ActiveId;
  const ImGuiInputTextState& st = g->InputTextState;
  f.text = st.InitialTextA.Size > 0 ? std::string(st.InitialTextA.Data) : std::string();
  // Number fields (InputDouble) start with a number: the phone shows its decimal keypad.
  char* end = nullptr;
  std::strtod(f.text.c_str(), &end);
  f.numeric = !f.text.empty() && end && *end == '\0';
  return f;
}

bool App::textFieldAt(const Vec2& p) const {
  for (const auto& [name, r] : widgets_)
    if (name.rfind("field.", 0) == 0 && r.contains(p)) return true;
  return false;
}

// The active field's text becomes `utf8` (cut to its buffer), the cursor at its end; ImGui
// copies it to the field's own buffer when it draws the field (imgui_widgets.cpp, InputTextEx).
void App::applyActiveText(const std::string& utf8) {
  ImGuiContext& g = *GImGui;
  if (!g.ActiveId || g.InputTextState.ID != g.ActiveId) return;
  ImGuiInputTextState& st = g.InputTextState;
  const int cap = std::max(1, st.BufCapacityA);
  std::string text = utf8.substr(0, static_cast<std::size_t>(cap - 1));
  const int n = ImTextCountCharsFromUtf8(text.c_str(), text.c_str() + text.size());
  if (st.TextW.Size < n + 1) st.TextW.resize(n + 1);
  st.CurLenW = ImTextStrFromUtf8(st.TextW.Data, st.TextW.Size, text.c_str(), text.c_str() + text.size());
  st.CurLenA = static_cast<int>(text.size());
  st.Stb.cursor = st.Stb.select_start = st.Stb.select_end = st.CurLenW;
  st.CursorAnimReset();
}

// An item that reaches past the right edge of its window's box is cut off there (the windows
// never scroll sideways): one count per window, measured from ImGui's own extent of the items.
void App::countOverflow() {
  const ImGuiWindow* w = ImGui::GetCurrentWindowRead();
  if (w && !w->ScrollbarX && w->DC.CursorMaxPos.x > w->WorkRect.Max.x + 1.0f) {
    ++clippedTexts_;
    clippedWhere_.push_back(w->Name);
  }
}

void App::countGridOverflow(int cells, const char* where) {
  if (cells <= 0) return;
  clippedTexts_ += cells;
  clippedWhere_.push_back(where);
}

// A window's title as its title bar can show it: the whole title when it fits the bar, else
// its name alone (the text before the title's first double space: "Espacio articular" of
// "Espacio articular  (θ1, θ2) [rad]"), the whole title then a tooltip of the bar (titleTooltip).
// A name that does not fit either is a clipped text. ImGui 1.86 clips a title at the bar's
// frame padding (RenderWindowTitleBarContents; the windows have no collapse or close button).
std::string App::fittedTitle(const char* key, const char* id, float windowWidth) {
  const std::string full = tr(key);
  const float room = windowWidth - 2.0f * ImGui::GetStyle().FramePadding.x;
  std::string shown = full;
  const std::size_t cut = full.find("  ");
  if (ImGui::CalcTextSize(full.c_str()).x > room && cut != std::string::npos) shown = full.substr(0, cut);
  titleFull_[id] = shown == full ? std::string() : full;
  if (ImGui::CalcTextSize(shown.c_str()).x > room) {
    ++clippedTexts_;
    clippedWhere_.push_back(std::string(id) + " title");
  }
  return shown + "###" + id;
}

// Inside the window begun with fittedTitle(…, id, …): its whole title while the pointer is on
// its shortened title bar (or a finger holds it).
void App::titleTooltip(const char* id) {
  const ImGuiWindow* w = ImGui::GetCurrentWindowRead();
  const auto it = titleFull_.find(id);
  if (it == titleFull_.end() || it->second.empty()) return;
  if (ImGui::IsMouseHoveringRect(w->TitleBarRect().Min, w->TitleBarRect().Max, false) &&
      ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem))
    ImGui::SetTooltip("%s", it->second.c_str());
}

// Every edit made while the pointer is held (a drag, a slider) or a field is active joins
// the undo step of the first one.
void App::trackGesture() {
  const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsAnyItemActive();
  if (held && !gestureOpen_) lab_.beginGesture();
  if (!held && gestureOpen_) lab_.endGesture();
  gestureOpen_ = held;
}

void App::handleKeyboard() {
  const ImGuiIO& io = ImGui::GetIO();
  // Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y (Cmd on macOS); a text field keeps them for its own text.
  if (!io.WantTextInput && (io.KeyCtrl || io.KeySuper) && !io.KeyAlt) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) io.KeyShift ? lab_.redo() : lab_.undo();
    else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false)) lab_.redo();
  }
  // issue 12: Tab / arrows / Enter / Space reach and press every control (keyboard_nav.hpp);
  // Tab enters the open overlay first, else the control panel.
  tabAndEnter(keysHelpOpen_ ? "###keys_help" : welcomeOpen_ ? "###welcome" : "###control");
  if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;  // a field keeps its keys
  if (keysHelpOpen_ && ImGui::IsKeyPressed(io.KeyMap[ImGuiKey_Escape], false)) keysHelpOpen_ = false;
  // Typed characters, not key codes: ImGui 1.86 has no portable names for letters and
  // digits, and characters behave the same under GLFW, the browser and the headless fuzzer.
  // Space runs / pauses unless the focus ring is on a control: then it presses that control
  // (Esc takes the ring away, and so does a click).
  const bool spacePresses = focusRingShown();
  for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
    const ImWchar ch = io.InputQueueCharacters[i];
    if (ch == ' ') { if (!spacePresses) lab_.togglePause(); }
    else if (ch == '?') keysHelpAppearing_ = keysHelpOpen_ = true;
    else if (ch == 'r' || ch == 'R') lab_.reset();
    else if (ch == 'f' || ch == 'F') { mechFitted_ = jointFitted_ = rrrMechFitted_ = rrrJointFitted_ = false; mechUserView_ = false; }
    else if (ch == 'h' || ch == 'H') welcomeOpen_ = true;
    else if (ch == 'v' || ch == 'V') toggleRecording();  // issue 17: a video (Rec / Stop)
    else if (ch == 'm' || ch == 'M')
      lab_.setMode(lab_.mode() == KinematicsMode::Forward ? KinematicsMode::Inverse : KinematicsMode::Forward);
    else if (ch >= '1' && ch < '1' + kTabCount) requestTab_ = ch - '1';
  }
}

void App::layoutAndDraw() {
  const ImVec2 ds = ImGui::GetIO().DisplaySize;
  const float s = scale_;
  // The status line wraps on a narrow screen: as high as it was last frame (≥ one line, ≤ a third).
  const float statusLineH = std::clamp(statusContentH_ - ImGui::GetStyle().WindowPadding.y, ImGui::GetFrameHeight(),
                                       std::max(ImGui::GetFrameHeight(), ds.y / 3.0f));
  const float statusH = statusLineH + 2.0f * ImGui::GetStyle().WindowPadding.y;
  const float h = std::max(1.0f, ds.y - statusH);
  const bool portrait = ds.x < ds.y * 0.9f;
  float ctrlW = portrait ? ds.x : std::clamp(ds.x * 0.3f, 330.0f * s, 520.0f * s);
  if (!portrait && ctrlW > ds.x * 0.5f) ctrlW = ds.x * 0.5f;
  const float areaW = portrait ? ds.x : ds.x - ctrlW;
  const float areaH = portrait ? h * 0.58f : h;
  const bool plots = opt_.showPlots;  // either robot's run (plot_series.hpp)
  if (!plots) plotsRect_ = Rect{};   // the state JSON's panels.plots: nothing shown
  const float plotsH = plots ? std::max(120.0f * s, areaH * 0.3f) : 0.0f;
  const float panelH = std::max(1.0f, areaH - plotsH);
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  auto place = [](float x, float y, float w, float hh) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(std::max(w, 1.0f), std::max(hh, 1.0f)), ImGuiCond_Always);
  };
  const float mechW = areaW * 0.54f;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2 * s, 2 * s));
  const bool rrrRobot = lab_.robot() == Robot::Rrr;
  place(0, 0, mechW, panelH);
  const std::string mechTitle = fittedTitle(rrrRobot ? "panel.mechanism_rrr" : "panel.mechanism", "mechanism", mechW);
  if (ImGui::Begin(mechTitle.c_str(), nullptr, fixed | ImGuiWindowFlags_NoScrollbar)) {
    titleTooltip("mechanism");
    rrrRobot ? drawRrrMechanismPanel() : drawMechanismPanel();
    countOverflow();
  }
  ImGui::End();
  place(mechW, 0, areaW - mechW, panelH);
  const std::string jointTitle =
      fittedTitle(rrrRobot ? (opt_.degrees ? "panel.joint_rrr_deg" : "panel.joint_rrr_rad")
                           : (opt_.degrees ? "panel.joint_deg" : "panel.joint_rad"), "joint", areaW - mechW);
  if (ImGui::Begin(jointTitle.c_str(), nullptr, fixed | ImGuiWindowFlags_NoScrollbar)) {
    titleTooltip("joint");
    rrrRobot ? drawRrrJointPanel() : drawJointPanel();
    countOverflow();
  }
  ImGui::End();
  ImGui::PopStyleVar();
  if (plots) {
    place(0, panelH, areaW, plotsH);
    const std::string plotsTitle = fittedTitle("panel.plots", "plots", areaW);
    if (ImGui::Begin(plotsTitle.c_str(), nullptr, fixed | ImGuiWindowFlags_NoScrollbar)) {
      titleTooltip("plots");
      drawPlotsWindow();
      countOverflow();
    }
    ImGui::End();
  }
  if (portrait) place(0, areaH, ds.x, h - areaH);
  else place(areaW, 0, ctrlW, h);
  const std::string controlTitle = fittedTitle("panel.control", "control", portrait ? ds.x : ctrlW);
  if (ImGui::Begin(controlTitle.c_str(), nullptr, fixed)) {
    titleTooltip("control");
    drawControlPanel();
    countOverflow();
  }
  ImGui::End();
  place(0, h, ds.x, statusH);
  if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    drawStatusLine();
    countOverflow();
  }
  ImGui::End();
  if (welcomeOpen_) drawWelcomeCard();
  if (keysHelpOpen_) drawKeysHelp();
  drawFocusRing(scale_, ImGui::GetColorU32(ImGuiCol_NavHighlight));
}

void App::panAndZoom(View2D& v, const Rect& r, bool hovered, Drag panKind, bool wheelZooms) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool mech = panKind == Drag::PanMechanism;
  if (hovered && wheelZooms && io.MouseWheel != 0.0f) {
    v.zoomAt(mouse, wheelZoomFactor(io.MouseWheel), r);
    if (mech) mechUserView_ = true;
  }
  if (hovered && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle)))
    drag_ = panKind;
  if (drag_ == panKind) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))
    {
      v.panByPixels(Vec2(io.MouseDelta.x, io.MouseDelta.y));
      if (mech && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) mechUserView_ = true;
    } else
      drag_ = Drag::None;
  }
  for (const Gesture& g : gestures_) {
    if (!r.contains(g.centroid)) continue;
    v.panByPixels(g.pan);
    v.zoomAt(g.centroid, g.zoom, r);
    if (mech) mechUserView_ = true;
  }
}

bool App::loadScenarioText(const std::string& text, const std::string& label) {
  const ScenarioParse parsed = parseScenario(text);
  if (!parsed.ok) {
    lab_.post("scenario not loaded: " + parsed.message, Severity::Error);
    return false;
  }
  LabSettings display;
  if (!lab_.load(parsed.scenario, label, &display)) return false;
  showLoaded(parsed.scenario, display);
  return true;
}

// After a file, a link or a lesson: fit the views (unless the file has its own), show the
// whole run in the plots, and apply the display part of the "lab" object.
void App::showLoaded(const Scenario& s, const LabSettings& display) {
  mechFitted_ = jointFitted_ = rrrMechFitted_ = rrrJointFitted_ = false;
  mechUserView_ = false;
  // The plots show the whole run the scenario describes (a lesson's 500 s at once).
  plotWindow_.runDuration = s.duration;
  plotWindow_.mode = PlotMode::Whole;
  plotWindow_.resetZoom();
  forceDraftEdited_ = false;
  if (lab_.lesson()) selectedLesson_ = lab_.lesson()->id;
  // Tab and display options apply at once; views once the panels are laid out (the first
  // frame), since they are relative to the panels' rectangles.
  applyDisplay(display, false);
  if (display.mechanismView || display.jointView) pendingViews_ = display;
}

LabSettings App::displaySettings() const {
  LabSettings l;
  l.tab = tabName(tab_);
  l.lang = language();
  l.degrees = opt_.degrees;
  l.theme = opt_.theme == ThemeKind::Dark ? "dark" : "light";
  l.showPlots = opt_.showPlots;
  l.showEllipses = opt_.showEllipses;
  l.showLoci = opt_.showLoci;
  l.showWorkspace = opt_.showWorkspace;
  l.mechanismView = ViewSetting{mechView_.center, mechView_.pixelsPerUnit};
  l.jointView = ViewSetting{jointView_.center, jointView_.pixelsPerUnit};
  return l;
}

// The display part of a "lab" object (the session took its own fields). A value the UI
// cannot show is reported and skipped; it never changes the simulation.
void App::applyDisplay(const LabSettings& l, bool viewsOnly) {
  auto view = [&](const std::optional<ViewSetting>& v, View2D& out, const char* name) {
    if (!v) return;
    if (v->ppu >= kMinPixelsPerUnit && v->ppu <= kMaxPixelsPerUnit) {
      out.center = v->center;
      out.pixelsPerUnit = v->ppu;
    } else {
      lab_.post(std::string("scenario: lab.views.") + name + " ignored (zoom out of range)", Severity::Warning);
    }
  };
  if (viewsOnly) {
    view(l.mechanismView, mechView_, "mechanism");
    view(l.jointView, jointView_, "joint");
    if (l.mechanismView) mechUserView_ = true;  // the file chose this view: no re-fit
    return;
  }
  if (l.tab) {
    bool ok = false;
    for (int i = 0; i < kTabCount; ++i)
      if (*l.tab == kTabNames[i]) { requestTab_ = i; ok = true; }
    if (!ok) lab_.post("scenario: lab.tab ignored (no tab '" + *l.tab + "')", Severity::Warning);
  }
  if (l.lang) {
    if (setLanguage(*l.lang)) {
      languageFromDocument_ = true;
      if (services_) services_->showLanguage(language());
    } else {  // a code the string table does not have
      lab_.post("scenario: lab.lang ignored (no language '" + *l.lang + "')", Severity::Warning);
    }
  }
  if (l.degrees) opt_.degrees = *l.degrees;
  if (l.theme) {
    opt_.theme = *l.theme == "dark" ? ThemeKind::Dark : ThemeKind::Light;
    applyImGuiStyle(opt_.theme, scale_ > 0 ? scale_ : 1.0f);
  }
  if (l.showPlots) opt_.showPlots = *l.showPlots;
  if (l.showEllipses) opt_.showEllipses = *l.showEllipses;
  if (l.showLoci) opt_.showLoci = *l.showLoci;
  if (l.showWorkspace) opt_.showWorkspace = *l.showWorkspace;
}

}  // namespace fivebar::ui
