// json::Writer (io/json_writer.hpp) writes the text nlohmann's dump() writes for the same
// document: numbers in their shortest round-trip form, NaN and ±inf as null, the same escapes.
#include "io/json_value.hpp"
#include "io/json_writer.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using fivebar::json::Writer;

TEST_CASE("json writer: numbers are written as nlohmann dumps them") {
  const double inf = std::numeric_limits<double>::infinity();
  const double cases[] = {0.0,    -0.0,   1.0,   -1.0,  0.1,    1.0 / 3.0, 1e-7,   1.5e-5, 123456789012.0,
                          1e15,   1e16,   1e17,  1e300, 5e-324, 2.5e-308,  0.481,  1.3508, -1.519e-01,
                          3.0f,   1.1f,   1e21,  1e22,  -2e-4,  std::nan(""), inf, -inf};
  for (const double v : cases) {
    INFO(v);
    Writer w;
    w.beginArray().value(v).endArray();
    CHECK(w.take() == nlohmann::ordered_json::array({v}).dump());
  }
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp10(-30, 30);
  for (int i = 0; i < 2000; ++i) {
    const double v = mant(rng) * std::pow(10.0, exp10(rng));
    Writer w;
    w.beginArray().value(v).endArray();
    const std::string text = w.take();
    CHECK(text == nlohmann::ordered_json::array({v}).dump());
    CHECK(nlohmann::json::parse(text)[0].get<double>() == v);  // round trip
  }
  const long long ints[] = {0, 1, -1, 2147483647LL, -2147483648LL, 9007199254740993LL,
                            std::numeric_limits<long long>::min()};
  for (const long long v : ints) {
    Writer w;
    w.beginArray().value(v).endArray();
    CHECK(w.take() == nlohmann::ordered_json::array({v}).dump());
  }
  Writer w;
  w.beginArray().value(std::numeric_limits<unsigned long long>::max()).value(7u).endArray();
  CHECK(w.take() == "[18446744073709551615,7]");
}

TEST_CASE("json writer: strings, nesting and keys in order, as nlohmann dumps them") {
  const std::string s = "a \"quoted\" \\ back\nslash\t\x01\x1f θ1 = 1.2 rad — ≤ ✓";
  Writer w;
  w.beginObject()
      .field("version", 1)
      .field("name", s)
      .field("ok", true)
      .field("no", false)
      .key("nothing").null()
      .key("nested").beginObject().field("x", 0.5).key("list").beginArray().value(1).value("two").beginArray()
      .endArray().beginObject().endObject().endArray().endObject()
      .key("empty").beginObject().endObject()
      .endObject();
  nlohmann::ordered_json j;
  j["version"] = 1;
  j["name"] = s;
  j["ok"] = true;
  j["no"] = false;
  j["nothing"] = nullptr;
  j["nested"] = {{"x", 0.5}, {"list", nlohmann::ordered_json::array({1, "two", nlohmann::ordered_json::array(),
                                                                      nlohmann::ordered_json::object()})}};
  j["empty"] = nlohmann::ordered_json::object();
  const std::string text = w.take();
  CHECK(text == j.dump());
  CHECK(nlohmann::ordered_json::parse(text) == j);
}

// Strings from valid characters and ill-formed pieces: a lone continuation, a truncated
// sequence, an overlong form, a surrogate, beyond U+10FFFF, any byte from 0x80.
TEST_CASE("json writer: ill-formed UTF-8 becomes U+FFFD as nlohmann's replace writes it, and reads back") {
  const std::vector<std::string> pieces = {"a", "Z ", "\"", "\n", "θ", "✓", "\xF0\x9D\x9C\x83", "\x80", "\xBF",
                                           "\xC0\xAF", "\xC2", "\xE2\x82", "\xE0\x80\x80", "\xED\xA0\x80",
                                           "\xF4\x90\x80\x80", "\xF0\x9D\x9C", "\xF8\x88\x80\x80\x80", "\xFF"};
  std::mt19937 rng(12);
  std::uniform_int_distribution<std::size_t> pick(0, pieces.size()), count(0, 12);
  int replaced = 0;
  for (int k = 0; k < 20000; ++k) {
    std::string s;
    for (std::size_t n = count(rng); n > 0; --n) {
      const std::size_t i = pick(rng);
      s += i < pieces.size() ? pieces[i] : std::string(1, static_cast<char>(0x80 + rng() % 0x80));
    }
    Writer w;
    w.beginObject().field(s, s).endObject();
    const std::string text = w.take();
    nlohmann::json j;
    j[s] = s;
    REQUIRE(text == j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    fivebar::json::Value read;
    REQUIRE(fivebar::json::parse(text, 8, read).ok());
    // the one member, key and value as nlohmann reads its own replaced text
    const nlohmann::json back = nlohmann::json::parse(text);
    REQUIRE(read.size() == 1);
    REQUIRE(read.contains(back.begin().key()));
    REQUIRE(read[back.begin().key()].get<std::string>() == back.begin()->get<std::string>());
    if (text.find("\xEF\xBF\xBD") != std::string::npos) ++replaced;
  }
  CHECK(replaced > 10000);  // most strings hold an ill-formed piece
}

TEST_CASE("json writer: numbers() and a document read earlier append arrays and values; take() empties it") {
  const double v[] = {1.0, -2.5, 1e-9};
  fivebar::json::Value inner;
  REQUIRE(fivebar::json::parse(R"({ "a" : 1 })", 8, inner).ok());
  Writer w;
  w.beginObject().key("v").numbers(v, 3).key("inner");
  fivebar::json::write(w, inner);
  w.field("after", "x").endObject();
  CHECK(w.take() == R"({"v":[1.0,-2.5,1e-09],"inner":{"a":1},"after":"x"})");
  CHECK(w.take().empty());
}

TEST_CASE("json writer: indented, as nlohmann's dump(2), with a nested document read earlier") {
  nlohmann::ordered_json lab;
  lab["theme"] = "dark";
  lab["views"] = {{"mechanism", {{"center", {0.2, 0.1}}, {"ppu", 1200.0}}}, {"empty", nlohmann::ordered_json::array()}};
  nlohmann::ordered_json j;
  j["version"] = 2;
  j["design"] = {{"l1", 0.2}, {"l2", 0.3}};
  j["events"] = nlohmann::ordered_json::array();
  j["list"] = {nlohmann::ordered_json::object(), {{"t", 60.0}, {"force", {-9.2, -3.9}}}};
  j["lab"] = lab;
  j["last"] = nullptr;
  for (const int indent : {2, 4, 0}) {
    INFO(indent);
    Writer w(indent);
    w.beginObject().field("version", 2);
    w.key("design").beginObject().field("l1", 0.2).field("l2", 0.3).endObject();
    w.key("events").beginArray().endArray();
    w.key("list").beginArray().beginObject().endObject().beginObject().field("t", 60.0);
    const double f[] = {-9.2, -3.9};
    w.key("force").numbers(f, 2).endObject().endArray();
    fivebar::json::Value read;
    REQUIRE(fivebar::json::parse(lab.dump(), 8, read).ok());
    fivebar::json::write(w.key("lab"), read);
    w.key("last").null().endObject();
    CHECK(w.take() == j.dump(indent));
  }
}
