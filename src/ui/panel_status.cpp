// Status line: the one classification (fivebar/classification.hpp) with its proximity meter,
// det A and det B, where the setpoint lies (free, on the serial or the parallel locus, with its
// residual det), simulated time, frame rate and the last message (dimmed once old).
#include "fivebar/locus_point.hpp"
#include "ui/app.hpp"
#include "ui/strings.hpp"
#include "ui/widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fivebar::ui {

namespace {
constexpr double kMessageFreshSeconds = 8.0;  // then the message dims; it stays until the next one

// The last message stays on the status line (dimmed once old) rather than vanishing: a line
// that goes away by itself reflows the panel under a finger about to tap.
ImU32 messageColour(const Message& m, double now, const Palette& pal) {
  if (now - m.wallTime >= kMessageFreshSeconds) return pal.textDim;
  return m.severity == Severity::Error ? pal.error : m.severity == Severity::Warning ? pal.warning : pal.text;
}

// A proximity with enough digits to tell it from 0 (the meter of issue 13: "0.000" hid 3e-6).
void formatProximity(double p, char* buf, std::size_t n) {
  if (p <= 0.0) std::snprintf(buf, n, "%s", tr("status.on_it"));
  else if (p < 0.01) std::snprintf(buf, n, "%.1e", p);
  else std::snprintf(buf, n, "%.3f", p);
}
}  // namespace

const Message* App::refusalShown(const char* prefix) const {
  const Message* m = lab_.lastMessage();
  return m && m->severity == Severity::Error && m->text.rfind(prefix, 0) == 0 && lab_.unsuperseded(*m) ? m : nullptr;
}

void App::updateClassification() { status_ = classify(lab_.kinetostatics(), classifier_); }

void App::drawStatusLine() {
  updateClassification();  // after this frame's drags, so the line shows the pose drawn
  const Palette& pal = palette(opt_.theme);
  if (lab_.robot() == Robot::Rrr) {  // the 3-RRR: its exact classification, dets, slice cost, the message
    const rrr::Kinetostatics& rk = lab_.rrrKinetostatics();
    const ImU32 col = rk.h.kind == SingularityKind::Regular ? pal.ok
                    : rk.h.kind == SingularityKind::Parallel ? pal.parallel : pal.serial;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(col), "3-RRR %s", classificationText(rk.h.kind));
    mark("status.classification");
    auto fitsR = [](const char* text) { sameLineIfFits(ImGui::CalcTextSize(text).x); };
    char line[160];
    std::snprintf(line, sizeof line, "det A %+.3e  det B %+.3e", rk.m.detA, rk.m.detB);
    fitsR(line);
    ImGui::TextUnformatted(line);
    std::snprintf(line, sizeof line, "L %.4g m", rk.L);
    fitsR(line);
    ImGui::TextUnformatted(line);
    std::snprintf(line, sizeof line, tr("status.rrr_cost"), lab_.rrrSliceMs(), stats_.fps, stats_.lastFrameCpuMs);
    fitsR(line);
    ImGui::TextDisabled("%s", line);
    if (const Message* rm = lab_.lastMessage()) {
      const std::string shown = trText(rm->text);
      fitsR(shown.c_str());
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(messageColour(*rm, lab_.wallClock(), pal)));
      textWrappedF("%s", shown.c_str());  // a long message wraps on its own lines
      ImGui::PopStyleColor();
    }
    statusContentH_ = ImGui::GetCursorPosY() - ImGui::GetStyle().ItemSpacing.y;
    return;
  }
  const Kinetostatics& k = lab_.kinetostatics();
  const ImU32 kindCol = status_.kind == SingularityKind::Regular ? pal.ok
                      : status_.kind == SingularityKind::Parallel ? pal.parallel : pal.serial;
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kindCol), "%s", classificationText(status_.kind));
  mark("status.classification");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(tr("status.class_tip"), kSingularProximityTol, kSingularProximityTol * kSingularHysteresis,
                      status_.exact ? tr("status.exact") : "");
  // The line wraps where the next part would not fit (a phone): each part is measured first.
  auto fits = [](const char* text) { sameLineIfFits(ImGui::CalcTextSize(text).x); };
  char dets[96];
  std::snprintf(dets, sizeof dets, "det A %+.3e  det B %+.3e", k.m.detA, k.m.detB);
  fits(dets);
  ImGui::TextUnformatted(dets);
  sameLineIfFits(ImGui::GetFontSize() * 6);
  const float prox = static_cast<float>(status_.proximity);
  const bool near = status_.kind != SingularityKind::Regular;
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram,
                        ImGui::ColorConvertU32ToFloat4(near ? pal.error : prox < 0.2f ? pal.warning : pal.ok));
  char buf[48];
  formatProximity(status_.proximity, buf, sizeof buf);
  ImGui::ProgressBar(std::clamp(prox, 0.0f, 1.0f), ImVec2(ImGui::GetFontSize() * 6, 0), buf);
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(tr("status.meter_tip"), kSingularProximityTol);
  const SetpointPlace place = locateSetpoint(lab_.design(), lab_.setpoint(), lab_.branch().assembly);
  if (place.source == SetpointSource::Free) {
    fits(tr("status.sp_free"));
    ImGui::TextDisabled("%s", tr("status.sp_free"));
  } else {
    const bool serial = place.source == SetpointSource::Serial;
    char where[160];
    std::snprintf(where, sizeof where, tr("status.sp_on"), tr(serial ? "word.serial" : "word.parallel"));
    fits(where);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(serial ? pal.serial : pal.parallel), "%s", where);
    std::snprintf(where, sizeof where, "(%s %.1e)", serial ? "det B" : "det A", serial ? place.detB : place.detA);
    fits(where);
    ImGui::TextDisabled("%s", where);
  }
  mark("status.setpoint");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(tr("status.sp_tip"), kOnLocusTol, place.offset, place.detA, place.detB);
  char when[96];
  std::snprintf(when, sizeof when, "t = %.2f s %s", lab_.simTime(),
                lab_.running() ? tr("status.running") : lab_.simulationActive() ? tr("status.paused") : "");
  fits(when);
  ImGui::TextUnformatted(when);
  std::snprintf(when, sizeof when, "%.0f FPS %.2f ms", stats_.fps, stats_.lastFrameCpuMs);
  fits(when);
  ImGui::TextDisabled("%s", when);
  if (const ControlStatus cs = lab_.simOutputs().control; lab_.simulationActive() && (cs.saturated || cs.regularised)) {
    const char* law = tr(cs.regularised ? "status.regularised" : "status.limited");
    fits(law);  // where the law is not delivered exactly (the CSV's control_limited column)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(pal.warning), "%s", law);
  }
  if (const Message* m = lab_.lastMessage()) {
    const std::string shown = trText(m->text);
    fits(shown.c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(messageColour(*m, lab_.wallClock(), pal)));
    textWrappedF("%s", shown.c_str());  // a long message wraps on its own lines
    ImGui::PopStyleColor();
  }
  // The height the line took, for the next frame's layout (1 line on a wide screen).
  statusContentH_ = ImGui::GetCursorPosY() - ImGui::GetStyle().ItemSpacing.y;
}

}  // namespace fivebar::ui
