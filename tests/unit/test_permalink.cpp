// Permalinks (src/io/permalink.hpp): exact round trips (every lesson, a scenario with a rich
// "lab" object, random valid scenarios), base64url against RFC 4648 vectors, and strict,
// bounded decoding of hostile fragments — each a clear message, never a crash — plus a
// deterministic mini-fuzz of random and mutated fragments.
#include "io/permalink.hpp"

#include "io/lessons.hpp"
#include "io/scenario.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <random>
#include <string>

using namespace fivebar;

namespace {

constexpr int kFuzzRandom = 3000;   // random fragments
constexpr int kFuzzMutated = 3000;  // single/multi-byte mutations of valid fragments
constexpr std::uint32_t kFuzzSeed = 20190910u;

std::string b64(const std::string& s) { return encodeBase64Url(s); }
std::string link(const std::string& json) { return std::string(kPermalinkPrefix) + b64(json); }

std::string decodeMessage(const std::string& fragment) {
  const PermalinkDecode d = decodePermalink(fragment);
  REQUIRE_FALSE(d.ok);
  REQUIRE_FALSE(d.empty);
  REQUIRE_FALSE(d.message.empty());
  return d.message;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("base64url: RFC 4648 test vectors, URL-safe alphabet, no padding") {
  const char* in[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
  const char* out[] = {"", "Zg", "Zm8", "Zm9v", "Zm9vYg", "Zm9vYmE", "Zm9vYmFy"};
  for (int i = 0; i < 7; ++i) {
    CHECK(encodeBase64Url(in[i]) == out[i]);
    std::string back, msg;
    CHECK(decodeBase64Url(out[i], back, msg));
    CHECK(back == in[i]);
  }
  CHECK(encodeBase64Url(std::string("\xfb\xff\xfe", 3)) == "-__-");
  std::string all;
  for (int c = 0; c < 256; ++c) all += static_cast<char>(c);
  std::string back, msg;
  REQUIRE(decodeBase64Url(encodeBase64Url(all), back, msg));
  CHECK(back == all);
  CHECK_FALSE(decodeBase64Url("Zh", back, msg));  // nonzero unused bits: not canonical
  CHECK(contains(msg, "damaged"));
  CHECK_FALSE(decodeBase64Url("Zm9vYg==", back, msg));
  CHECK(contains(msg, "padding"));
  CHECK_FALSE(decodeBase64Url("Zm9v+g", back, msg));
  CHECK(contains(msg, "'+' at position 5"));
}

TEST_CASE("permalink: every lesson round-trips exactly, lab JSON included") {
  for (const Lesson& l : lessons()) {
    const std::string f = encodePermalink(l.scenario);
    INFO(l.id << " " << f.size() << " chars");
    CHECK(f.rfind("#v2=", 0) == 0);
    CHECK(permalinkFits(f));
    CHECK(f.find_first_not_of("#=ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_") ==
          std::string::npos);
    const PermalinkDecode d = decodePermalink(f);
    INFO(d.message);
    REQUIRE(d.ok);
    CHECK(d.scenario == l.scenario);
    CHECK(d.scenario.lab == l.scenario.lab);
    CHECK(encodePermalink(d.scenario) == f);  // canonical: one link per state
    CHECK(decodePermalink(f.substr(1)).ok);   // without '#'
  }
}

TEST_CASE("permalink: a scenario with views, P start, computed torque and many events round-trips") {
  const std::string text = R"({
    "design": {"l1": 0.21, "l2": 0.19, "l3": 0.2, "l4": 0.2, "l5": 0.47},
    "dynamics": {"mass": [0.5, 0.6, 0.5, 0.4], "friction": {"A1": 0.001, "A2": 0, "B1": 0.0005, "B2": 0.0005, "P": 0}},
    "control": {"type": "computed_torque", "P": [100, 90], "I": [50, 40], "D": [20, 19], "torque_limit": [5, 0]},
    "dt": 0.0005,
    "initial": {"P": [0.24, 0.3], "working": ["-", "+"], "omega": [0.1, -0.2]},
    "events": [{"t": 0, "setpoint": [1.0, 2.6]}, {"t": 1.5, "force": [0.1, -0.30000000000000004]},
               {"t": 1.5, "setpoint": [1.1, 2.5], "force": [0, 0]}],
    "duration": 3, "output_dt": 0.0015,
    "lab": {"mode": "inverse", "tab": "Design", "running": false, "speed": 2.5, "theme": "light",
            "views": {"mechanism": {"center": [0.24, 0.1], "ppu": 1234.5678901234567},
                      "joint": {"center": [3.14159, 3.14159], "ppu": 80}},
            "note": "unicode θ₁ → ✓ and \"quotes\" <b>not html</b>", "n": [1, 2.5, -3e-300, true, null]}
  })";
  const ScenarioParse p = parseScenario(text);
  INFO(p.message);
  REQUIRE(p.ok);
  const std::string f = encodePermalink(p.scenario);
  const PermalinkDecode d = decodePermalink(f);
  INFO(d.message);
  REQUIRE(d.ok);
  CHECK(d.scenario == p.scenario);
  CHECK(d.scenario.lab == p.scenario.lab);
  CHECK(nlohmann::ordered_json::parse(d.scenario.lab)["views"]["mechanism"]["ppu"].get<double>() ==
        1234.5678901234567);
  // a lab text written with spaces is canonicalised once, then stable
  Scenario spaced = p.scenario;
  spaced.lab = "{ \"mode\" : \"forward\" }";
  const PermalinkDecode ds = decodePermalink(encodePermalink(spaced));
  REQUIRE(ds.ok);
  CHECK(ds.scenario.lab == "{\"mode\":\"forward\"}");
  // a lab text that is not a JSON object (only code can set one) is left out of the link and the file
  for (const char* bad : {"not json", "[1, 2]", "{\"mode\": "}) {
    Scenario broken = p.scenario;
    broken.lab = bad;
    const PermalinkDecode db = decodePermalink(encodePermalink(broken));
    REQUIRE(db.ok);
    CHECK(db.scenario.lab.empty());
    CHECK(serialiseScenario(broken).find("\"lab\"") == std::string::npos);
  }
}

TEST_CASE("permalink: random valid scenarios round-trip bit for bit") {
  std::mt19937 rng(kFuzzSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int tested = 0;
  for (int i = 0; i < 200; ++i) {
    Scenario s;
    s.model.design.l1 = 0.15 + 0.1 * u(rng);
    s.model.design.l4 = 0.15 + 0.1 * u(rng);
    s.model.dynamics.mass[1] = 0.3 + u(rng);
    s.model.control.P[0] = 5 + 10 * u(rng);
    s.initial.theta = Vec2(1.1 + 0.2 * u(rng), 1.9 + 0.2 * u(rng));
    s.initial.omega = Vec2(u(rng) - 0.5, u(rng) - 0.5);
    Event e;
    e.t = 0.001 * std::floor(1000 * u(rng));
    e.hasForce = true;
    e.force = Vec2(20 * u(rng) - 10, 20 * u(rng) - 10);
    s.events = {e};
    s.duration = 2.0;
    s.lab = nlohmann::ordered_json{{"speed", u(rng)}, {"x", u(rng) * 1e-300}}.dump();
    const ScenarioParse valid = parseScenario(serialiseScenario(s));
    if (!valid.ok) continue;  // e.g. an unreachable random start
    ++tested;
    const PermalinkDecode d = decodePermalink(encodePermalink(valid.scenario));
    INFO(d.message);
    REQUIRE(d.ok);
    CHECK(d.scenario == valid.scenario);
  }
  CHECK(tested > 150);
}

TEST_CASE("permalink: empty, foreign, malformed, truncated and oversized fragments") {
  CHECK(decodePermalink("").empty);
  CHECK(decodePermalink("#").empty);
  CHECK_FALSE(decodePermalink("#").ok);
  CHECK(contains(decodeMessage("#section-2"), "not a Five-Bar Lab link"));
  CHECK(contains(decodeMessage("#v3=abcd"), "version '3'"));
  CHECK(contains(decodeMessage("#v1="), "empty"));
  CHECK(contains(decodeMessage("#v1=eyJ*"), "not base64url"));
  CHECK(contains(decodeMessage("#v1=eyJ%22"), "'%' at position 4"));
  CHECK(contains(decodeMessage("#v1=e yJ"), "' ' at position 2"));
  const std::string good = encodePermalink(findLesson("fig7-parallel-force")->scenario);
  // truncated at every length: never ok, always a message
  for (std::size_t n = 4; n < good.size(); n += 7) {
    const PermalinkDecode d = decodePermalink(good.substr(0, n));
    CHECK_FALSE(d.ok);
    CHECK_FALSE(d.message.empty());
  }
  CHECK(contains(decodeMessage(good.substr(0, 4 + 4 * 20 + 1)), "truncated"));
  const std::size_t half = (good.size() - 4) / 2 / 4 * 4;  // whole base64 groups: whole bytes
  CHECK(contains(decodeMessage(good.substr(0, 4 + half)), "not valid JSON"));
  // oversized: refused before any decoding
  CHECK(contains(decodeMessage("#v1=" + std::string(kMaxFragmentBytes, 'A')), "too long"));
  CHECK(contains(decodeMessage(std::string(10 * kMaxFragmentBytes, '#')), "65536"));
}

TEST_CASE("permalink: type confusion, bad values and hostile JSON give messages naming the problem") {
  CHECK(contains(decodeMessage(link("[1,2,3]")), "must be an object"));
  CHECK(contains(decodeMessage(link("\"hello\"")), "must be an object"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l1\":\"0.2\"}}")), "design.l1: must be a number"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l1\":1e999}}")), "not valid JSON"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l1\":NaN}}")), "not valid JSON"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l1\":Infinity}}")), "not valid JSON"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l1\":1e300}}")), "design.l1: must be a finite number"));
  CHECK(contains(decodeMessage(link("{\"control\":{\"P\":[1,2,3]}}")), "control.P: must be an array of 2"));
  CHECK(contains(decodeMessage(link("{\"evil\":1}")), "evil: unknown key"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l6\":1}}")), "design.l6: unknown key"));
  CHECK(contains(decodeMessage(link("{\"lab\":[1]}")), "lab: must be an object"));
  CHECK(contains(decodeMessage(link("{\"duration\":5,\"duration\":6}")), "duplicate key"));
  CHECK(contains(decodeMessage(link("{\"events\":[{\"t\":1,\"setpoint\":[9,9]}]}")), "events[0]"));
  CHECK(contains(decodeMessage(link("{\"design\":{\"l5\":5}}")), "design"));
  CHECK(contains(decodeMessage(link("{} trailing")), "not valid JSON"));
  CHECK(contains(decodeMessage(link(std::string("{\"lab\":{\"a\":\"\xff\"}}"))), "not UTF-8"));
  CHECK(contains(decodeMessage(link(std::string("{\"lab\":{\"a\":\"\xed\xa0\x80\"}}"))), "not UTF-8"));
  CHECK(contains(decodeMessage(link(std::string("{\"lab\":{\"a\":\"x\0y\"}}", 19))), "not valid JSON"));
  // deep nesting: refused before parsing, even when it fits in 64 KB
  std::string deep = "{\"lab\":{\"a\":";
  for (int i = 0; i < 20000; ++i) deep += '[';
  CHECK(contains(decodeMessage(link(deep)), "nested deeper than 32"));
  // nesting inside a string does not count
  std::string brackets = "{\"lab\":{\"a\":\"" + std::string(1000, '[') + "\"}}";
  CHECK(decodePermalink(link(brackets)).ok);
  // a huge number of keys/values inside the size limit is merely slow-free and accepted
  std::string many = "{\"lab\":{\"v\":[";
  for (int i = 0; i < 8000; ++i) many += (i ? ",1" : "1");
  many += "]}}";
  CHECK(decodePermalink(link(many)).ok);
}

