// A planted file for the lint's own test (tests/CMakeLists.txt, lint:ui_strings_planted): each
// call below shows bare English, so tests/lint/ui_literals.py must fail on this folder.
#include <imgui.h>
void planted(bool& on, bool running) {
  if (ImGui::Button("Start")) on = true;
  ImGui::Checkbox(running ? "Pause plots" : "Resume", &on);
  ImGui::SetTooltip("Drag the %s point", "P");
  ImGui::Text("det A %+.3e", 0.0);  // allowed: notation only
}
