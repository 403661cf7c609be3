// Recording what the screen shows (issue 17): a Rec button beside the exports (start / stop by
// hand), "Record this lesson" in the Lessons tab — the lesson played from t = 0 to its end at
// a chosen speed, with a progress bar, then offered as "<lesson id>.webm". The platform records
// (web: MediaRecorder on the canvas, web/fileio.js); the lab only starts and stops it, so the
// simulation is the same recorded or not: a played lesson stops exactly at its end through
// Session::runUntil either way. Texts from the string table (rec.*); the browser's reason why it
// cannot record (web/fileio.js, English) is translated as a message (msg.* phrases). Key V starts
// and stops a recording (app.cpp). Where the browser cannot record, Rec stays tappable and says
// why on the status line (a touch screen has no hover for the tooltip).
#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace fivebar::ui {

namespace {
constexpr double kRecordSpeeds[] = {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0};
constexpr const char* kRecordSpeedNames[] = {"0.25×", "0.5×", "1×", "2×", "5×", "10×", "20×"};
constexpr int kRecordSpeedCount = 7;
constexpr double kRecordFps = 30.0;      // frames per second asked of the canvas stream
constexpr int kFramesAfterEnd = 3;       // the final picture is drawn (and captured) before the stop
}  // namespace

const std::string& App::recordingUnsupported() {
  if (!recordSupport_) recordSupport_ = services_ ? services_->recordingUnsupported() : "no platform to record with";
  return *recordSupport_;
}

bool App::startRecording() {
  if (recording_) return true;
  if (!recordingUnsupported().empty()) {
    lab_.post("cannot record: " + recordingUnsupported(), Severity::Error);
    return false;
  }
  if (!services_->startRecording(kRecordFps)) {
    lab_.post("the recording did not start", Severity::Error);
    return false;
  }
  recording_ = true;
  recordStartWall_ = ImGui::GetTime();
  lab_.post("recording the screen: Stop offers the video (WebM)");
  return true;
}

void App::stopRecording() {
  if (!recording_) return;
  const std::string name = playback_ && playback_->record ? playback_->id + ".webm"
                                                          : exportName(".webm");
  services_->stopRecording(name);
  recording_ = false;
  lab_.post("video recorded: " + name + " (offered as a download)");
}

bool App::playLessonToEnd(const std::string& id, double speed, bool record) {
  if (record && !recordingUnsupported().empty()) {
    lab_.post("cannot record: " + recordingUnsupported(), Severity::Error);
    return false;
  }
  if (recording_) stopRecording();
  if (!loadLesson(id)) return false;  // from t = 0, its check attached
  if (!lab_.setSpeed(speed)) return false;
  const Scenario& sc = lab_.document().setup;  // the lesson's robot's duration (a 3-RRR lesson: its own)
  playback_ = LessonPlayback{id, sc.robot == Robot::Rrr ? sc.rrr.duration : sc.duration, record, -1};
  if (record && !startRecording()) {
    playback_.reset();
    return false;
  }
  lab_.start();
  return true;
}

void App::updatePlayback(double elapsedSeconds) {
  if (!playback_) return;
  LessonPlayback& p = *playback_;
  if (p.stopIn >= 0) {
    if (p.stopIn-- == 0) {
      if (p.record) stopRecording();
      else lab_.post("lesson played to its end (t = " + std::to_string(p.end) + " s)");
      playback_.reset();
    }
    return;
  }
  const Lesson* l = lab_.lesson();
  if (!l || l->id != p.id) {  // closed, or another lesson or file loaded: the playback ends here
    if (p.record) stopRecording();
    playback_.reset();
    return;
  }
  // The frame that would pass the end runs to it exactly (the same steps as any other run).
  const Scenario& sc = lab_.document().setup;
  const double dt = sc.robot == Robot::Rrr ? sc.rrr.dt : sc.model.dt;
  if (lab_.running() && lab_.simTime() + std::max(0.0, elapsedSeconds) * lab_.speed() >= p.end - 0.5 * dt) {
    lab_.runUntil(p.end);
    p.stopIn = kFramesAfterEnd;
  }
}

