// Keys of the plain-words explanations shown as tooltips (paper Sections II and III-A) and of
// the welcome card; their texts are in the string table (src/ui/lang/*.json, strings.hpp).
#pragma once

namespace fivebar::ui::help {

inline constexpr const char* kXdot = "help.xdot";
inline constexpr const char* kF = "help.f";
inline constexpr const char* kQdot = "help.qdot";
inline constexpr const char* kTau = "help.tau";
inline constexpr const char* kSerial = "help.serial";
inline constexpr const char* kParallel = "help.parallel";
inline constexpr const char* kWorkspace = "help.workspace";
inline constexpr const char* kJointRegion = "help.joint_region";
inline constexpr const char* kGhost = "help.ghost";
inline constexpr const char* kForce = "help.force";
inline constexpr const char* kSetpoint = "help.setpoint";
inline constexpr const char* kTrace = "help.trace";
inline constexpr const char* kMap = "help.map";
inline constexpr const char* kForcePreview = "help.force_preview";
inline constexpr const char* kRobot = "help.robot";

// The welcome card (first visit, and Help / H / ? at any time).
inline constexpr const char* kWelcomeWhat = "welcome.what";
inline constexpr const char* kWelcomeStart = "welcome.start";
inline constexpr const char* kWelcomeGestures = "welcome.gestures";
inline constexpr const char* kWelcomeKeys = "welcome.keys";

struct Property {
  const char* name;  // the paper's name, the same in every language
  const char* text;  // key of its explanation
};
inline constexpr Property kProperties[8] = {
    {"S1v", "prop.S1v"}, {"S1f", "prop.S1f"}, {"S2v", "prop.S2v"}, {"S2f", "prop.S2f"},
    {"P1v", "prop.P1v"}, {"P1f", "prop.P1f"}, {"P2v", "prop.P2v"}, {"P2f", "prop.P2f"},
};

}  // namespace fivebar::ui::help
