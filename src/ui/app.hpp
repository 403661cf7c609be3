// The lab's UI: one App drives every target (web, desktop, headless).
// Per frame the platform calls, between ImGui::NewFrame() and ImGui::Render():
//   app.frame(elapsedWallSeconds)
// which first advances the lab (fixed simulation steps from elapsed time, never from
// drawing code) and then draws the panels, which turn pointer input into Lab actions.
#pragma once

#include "fivebar/classification.hpp"
#include "fivebar/proximity_map.hpp"
#include "io/lab_settings.hpp"
#include "io/lessons.hpp"
#include "session/session.hpp"
#include "ui/draw2d.hpp"
#include "ui/figure_export.hpp"
#include "ui/history.hpp"
#include "ui/plot_window.hpp"
#include "ui/proximity_shading.hpp"
#include "ui/platform_services.hpp"
#include "ui/theme.hpp"
#include "ui/touch_input.hpp"
#include "ui/view.hpp"
#include "ui/workspace_fill.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fivebar::ui {

enum class Tab { Kinematics = 0, Design, Dynamics, Control, Jacobian, Lessons };
constexpr int kTabCount = 6;
const char* tabName(Tab t);  // stable id ("Kinematics"): lab settings, state JSON, widget names
// Shown texts, in the current language (strings.hpp): a tab's label (shortName: for a narrow
// panel), a classification, a lesson's "title" / "text" / "watch".
const char* tabLabel(Tab t, bool shortName);
const char* classificationText(SingularityKind k);
std::string lessonText(const Lesson& l, const char* field);

enum class Drag { None, P, Link1, Link4, Robot, PanMechanism, PanJoint, RrrPlatform, RrrRotate, RrrInput };

// How the lab is shown (not what it simulates).
struct UiOptions {
  ThemeKind theme = ThemeKind::Dark;
  bool degrees = false;        // joint plane and angle fields in degrees
  bool showLoci = true;
  bool showWorkspace = true;
  bool showEllipses = true;
  bool showGhosts = true;
  bool showLegend = true;
  bool showPlots = true;
  bool snapSetpoint = true;    // setpoint clicks snap onto a nearby singularity locus
  bool plotsPaused = false;
  bool showMap = false;        // shade by the proximity to the nearest singularity (issue 13)
  bool keepOnLocus = false;    // typed θ1d keeps the setpoint on its locus (θ2d solved)
  double ellipseScaleX = 1.0;  // user factor on E_ẋ, E_f
  double ellipseScaleQ = 1.0;  // user factor on E_q̇, E_τ
  bool forcePolar = false;     // force entered as |f|, angle
};

struct FrameStats {
  long frames = 0;
  double lastFrameCpuMs = 0.0;  // time spent in App::frame, ms
  double fps = 0.0;             // smoothed
  Ring<double> recentCpuMs{240};  // the last frames' App::frame times, ms
  double medianCpuMs() const { return percentile(0.5); }
  double p95CpuMs() const { return percentile(0.95); }
  double percentile(double q) const;
};

// A two-finger gesture from the platform (browser touch), in screen px.
struct Gesture {
  Vec2 centroid = Vec2::Zero();
  Vec2 pan = Vec2::Zero();
  double zoom = 1.0;
};

class App {
 public:
  App();

  // HiDPI × user scale. Call it before the first ImGui::NewFrame (it rebuilds the font
  // atlas, which must not change during a frame). Returns true when the atlas was rebuilt
  // and the renderer must upload it again.
  bool setScale(float scale);
  float scale() const { return scale_; }

  void frame(double elapsedSeconds);
  void gesture(const Gesture& g);  // queued, applied in the next frame