void App::drawRecordButton() {
  const std::string& why = recordingUnsupported();
  const char* label = tr(recording_ ? "rec.stop" : "rec.rec");
  sameLineIfFits(smallButtonWidth(label));
  // Not disabled where the browser cannot record: a tap (no hover on a touch screen) then says
  // why on the status line, and the screen reader hears it.
  const bool cannot = !why.empty() && !recording_;
  if (cannot) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  if (smallButton((std::string(label) + "###rec").c_str())) toggleRecording();
  if (cannot) ImGui::PopStyleColor();
  mark("record.toggle");
  if (ImGui::IsItemHovered()) {
    if (cannot) ImGui::SetTooltip(tr("rec.cannot_tip"), trText(why).c_str());
    else ImGui::SetTooltip("%s", tr(recording_ ? "rec.stop_tip" : "rec.rec_tip"));
  }
}

void App::toggleRecording() {
  if (recording_) {
    playback_.reset();
    stopRecording();
  } else {
    startRecording();
  }
}

void App::drawRecordProgress() {
  if (!recording_ && !playback_) return;
  char buf[96];
  if (playback_) {
    const double f = playback_->end > 0.0 ? std::clamp(lab_.simTime() / playback_->end, 0.0, 1.0) : 1.0;
    std::snprintf(buf, sizeof buf, tr(playback_->record ? "rec.progress_recording" : "rec.progress_playing"),
                  playback_->id.c_str(), lab_.simTime(), playback_->end);
    ImGui::ProgressBar(static_cast<float>(f), ImVec2(ImGui::GetFontSize() * 16, 0), buf);
    mark("record.progress");
  } else {
    std::snprintf(buf, sizeof buf, tr("rec.recording_for"), ImGui::GetTime() - recordStartWall_);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette(opt_.theme).error), "%s", buf);
  }
  sameLineIfFits(smallButtonWidth(tr("rec.stop_recording")));
  if (smallButton(trLabel("rec.stop_recording", "record_stop").c_str())) {
    if (playback_ && !playback_->record) playback_.reset();
    else { stopRecording(); playback_.reset(); }
  }
  mark("record.stop");
}

void App::drawRecordLessonRow(const std::string& id) {
  const std::string& why = recordingUnsupported();
  // issue 16: the lesson played to its end at the chosen speed, not recorded (the same run)
  sameLineIfFits(ImGui::CalcTextSize(tr("lessons.play")).x + 2.0f * ImGui::GetStyle().FramePadding.x);
  ImGui::BeginDisabled(recording_);
  if (ImGui::Button(trLabel("lessons.play", "lesson_play").c_str())) playLessonToEnd(id, kRecordSpeeds[recordSpeedIndex_], false);
  ImGui::EndDisabled();
  mark("lesson.play");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("lessons.play_tip"));
  ImGui::BeginDisabled(!why.empty() || recording_);
  if (ImGui::Button(trLabel("rec.lesson", "lesson_record").c_str()))
    playLessonToEnd(id, kRecordSpeeds[recordSpeedIndex_], true);
  ImGui::EndDisabled();
  mark("lesson.record");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    if (!why.empty()) ImGui::SetTooltip(tr("rec.cannot_tip"), trText(why).c_str());
    else ImGui::SetTooltip("%s", tr("rec.lesson_tip"));
  }
  const float comboW = ImGui::GetFontSize() * 5;
  sameLineIfFits(comboW + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(tr("rec.speed")).x);
  ImGui::SetNextItemWidth(comboW);
  if (ImGui::BeginCombo(trLabel("rec.speed", "record_speed").c_str(), kRecordSpeedNames[recordSpeedIndex_])) {
    for (int i = 0; i < kRecordSpeedCount; ++i) {  // each choice named, so a test taps it as a student does
      if (ImGui::Selectable(kRecordSpeedNames[i], i == recordSpeedIndex_)) recordSpeedIndex_ = i;
      mark("lesson.record_speed." + std::to_string(i));
    }
    ImGui::EndCombo();
  }
  mark("lesson.record_speed");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("rec.speed_tip"));
  if (!why.empty()) textWrappedDisabledF(tr("rec.unsupported"), trText(why).c_str());  // said on touch screens too
}

}  // namespace fivebar::ui
