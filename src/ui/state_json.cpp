// App::stateJson (fivebar_state_json() on the web, --state in the command line): the whole
// lab's state for scripts and tests, written key by key with the streaming json::Writer, in
// the order the keys had as an nlohmann document; new keys are added (never renamed or dropped).
#include "ui/app.hpp"

#include "fivebar/locus_point.hpp"
#include "io/json_writer.hpp"
#include "io/permalink.hpp"
#include "ui/plot_events.hpp"
#include "ui/plot_series.hpp"
#include "ui/strings.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the nav focus (issue 12)

#include <algorithm>
#include <cstdio>
#include <set>

namespace fivebar::ui {

namespace {

using Writer = json::Writer;

std::string signText(Sign g) { return std::string(1, signChar(g)); }

Writer& working(Writer& w, const rrr::Working& g) {
  return w.beginArray().value(signText(g[0])).value(signText(g[1])).value(signText(g[2])).endArray();
}
Writer& view(Writer& w, const View2D& v) {
  w.beginObject().key("center");
  w.vec2(v.center);
  return w.field("ppu", v.pixelsPerUnit).endObject();
}
Writer& rect(Writer& w, const Rect& r) {
  return w.beginArray().value(r.min.x()).value(r.min.y()).value(r.max.x()).value(r.max.y()).endArray();
}
Writer& rgb(Writer& w, ImU32 c) {
  return w.beginArray().value(c & 0xFFu).value((c >> 8) & 0xFFu).value((c >> 16) & 0xFFu).endArray();
}
const char* staticsCaseName(StaticsCase c) {
  return c == StaticsCase::Unique ? "unique" : c == StaticsCase::Line ? "line" : "not_resistible";
}
Writer& events(Writer& w, const std::vector<PlotEvent>& ev) {
  w.beginArray();
  for (const PlotEvent& e : ev)
    w.beginObject().field("t", e.t).field("kind", e.kind == PlotEventKind::Setpoint ? "setpoint" : "force").endObject();
  return w.endArray();
}

// The 3-RRR's part of the state (issue 15): its setup, pose, labels, solutions, Jacobians
// at L, the slices and the statics. Written for the five-bar too (the default 3-RRR is kept
// in the document), so the keys are always there. Left open: the caller adds "views".
void rrrState(Writer& w, const Session& lab) {
  const RrrScenario& sc = lab.rrrSetup();
  const rrr::Design& d = sc.design;
  const rrr::Pose& p = lab.rrrPose();
  const rrr::Kinetostatics& k = lab.rrrKinetostatics();
  w.beginObject();
  w.key("design").beginObject();
  w.key("base").points(d.base);
  w.key("platform").points(d.platform);
  w.key("l1").numbers(d.l1);
  w.key("l2").numbers(d.l2);
  w.endObject();
  w.key("pose").vec3(p.x);
  w.key("theta").vec3(p.q);
  w.key("B").points(p.b);
  w.key("C").points(p.c);
  working(w.key("working"), lab.rrrWorking());
  working(w.key("labels"), lab.rrrPoseLabels());
  w.field("assembly", lab.rrrAssembly());
  w.field("initial", sc.initial == RrrScenario::Initial::Pose ? "pose" : "theta");
  w.field("fk_count", lab.rrrForward().count);
  w.field("ik_count", lab.rrrInverse().count);
  w.field("L", k.L);
  w.field("L_default", !sc.L.has_value());
  w.field("circumradius", rrr::platformCircumradius(d));
  w.field("detA", k.m.detA);
  w.field("detB", k.m.detB);
  w.field("detAh", k.detAh);
  w.field("classification", singularityName(k.h.kind));
  w.key("proximity").beginObject().field("parallel", k.h.parallelProximity).field("serial", k.h.serialProximity).endObject();
  w.key("sigma").vec3(k.sigma);
  w.field("sigma_unbounded", k.sigmaUnbounded);
  w.key("sigma_scan").beginArray();
  for (std::size_t i = 0; i < Session::kRrrLScan.size(); ++i) {
    w.beginObject().field("L", Session::kRrrLScan[i] * k.L);
    w.key("sigma").vec3(lab.rrrSigmaScan()[i]);
    w.endObject();
  }
  w.endArray();
  const EllipsoidsN<3>& e = lab.rrrEllipsoids();
  w.key("ellipsoids").beginObject().field("defined", e.defined);
  w.key("xdot").vec3(e.xdot.lengths);
  w.key("f").vec3(e.f.lengths);
  w.endObject();
  const rrr::TranslationalEllipses& t = lab.rrrTranslational();
  // semi-axes (major, minor); [0, 0] where undefined (E_v needs J_inv, E_f needs J)
  w.key("translational").beginObject().field("velocity_defined", t.velocityDefined);
  w.key("velocity").beginArray();
  if (t.velocityDefined) w.value(t.velocity.major.length).value(t.velocity.minor.length);
  else w.value(0.0).value(0.0);
  w.endArray().field("force_defined", t.forceDefined);
  w.key("force").beginArray();
  if (t.forceDefined) w.value(t.force.major.length).value(t.force.minor.length);
  else w.value(0.0).value(0.0);
  w.endArray().endObject();
  int ws[2] = {0, 0}, js[2] = {0, 0};
  for (const rrr::SliceCurve& c : lab.rrrWorkspaceSlice().curves) ++ws[c.kind == LocusKind::Serial ? 0 : 1];
  for (const rrr::SliceCurve& c : lab.rrrJointSlice().curves) ++js[c.kind == LocusKind::Serial ? 0 : 1];
  w.key("slices").beginObject().field("version", lab.rrrSliceVersion()).field("ms", lab.rrrSliceMs())
      .field("workspace_serial", ws[0]).field("workspace_parallel", ws[1])
      .field("joint_serial", js[0]).field("joint_parallel", js[1])
      .field("workspace_points", lab.rrrWorkspaceSlice().points.size())
      .field("joint_points", lab.rrrJointSlice().points.size()).endObject();
  const rrr::Statics& st = lab.rrrStatics();
  w.key("wrench").vec3(sc.wrench);
  w.key("statics").beginObject().field("parallel", st.parallel).field("rankA", st.rankA);
  w.key("tau").vec3(st.s.tau);
  w.field("case", staticsCaseName(st.s.result)).field("concurrent", st.concurrent);
  w.key("centre").vec2(st.centre);
  w.field("work", st.work).endObject();
  // issue 16: the run (Dynamics and Control tabs): its state and the setup it runs with
  const rrr::State& rs = lab.rrrSimState();
  const rrr::Outputs& ro = lab.rrrSimOutputs();
  const rrr::DynamicsParams& dy = sc.dynamics;
  const rrr::ControlParams& cp = sc.control;
  w.key("run").beginObject().field("t", rs.t);
  w.key("theta").vec3(rs.q.head<3>());
  w.key("pose").vec3(rs.q.tail<3>());
  w.key("omega").vec3(rs.qd.head<3>());
  w.key("setpoint").vec3(rs.setpoint);
  w.key("wrench").vec3(rs.wrench);
  w.key("tau").vec3(rs.tau);
  w.field("energy", ro.energy).field("constraint_error", ro.constraintError)
      .field("saturated", ro.control.saturated).field("regularised", ro.control.regularised).endObject();
  w.key("dynamics").beginObject();
  w.key("l1_mass").numbers(dy.l1Mass);
  w.key("l2_mass").numbers(dy.l2Mass);
  w.field("platform_mass", dy.platformMass).field("platform_inertia_given", dy.platformInertia.has_value())
      .field("platform_inertia", rrr::platformInertia(d, dy));  // the one the run uses
  w.key("friction").beginObject();
  w.key("A").numbers(dy.friction.A);
  w.key("B").numbers(dy.friction.B);
  w.key("C").numbers(dy.friction.C);
  w.endObject().endObject();
  w.key("control").beginObject().field("type", controlTypeName(cp.type));
  w.key("P").numbers(cp.P);
  w.key("I").numbers(cp.I);
  w.key("D").numbers(cp.D);
  w.key("torque_limit").numbers(cp.torqueLimit);
  w.endObject();
}

}  // namespace

std::string App::stateJson() const {
  const Design& d = lab_.design();
  const Pose& s = lab_.pose();
  const Kinetostatics& k = lab_.kinetostatics();
  Writer w;
  w.beginObject();
  w.field("version", 1);
  w.key("design").beginObject().field("l1", d.l1).field("l2", d.l2).field("l3", d.l3).field("l4", d.l4)
      .field("l5", d.l5).endObject();
  w.field("mode", modeName(lab_.mode()));
  w.field("tab", tabName(tab_));
  w.field("lang", language());
  w.key("configuration").beginObject();
  w.key("theta").vec2(s.q);
  w.key("P").vec2(s.p);
  w.key("B1").vec2(s.b1);
  w.key("B2").vec2(s.b2);
  w.field("assembly", signText(lab_.branch().assembly));
  w.key("working").beginArray().value(signText(lab_.branch().working1)).value(signText(lab_.branch().working2))
      .endArray().endObject();
  w.key("labels").beginObject().field("assembly", signText(lab_.poseLabels().assembly));
  w.key("working").beginArray().value(signText(lab_.poseLabels().working1)).value(signText(lab_.poseLabels().working2))
      .endArray().endObject();
  w.field("classification", singularityName(status_.kind));  // the one rule (classification.hpp)
  w.field("classification_exact", singularityName(k.kind));  // det = 0 to the core's 1e-9
  w.field("detA", k.m.detA);
  w.field("detB", k.m.detB);
  w.key("proximity").beginObject().field("parallel", k.parallelProximity);
  w.key("serial").beginArray().value(k.serialProximity[0]).value(k.serialProximity[1]).endArray().endObject();
  w.key("setpoint").vec2(lab_.setpoint());
  w.key("force").vec2(lab_.force());
  w.key("torque").vec2(lab_.simState().tau);
  w.field("time", lab_.simTime());
  const bool rrrShown = lab_.robot() == Robot::Rrr;
  w.key("simulation").beginObject().field("active", lab_.simulationActive()).field("running", lab_.running())
      .field("time", lab_.simTime()).field("speed", lab_.speed()).field("steps", lab_.stepsTaken())
      // of the robot in use (the 3-RRR's own outputs when it is shown)
      .field("energy", rrrShown ? lab_.rrrSimOutputs().energy : lab_.simOutputs().energy)
      .field("constraint_error", rrrShown ? lab_.rrrSimOutputs().constraintError : lab_.simOutputs().constraintError)
      .field("control", controlTypeName(lab_.model().control.type)).endObject();
  int counts[2][2] = {{0, 0}, {0, 0}};  // [plane][kind]
  for (const LocusCurve& c : lab_.loci().curves)
    ++counts[c.plane == LociPlane::Joint ? 0 : 1][c.kind == LocusKind::Serial ? 0 : 1];
  w.key("loci").beginObject().field("version", lab_.lociVersion()).field("points", lab_.loci().points.size())
      .field("joint_serial", counts[0][0]).field("joint_parallel", counts[0][1])
      .field("workspace_serial", counts[1][0]).field("workspace_parallel", counts[1][1]).endObject();
  const StaticsResult& st = lab_.statics();
  w.key("statics").beginObject().field("case", staticsCaseName(st.result));
  w.key("tau").vec2(st.tau);
  w.field("residual", st.residual).endObject();
  {
    // The plots of the robot shown (issue 16): what they draw, their window and events, and
    // each series' newest value. For the 3-RRR its samples and events stand in for the five-bar's.
    PlotData pd;
    std::vector<PlotEvent> ev;  // the markers the plots draw
    std::size_t samples = 0, stride = 1;
    double firstT = 0.0;
    TimeRange tr{};
    if (rrrShown) {
      const Ring<rrr::Outputs>& rs = lab_.rrrSamples();
      buildRrrPlots(rs, rs.empty() ? 0 : rs.size() - 1, rs.size(), pd);
      findRrrPlotEvents(rs, 0, rs.size(), ev);
      samples = rs.size();
      firstT = rs.empty() ? 0.0 : rs[0].t;
      tr = plotWindow_.range(rs.empty() ? 0.0 : rs.back().t, lab_.speed());
    } else {
      const Ring<PlotSample>& ps = lab_.plots();
      buildFiveBarPlots(ps, ps.empty() ? 0 : ps.size() - 1, ps.size(), nullptr, pd);
      findPlotEvents(ps, 0, ps.size(), ev);
      samples = ps.size();
      stride = ps.stride();
      firstT = ps.empty() ? 0.0 : ps[0].t;
      tr = plotWindow_.range(ps.empty() ? 0.0 : ps.back().t, lab_.speed());
    }
    w.key("plots").beginObject().field("samples", samples).field("paused", opt_.plotsPaused)
        .field("window", tr.span()).field("mode", plotModeName(plotWindow_.mode));
    w.key("range").beginArray().value(tr.t0).value(tr.t1).endArray();
    w.field("zoomed", plotWindow_.zoomed()).field("stride", stride).field("first_t", firstT);
    events(w.key("events"), ev);
    w.field("robot", robotName(lab_.robot())).field("boxes", pd.boxes.size()).field("columns", pd.columns);
    w.key("last").beginObject();
    std::set<std::string> named;  // one key per name, where it first comes, with its last series' value
    for (const PlotSeries& first : pd.series) {
      if (!named.insert(first.name).second) continue;
      const auto last = std::find_if(pd.series.rbegin(), pd.series.rend(),
                                     [&first](const PlotSeries& p) { return p.name == first.name; });
      w.field(first.name, last->v.empty() ? 0.0 : last->v.back());
    }
    w.endObject().endObject();
  }
  // issue 13: where the setpoint lies, the one classification rule, the proximity map.
  {
    const SetpointPlace place = locateSetpoint(lab_.design(), lab_.setpoint(), lab_.branch().assembly);
    w.field("setpoint_source", setpointSourceName(place.source));
    w.key("setpoint_place").beginObject().field("offset", place.offset).field("detA", place.detA)
        .field("detB", place.detB).field("proximity", place.proximity).field("keep_on_locus", opt_.keepOnLocus)
        .endObject();
    w.key("status").beginObject().field("classification", singularityName(status_.kind))
        .field("proximity", status_.proximity).field("exact", status_.exact)
        .field("tolerance", kSingularProximityTol).field("hysteresis", kSingularHysteresis).endObject();
    w.field("map", opt_.showMap);
    w.field("map_cost_ms", mapCostMs_);
    w.key("force_draft").beginObject();
    w.key("value").vec2(forceDraftEdited_ ? forceDraft_ : lab_.force());
    w.field("pending", forceDraftEdited_).endObject();
    w.field("welcome", welcomeOpen_);
    const Palette& pal = palette(opt_.theme);
    w.key("colors").beginObject();
    rgb(w.key("serial"), pal.serial);
    rgb(w.key("parallel"), pal.parallel);
    rgb(w.key("canvas"), pal.canvas);
    w.endObject();
  }
  if (const Lesson* l = lab_.lesson()) {
    const std::string check = lab_.lessonAttached() ? lab_.lessonCheck().text : std::string(kLessonDetachedNote);
    w.key("lesson").beginObject().field("id", l->id).field("attached", lab_.lessonAttached())
        .field("holds", lab_.lessonAttached() && lab_.lessonCheck().holds)
        .field("check", check)
        .field("check_shown", trText(check))  // as the panel shows it and the live region says it
        .endObject();
  } else {
    w.key("lesson").null();
  }
  w.key("undo").beginObject().field("undo", lab_.undoCount()).field("redo", lab_.redoCount()).endObject();
  w.field("robot", robotName(lab_.robot()));
  rrrState(w.key("rrr"), lab_);
  w.key("views").beginObject();
  view(w.key("mechanism"), rrrMechView_);
  view(w.key("joint"), rrrJointView_);
  w.endObject().endObject();  // (the rrr object)
  w.key("recording").beginObject().field("active", recording_)
      .field("playing", playback_ ? playback_->id : std::string())
      .field("progress", playback_ && playback_->end > 0.0 ? std::min(1.0, lab_.simTime() / playback_->end) : 0.0)
      .field("record", playback_ && playback_->record)
      .field("unsupported", recordSupport_ ? *recordSupport_ : std::string()).endObject();
  const std::string link = encodePermalink(currentScenario());
  w.field("link", permalinkFits(link) ? link : std::string());
  const Message* m = lab_.lastMessage();
  w.field("message", m ? m->text : std::string());
  w.field("message_severity", !m ? "" : m->severity == Severity::Error ? "error"
                                      : m->severity == Severity::Warning ? "warning" : "info");
  w.field("frames", stats_.frames);
  const ImVec2 ds = ImGui::GetCurrentContext() ? ImGui::GetIO().DisplaySize : ImVec2(0, 0);
  w.key("display").beginArray().value(ds.x).value(ds.y).endArray();
  w.field("ui_scale", scale_);
  w.field("theme", opt_.theme == ThemeKind::Dark ? "dark" : "light");
  w.field("degrees", opt_.degrees);
  w.key("views").beginObject();
  view(w.key("mechanism"), mechView_);
  view(w.key("joint"), jointView_);
  w.endObject();
  w.key("panels").beginObject();
  rect(w.key("mechanism"), mechRect_);
  rect(w.key("joint"), jointRect_);
  rect(w.key("plots"), plotsRect_);
  w.endObject();
  w.key("widgets").beginObject();
  for (const auto& [name, r] : widgets_) rect(w.key(name), r);
  w.endObject();
  {  // issue 12: what the layout measured in the last frame, and where the keyboard is
    std::string focus;
    if (GImGui) {
      const ImGuiContext& g = *GImGui;
      const ImGuiID id = g.ActiveId && ImGui::GetIO().WantTextInput ? g.ActiveId
                         : !g.NavDisableHighlight ? g.NavId : 0;
      if (id) {
        const auto it = widgetIds_.find(id);
        char hex[24];
        std::snprintf(hex, sizeof hex, "id:%08x", id);
        focus = it != widgetIds_.end() ? it->second : std::string(hex);
      }
    }
    w.key("ui").beginObject().field("clipped_texts", shownClippedTexts_).field("covered_markers", shownCoveredMarkers_)
        .field("overlapping_labels", shownOverlappingLabels_);
    w.key("overlapping_in").beginArray();
    for (const std::string& where : shownOverlappingIn_) w.value(where);
    w.endArray();
    w.key("short_titles").beginArray();  // windows whose title bar shows only the name
    for (const auto& [id, full] : titleFull_)
      if (!full.empty()) w.value(id);
    w.endArray();
    w.field("nav_focus", focus);
    w.key("clipped_in").beginArray();
    for (const std::string& where : shownClippedWhere_) w.value(where);
    w.endArray();
    w.key("covered_in").beginArray();
    for (const std::string& where : shownCoveredWhere_) w.value(where);
    w.endArray();
    w.field("announced", lastAnnouncement_);
    w.field("text_input", GImGui ? ImGui::GetIO().WantTextInput : false).field("keys_help", keysHelpOpen_);
    w.field("touch", touch_).field("tooltip", tooltipShown());
    w.field("header_folded", headerFolded_).field("menu_open", menuOpen_);
    w.field("touch_gesture", !touchPress_.tracking ? "none" : touchPress_.swiping ? "swipe"
                             : touchPress_.held ? "hold" : "press");
    w.endObject();
  }
  w.endObject();
  return w.take();
}

}  // namespace fivebar::ui