  Session& lab() { return lab_; }
  const Session& lab() const { return lab_; }
  UiOptions& options() { return opt_; }
  Tab tab() const { return tab_; }
  void selectTab(Tab t) { requestTab_ = static_cast<int>(t); }
  void openHeaderMenu() { requestMenu_ = true; }  // a touch screen's menu (tests)
  bool loadScenarioText(const std::string& json, const std::string& label = "load scenario");
  // The whole lab as a scenario file: the session's document and run snapshot, and the
  // "lab" object with the session's and the display's settings (README, "Lifecycle").
  Scenario currentScenario() const;
  std::string currentScenarioJson() const;
  // The display settings the UI owns (tab, theme, degrees, what to show, views).
  LabSettings displaySettings() const;
  // Answers of the platform: a file the user picked, a URL fragment to open.
  bool openFileText(const std::string& name, const std::string& text, const std::string& error);
  bool openLink(const std::string& fragment);
  bool loadLesson(const std::string& id);
  const LessonCheck& lessonCheck() const { return lab_.lessonCheck(); }
  const Lesson* activeLesson() const { return lab_.lesson(); }
  void setPlatformServices(PlatformServices* s) { services_ = s; }
  std::string csvText() const;  // the recorded time series, CSV columns of the command line
  std::string stateJson() const;
  const FrameStats& stats() const { return stats_; }
  std::array<float, 3> clearColor() const;
  // The one classification of the configuration (fivebar/classification.hpp), with hysteresis.
  const Classification& classification() const { return status_; }
  // Proximity-map cost of the last recomputation, ms (both planes).
  double mapCostMs() const { return mapCostMs_; }
  bool welcomeOpen() const { return welcomeOpen_; }
  // ---- issue 17: vector figures. Captures the next frame's panels (figureBit mask) as SVG,
  // `print`: light print colours; a non-empty fileName offers the file through the platform.
  void requestSvg(unsigned panels, bool print, const std::string& fileName = "");
  const std::string& lastSvg() const { return lastSvg_; }  // the last captured figure
  // issue 17: frames for a video are the same run to run: the status line then shows no
  // wall-clock CPU time (the frame rate shown is the nominal one of the elapsed times).
  void setDeterministic(bool on) { deterministic_ = on; }
  // issue 17: recording what the screen shows (panel_record.cpp). By hand: start / stop. Or a
  // lesson played from t = 0 to its end at `speed`, recorded when `record` (else only played:
  // the run is the same either way), the video then offered as "<lesson id>.webm".
  bool startRecording();
  void stopRecording();
  void toggleRecording();  // Rec / Stop, key V
  bool playLessonToEnd(const std::string& id, double speed, bool record);
  bool recording() const { return recording_; }

  // The on-screen keyboard (issue 12, part 3): the platform mirrors the active ImGui text field
  // into a DOM <input>. activeTextField() says which field is being edited (id 0: none), with
  // its text when the edit began; replaceActiveText() puts the DOM input's text into it (at the
  // next frame, before the panels draw); textFieldAt() is true over a number or text field.
  struct TextField {
    unsigned id = 0;
    bool numeric = false;
    std::string text;
  };
  TextField activeTextField() const;
  // Touch screens (issue 12, part 2): swipe to scroll and tap-and-hold for a tooltip
  // (touch_input.hpp). The web platform says when the screen is one.
  void setTouchScreen(bool on);
  bool touchScreen() const { return touch_; }
  bool tooltipShown() const;  // a tooltip was drawn in the last frame
  void replaceActiveText(const std::string& utf8) { pendingText_ = utf8; }
  bool textFieldAt(const Vec2& p) const;

