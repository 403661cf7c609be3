// libFuzzer target: the scenario parser. parseScenario must never crash; when it accepts,
// the message is empty, and serialiseScenario → parseScenario gives back an equal Scenario
// whose own serialisation is the same text (the save format is a fixed point).
#include "io/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fivebar::ScenarioParse p = fivebar::parseScenario(text);
  if (!p.ok) {
    if (p.message.empty()) fail("rejected without a message", text);
    return 0;
  }
  if (!p.message.empty()) fail("accepted with a message", p.message);
  const std::string saved = fivebar::serialiseScenario(p.scenario);
  const fivebar::ScenarioParse back = fivebar::parseScenario(saved);
  if (!back.ok) fail("its own serialisation is rejected", back.message + "\n" + saved);
  if (back.scenario != p.scenario) fail("round trip changed the scenario", saved);
  if (fivebar::serialiseScenario(back.scenario) != saved) fail("serialisation is not a fixed point", saved);
  return 0;
}
