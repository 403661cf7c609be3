// The 3-RRR keys ↔ JSON, for the one scenario reader and writer (scenario.cpp). Internal to
// src/io: the keys and messages are described in rrr_scenario.hpp.
#pragma once

#include "io/json_reader.hpp"
#include "io/json_writer.hpp"
#include "io/rrr_scenario.hpp"

namespace fivebar {

// Reads the top-level object j ("robot" is "3-RRR", checked by the caller) into s, the "lab"
// object aside (the caller keeps its text); then resolves s.start. Errors go to r.
void readRrrScenario(json::Reader& r, const json::Json& j, RrrScenario& s);
// Writes the 3-RRR keys (not "version", "robot", "lab") into the object w has open.
void writeRrrScenario(const RrrScenario& s, json::Writer& w);

}  // namespace fivebar