 private:
  void handleKeyboard();
  void layoutAndDraw();
  void drawMechanismPanel();
  void drawJointPanel();
  void drawControlPanel();
  void drawKinematicsTab();
  void drawDesignTab();
  void drawDynamicsTab();
  void drawControlTab();
  void drawJacobianTab();
  void drawLessonsTab();
  void drawLessonBanner();
  void drawOptionsRow();                        // dark, degrees, plots, legend, map, help, keys
  void drawUndoRedo();
  bool drawExportsAndFile(bool besideUndo);     // CSV PNG SVG Rec, then the file row; true: one pressed
  void drawFoldedHeader();                      // touch: undo, redo and a menu of the rows above
  void drawPlotsWindow();
  void drawStatusLine();
  // The last message when it is an error starting with `prefix` that no accepted edit has
  // superseded (shown under the fields it refuses), else nullptr.
  const Message* refusalShown(const char* prefix) const;
  void drawLegend(bool mechanism, const Rect& r, const std::vector<Vec2>& markers,
                  const std::vector<Rect>& avoid = {});
  void drawLegendButton(bool mechanism);
  void countOverflow();
  void countGridOverflow(int cells, const char* where);  // a Grid's cells wider than their column
  std::string fittedTitle(const char* key, const char* id, float windowWidth);
  void titleTooltip(const char* id);
  void applyActiveText(const std::string& utf8);
  void speakChanges();  // screen readers: announcements and the state description  // the current window's items wider than its box → clippedTexts_
  // issue 13: classification, proximity map, force draft, welcome card
  void updateClassification();
  void refreshProximityMaps();
  void drawProximityScale(const Rect& r);
  void drawForceEntry();
  void drawSetpointEntry();
  void drawSetpointStatics();
  void drawWelcomeCard();
  void drawKeysHelp();  // issue 12: the help overlay of every key (? key, "?" button), panel_keys.cpp
  void panAndZoom(View2D& v, const Rect& r, bool hovered, Drag panKind, bool wheelZooms = true);
  // the 3-RRR (issue 15): panel_rrr_planes.cpp, panel_rrr_tabs.cpp
  void drawRobotSelector();
  void drawRrrMechanismPanel();
  void drawRrrJointPanel();
  void fitRrrMechanism(const Rect& r);
  void drawRrrKinematicsTab();
  void drawRrrDesignTab();
  void drawRrrJacobianTab();
  // the 3-RRR's Dynamics and Control tabs (issue 16): panel_rrr_dynamics.cpp
  void drawRunControls();  // Start / Pause, Reset, t, speed: both robots' Control tab
  void drawRrrDynamicsTab();
  void drawRrrControlTab();
  void drawRrrSetpointEntry();
  void drawRrrWrenchEntry();
  void drawLanguageMenu();
  void chooseStartLanguage();  // once: ?lang, else the document's, else remembered, else the system's
  void fitMechanism(const Rect& r);
  void fitJoint(const Rect& r);
  void applyDisplay(const LabSettings& s, bool viewsOnly);
  void showLoaded(const Scenario& s, const LabSettings& display);
  void trackGesture();   // one undo step per pointer gesture or active field
  // Records the screen rectangle of the last widget under a stable name, published in the
  // state JSON ("widgets") so browser tests can click real widgets like a student.
  void mark(const std::string& name);
  // issue 17: where a panel draws this frame (the screen, teed to SVG during a capture).
  DrawSink* panelSink(FigurePanel p, const Rect& rect);
  // issue 17: recording (panel_record.cpp)
  void updatePlayback(double elapsedSeconds);  // before the lab advances: stop at the lesson's end
  void drawRecordButton();                     // Rec / Stop, beside the exports
  void drawRecordProgress();                   // while recording: time, lesson progress, Stop
  void drawRecordLessonRow(const std::string& id);
  const std::string& recordingUnsupported();   // "" when the platform can record
  std::string exportName(const char* ext) const;  // the file field's name with this extension

