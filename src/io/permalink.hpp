// Permalinks: the whole lab state (a Scenario, including its "lab" UI object) in the URL
// fragment, so that opening the link restores it exactly.
//
// Format, version 2 (version 1, "#v1=", is read too: same encoding, a version-1 scenario):
//   fragment = "#v2=" base64url( compact-JSON )
//   compact-JSON = the scenario file of tests/scenarios/SCHEMA.md (every key written, numbers
//                  in shortest round-trip form), without whitespace: serialiseScenario, then
//                  re-dumped compactly. UTF-8.
//   base64url    = RFC 4648 §5 alphabet A–Z a–z 0–9 '-' '_', no '=' padding, no line breaks;
//                  unused bits of the last character must be zero (one encoding per text).
// The fragment never reaches a server. No compression (none is available in the wasm build):
// a default scenario is about 0.6 KB of fragment.
//
// Decoding is strict and bounded: at most kMaxFragmentBytes of fragment, base64url checked
// character by character, the JSON nesting depth checked before parsing, then the same
// validation as a scenario file (parseScenario: unknown keys, wrong types, out-of-range
// numbers, NaN/Infinity text, huge numbers, impossible states → a message naming the key).
// It never throws and never crashes; on failure the caller keeps its current (default) state
// and shows the message.
#pragma once

#include "io/scenario.hpp"

#include <cstddef>
#include <string>

namespace fivebar {

constexpr std::size_t kMaxFragmentBytes = 64u * 1024u;  // longer fragments are refused
constexpr const char* kPermalinkPrefix = "#v2=";    // written
constexpr const char* kPermalinkPrefixV1 = "#v1=";  // still read
constexpr int kMaxPermalinkDepth = 32;  // JSON nesting (a scenario needs 4; "lab" views a few more)

// The fragment for a scenario, including the leading '#'. The "lab" text is re-dumped
// compactly (it already is when it came from parseScenario), so decode gives back an equal
// Scenario. May be longer than kMaxFragmentBytes only for a huge "lab" object: check
// permalinkFits() before offering the link.
std::string encodePermalink(const Scenario& s);
inline bool permalinkFits(const std::string& fragment) { return fragment.size() <= kMaxFragmentBytes; }

struct PermalinkDecode {
  bool ok = false;
  bool empty = false;    // no fragment at all ("" or "#"): not an error, use the defaults
  std::string message;   // what is wrong, in plain words, when !ok && !empty
  Scenario scenario;     // valid when ok
};
// Accepts the fragment with or without its leading '#' (location.hash has it).
PermalinkDecode decodePermalink(const std::string& fragment);

// The two layers, exposed for tests and tools.
std::string encodeBase64Url(const std::string& bytes);
// false with a message naming the position of the first bad character.
bool decodeBase64Url(const std::string& text, std::string& bytes, std::string& message);

}  // namespace fivebar
