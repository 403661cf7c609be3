// json::parse and json::Value (io/json_value.hpp), checked against nlohmann-json as an
// independent reader: the same texts accepted and rejected, the same document read (its dump
// is nlohmann's dump of nlohmann's reading), and the errors of our own rules (depth,
// duplicate keys) with the place of a syntax error.
#include "io/json_value.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <random>
#include <string>
#include <vector>

using fivebar::json::parse;
using fivebar::json::ParseError;
using fivebar::json::ParseResult;
using fivebar::json::Value;

namespace {

constexpr int kDeep = 10000;  // no depth limit in the comparisons with nlohmann (it has none)

// nlohmann's reading of text: accepted, and its dump.
bool nlohmannReads(const std::string& text, std::string& dump) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
  if (j.is_discarded()) return false;
  dump = j.dump();
  return true;
}

// Both readers agree on text: both reject it, or both read the same document. An object
// with a repeated key is ours to reject (nlohmann keeps one of the values): it must be
// valid JSON to nlohmann then.
void agree(const std::string& text) {
  INFO("text: " << text);
  Value v;
  const ParseResult r = parse(text, kDeep, v);
  std::string theirs;
  const bool ok = nlohmannReads(text, theirs);
  if (r.error == ParseError::DuplicateKey) {
    CHECK(ok);
    return;
  }
  INFO("ours: " << r.message);
  REQUIRE(r.ok() == ok);
  if (ok) CHECK(v.dump() == theirs);
}

}  // namespace

TEST_CASE("json value: valid texts read as nlohmann reads them") {
  const char* texts[] = {
      "{}", "[]", "0", "-0", "-0.0", "1.0", "1", "-1", "0.5", "1e3", "1E+3", "1e-7", "2.5e-308", "5e-324",
      "1e-400", "123456789012345678", "9223372036854775807", "9223372036854775808", "-9223372036854775808",
      "-9223372036854775809", "18446744073709551615", "18446744073709551616", "1234567890123456789012345",
      "true", "false", "null", "\"\"", "\"a\\\"b\\\\c\\/d\\b\\f\\n\\r\\t\"", "\"\\u0000\\u001f\\u00e9\\u20AC\"",
      "\"\\ud83d\\ude00\"", "\"θ1 ≤ 1.2 rad — ✓ 😀\"", "\"\x7f\"",
      " \t\r\n{ \"a\" : [ 1 , 2.5 , { } , [ ] ] , \"b\" : { \"c\" : null } } \n",
      "{\"z\":1,\"a\":2,\"m\":{\"y\":[true,false],\"b\":\"x\"}}",
      "\xEF\xBB\xBF{\"bom\":true}",
      "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
  };
  for (const char* t : texts) agree(t);
  Value v;
  REQUIRE(parse(R"({"version": 2, "l": [0.2, -3], "s": "+", "ok": true, "n": null})", 64, v).ok());
  CHECK(v.is_object());
  CHECK(v.size() == 5);
  CHECK(v["version"].is_number_integer());
  CHECK(v["version"].get<long long>() == 2);
  CHECK(v["l"].is_array());
  CHECK(v["l"][0].get<double>() == 0.2);
  CHECK(v["l"][1].get<int>() == -3);
  CHECK_FALSE(v["l"][0].is_number_integer());
  CHECK(v["l"][2].is_null());   // past the end
  CHECK(v["missing"].is_null());
  CHECK_FALSE(v.contains("missing"));
  CHECK(v["s"].get<std::string>() == "+");
  CHECK(v["ok"].get<bool>());
  CHECK(v["n"].is_null());
  CHECK(v.contains("n"));
  std::vector<std::string> keys;
  for (auto it = v.begin(); it != v.end(); ++it) keys.push_back(it.key());
  CHECK(keys == std::vector<std::string>{"version", "l", "s", "ok", "n"});
  CHECK(v.dump(2) == nlohmann::ordered_json::parse(v.dump()).dump(2));
}