  Session lab_;
  UiOptions opt_;
  FrameStats stats_;
  float scale_ = 0.0f;
  Tab tab_ = Tab::Kinematics;
  int requestTab_ = -1;
  View2D mechView_, jointView_;
  Rect mechRect_, jointRect_;
  bool mechFitted_ = false, jointFitted_ = false;
  Drag drag_ = Drag::None;
  std::vector<Gesture> gestures_;
  std::vector<Run> jointRuns_;
  long jointRunsVersion_ = -1;
  bool jointRunsDegrees_ = false;
  std::optional<LabSettings> pendingViews_;  // views of a loaded file, once panels are laid out
  bool gestureOpen_ = false;
  std::map<std::string, Rect> widgets_;
  PlatformServices* services_ = nullptr;
  std::string selectedLesson_;
  char filePath_[256] = "five-bar-lab.json";
  Rect plotsRect_;
  // issue 13
  ClassifierState classifier_;
  Classification status_;
  PlotWindow plotWindow_;
  bool mechUserView_ = false;       // the user zoomed or panned: no re-fit on a design change
  long mechFitLoci_ = -1;           // loci version the mechanism view was fitted for
  Vec2 forceDraft_ = Vec2::Zero();  // the force being typed, applied with Apply / Enter
  bool forceDraftEdited_ = false;
  ProximityGrid taskMap_, jointMap_;
  std::vector<ShadedRun> taskRuns_, jointMapRuns_;
  long mapLoci_ = -1;
  Branch mapBranch_{Sign::Zero, Sign::Zero, Sign::Zero};
  double mapCostMs_ = 0.0;
  bool welcomeOpen_ = false, welcomeChecked_ = false;
  bool keysHelpOpen_ = false, keysHelpAppearing_ = false;  // issue 12: the help overlay of the keys
  bool touch_ = false;      // issue 12: a touch screen (hit targets, swipe, tap-and-hold)
  bool headerFolded_ = false, menuOpen_ = false, requestMenu_ = false;  // touch: the rows above the tabs in a menu
  float menuHeight_ = 0.0f;  // px, the menu's last height (to keep it on screen)
  std::optional<std::string> pngAfterMenu_;  // a PNG asked for in the menu: taken once it has closed
  TouchPress touchPress_;
  // the 3-RRR's views and drags (its planes are not the five-bar's: (−π, π]² joint slice)
  View2D rrrMechView_, rrrJointView_;
  bool rrrMechFitted_ = false, rrrJointFitted_ = false;
  Vec2 rrrGrabOffset_ = Vec2::Zero();  // p − pointer at the grab, m
  int rrrDragLeg_ = 0;
  rrr::Vec3 rrrWrenchDraft_ = rrr::Vec3::Zero();  // the wrench being typed, applied with Apply / Enter
  bool rrrWrenchDraftEdited_ = false;
  // issue 17: vector figures
  FigureCapture figure_;
  std::string lastSvg_;
  DrawSink* planeSink_ = nullptr;  // the sink of the plane panel being drawn (legend, scale)
  bool deterministic_ = false;
  struct LessonPlayback {
    std::string id;
    double end = 0.0;   // s: the lesson's duration
    bool record = false;
    int stopIn = -1;    // frames left before the recording stops (the last picture is drawn)
  };
  std::optional<LessonPlayback> playback_;
  bool recording_ = false;
  double recordStartWall_ = 0.0;
  int recordSpeedIndex_ = 2;  // kRecordSpeeds[2] = 1×
  std::optional<std::string> recordSupport_;
  bool languageChecked_ = false, languageFromDocument_ = false;
  // issue 12: legends [mechanism, joint]: -1 automatic, 0 folded, 1 unfolded by the student
  int legendChoice_[2] = {-1, -1};
  bool legendOpen_[2] = {false, false};
  bool legendCompact_[2] = {false, false};  // the folded button shrunk to "▸" (no room for its name)
  Rect legendHeader_[2];
  int clippedTexts_ = 0, coveredMarkers_ = 0;        // counted while drawing the frame
  LabelLayout planeLabels_[2];   // the labels of the [mechanism, joint] plane this frame
  int shownOverlappingLabels_ = 0;  // labels over another label, in the last complete frame
  std::vector<std::string> shownOverlappingIn_;  // its planes ("mechanism", "joint")
  float statusContentH_ = 0.0f;  // px the status line took in the last frame (it wraps on a phone)
  int shownClippedTexts_ = 0, shownCoveredMarkers_ = 0;  // of the last complete frame
  std::map<std::string, std::string> titleFull_;  // window id → its whole title when shortened, else ""
  std::vector<std::string> clippedWhere_, shownClippedWhere_;
  std::vector<std::string> coveredWhere_, shownCoveredWhere_;  // the legends over a marker  // the windows (or "tabs", "legend.…")
  std::map<unsigned, std::string> widgetIds_;        // ImGui id → widget name (nav focus)
  std::optional<std::string> pendingText_;           // the text proxy's value for the active field
  // screen readers: what was last announced, and when the description was last written
  std::optional<SingularityKind> spokenKind_;
  bool spokenHolds_ = false;
  double spokenMessageTime_ = -1.0, describedAt_ = -1e9;
  std::string lastAnnouncement_;
};

}  // namespace fivebar::ui