TEST_CASE("permalink mini-fuzz: random and mutated fragments never crash, always ok or a message") {
  std::mt19937 rng(kFuzzSeed);
  const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_=#%+/ \x01\xff";
  std::vector<std::string> seeds;
  for (const Lesson& l : lessons()) seeds.push_back(encodePermalink(l.scenario));
  int ok = 0, rejected = 0;
  auto judge = [&](const std::string& f) {
    const PermalinkDecode d = decodePermalink(f);
    if (d.ok) {
      ++ok;
      // whatever decodes is a valid scenario that re-encodes and decodes to itself
      const PermalinkDecode again = decodePermalink(encodePermalink(d.scenario));
      REQUIRE(again.ok);
      CHECK(again.scenario == d.scenario);
    } else {
      ++rejected;
      REQUIRE((d.empty || !d.message.empty()));
    }
  };
  for (int i = 0; i < kFuzzRandom; ++i) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 300)(rng);
    std::string f = i % 2 ? "#v1=" : "";
    for (std::size_t k = 0; k < n; ++k)
      f += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    judge(f);
  }
  // mutations of the decoded JSON (re-encoded, so they reach the JSON/scenario layer) and of
  // the base64 text itself
  for (int i = 0; i < kFuzzMutated; ++i) {
    const std::string& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    std::string json, msg;
    REQUIRE(decodeBase64Url(seed.substr(4), json, msg));
    const int edits = 1 + i % 4;
    std::string target = i % 3 == 0 ? seed : json;
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = std::uniform_int_distribution<std::size_t>(0, target.size() - 1)(rng);
      switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
        case 0: target[pos] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)); break;
        case 1: target.erase(pos, std::uniform_int_distribution<std::size_t>(1, 8)(rng)); break;
        case 2: target.insert(pos, 1, "{}[]\",:0123456789.e-+"[std::uniform_int_distribution<int>(0, 21)(rng)]); break;
        case 3: target.insert(pos, target.substr(pos, std::uniform_int_distribution<std::size_t>(1, 40)(rng))); break;
        default: if (pos + 1 < target.size()) std::swap(target[pos], target[pos + 1]); break;
      }
      if (target.empty()) target = "x";
    }
    judge(i % 3 == 0 ? target : link(target));
  }
  INFO("ok " << ok << ", rejected " << rejected);
  CHECK(ok + rejected == kFuzzRandom + kFuzzMutated);
  CHECK(rejected > kFuzzRandom);  // nearly everything random is refused
  CHECK(ok > 0);                  // some mutations (e.g. a digit) stay valid
}