TEST_CASE("json value: invalid texts are refused, as nlohmann refuses them") {
  const std::string texts[] = {
      "", " ", "{", "}", "[", "[1,]", "{\"a\":1,}", "{,}", "{\"a\" 1}", "{\"a\":}", "{1:2}", "{'a':1}", "[1 2]",
      "01", "-", "-a", "1.", ".5", "1e", "1e+", "+1", "0x10", "NaN", "Infinity", "-Infinity", "1e999", "-1e400",
      "tru", "nul", "falsey", "True", "\"abc", "\"\\x\"", "\"\\u12\"", "\"\\u12G4\"", "\"\\udc00\"", "\"\\ud800\"",
      "\"\\ud800x\"", "\"\\ud800\\u0041\"", "\"a\nb\"", "\"a\tb\"", std::string("\"a\0b\"", 5), "\"\xff\"",
      "\"\xc0\xaf\"", "\"\xe0\x80\xaf\"", "\"\xed\xa0\x80\"", "\"\xf4\x90\x80\x80\"", "\"\xc3\"", "\"\xe2\x82\"",
      "{} {}", "{}x", "[1] // comment", "/* c */ {}", "\xEF\xBB{}", "\xEF\xBB\xBF",
  };
  for (const std::string& t : texts) {
    agree(t);
    Value v;
    CHECK_FALSE(parse(t, kDeep, v).ok());
  }
}

TEST_CASE("json value: a syntax error says the line and column where it is") {
  const struct { const char* text; const char* message; } cases[] = {
      {"{\"a\":1,,}", "line 1, column 8: expected '\"' to start a key, got ','"},
      {"{\n  \"a\": [1, 2\n  \"b\": 3\n}", "line 3, column 3: expected ',' or ']' in an array, got '\"'"},
      {"{\"l1\": 1e999}", "line 1, column 8: number overflow parsing '1e999'"},
      {"{\"l1\": NaN}", "line 1, column 8: expected a value, got 'N'"},
      {"{\"s\": \"\xff\"}", "line 1, column 8: invalid UTF-8 in a string"},
      {"", "line 1, column 1: expected a value, got the end of the text"},
      {"{} \x01", "line 1, column 4: expected the end of the text after the value, got byte 0x01"},
  };
  for (const auto& c : cases) {
    INFO(c.text);
    Value v;
    const ParseResult r = parse(c.text, 64, v);
    CHECK(r.error == ParseError::Syntax);
    CHECK(r.message == c.message);
  }
}

TEST_CASE("json value: nesting is bounded and a key may not repeat") {
  const auto nested = [](int n) { return std::string(static_cast<std::size_t>(n), '[') + std::string(static_cast<std::size_t>(n), ']'); };
  Value v;
  CHECK(parse(nested(64), 64, v).ok());
  const ParseResult deep = parse(nested(65), 64, v);
  CHECK(deep.error == ParseError::TooDeep);
  CHECK(deep.message == "nesting deeper than 64 levels");
  CHECK(parse("{\"a\":" + nested(64) + "}", 64, v).error == ParseError::TooDeep);
  // 200,000 levels stop at the limit, without using the stack for them.
  CHECK(parse(nested(200000), 64, v).error == ParseError::TooDeep);

  ParseResult r = parse(R"({"a": 1, "b": {"c": 1, "c": 2}, "a": 3})", 64, v);
  CHECK(r.error == ParseError::DuplicateKey);
  CHECK(r.message == "c");  // the first repeat in reading order
  std::string big = "{";
  for (int i = 0; i < 1000; ++i) big += "\"k" + std::to_string(i) + "\":" + std::to_string(i) + ",";
  CHECK(parse(big + "\"k999\":0}", 64, v).error == ParseError::DuplicateKey);  // past the scanned few
  CHECK(parse(big + "\"k1000\":0}", 64, v).ok());
  CHECK(v.size() == 1001);

  // A failed parse leaves the value as it was.
  Value kept;
  REQUIRE(parse("[1]", 64, kept).ok());
  CHECK_FALSE(parse("[2,", 64, kept).ok());
  CHECK(kept.dump() == "[1]");
}

TEST_CASE("json value: 30,000 mutated texts are read as nlohmann reads them") {
  const std::string seeds[] = {
      R"({"version": 2, "design": {"l1": 0.2, "l2": 0.2}, "events": [{"t": 60.0, "force": [-9.2, -3.9]}], "lab": {"lang": "es", "views": {}}})",
      R"([1, -0.5e-3, "θ\u00e9\ud83d\ude00\n", true, false, null, [], {}, 12345678901234567890])",
      R"({"robot": "3-RRR", "initial": {"pose": [0.1, 0.2, 0.3], "working": ["+", "-", "+"]}})",
  };
  const std::string alphabet = "{}[],:\"\\ -+.0123456789eEtrufalsn\n\xff\xc3\xa9\xed\xa0";
  std::mt19937 rng(2026);
  for (int i = 0; i < 30000; ++i) {
    std::string t = seeds[static_cast<std::size_t>(i) % 3];
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = rng() % t.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: t[at] = c; break;
        case 1: t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), c); break;
        default: t.erase(at, 1); break;
      }
    }
    agree(t);
  }
}
