// Permalink codec (permalink.hpp): scenario ↔ "#v1=" + base64url(compact JSON).
#include "io/permalink.hpp"

#include "io/utf8.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace fivebar {

namespace {

const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

int valueOf(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '-') return 62;
  if (c == '_') return 63;
  return -1;
}

std::string printable(unsigned char c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// Deepest [ / { nesting of a JSON text, outside strings; stops counting past `limit`.
int jsonDepth(const std::string& text, int limit) {
  int depth = 0, maxDepth = 0;
  bool inString = false, escape = false;
  for (const char ch : text) {
    if (inString) {
      if (escape) escape = false;
      else if (ch == '\\') escape = true;
      else if (ch == '"') inString = false;
      continue;
    }
    if (ch == '"') inString = true;
    else if (ch == '[' || ch == '{') {
      if (++depth > maxDepth) maxDepth = depth;
      if (maxDepth > limit) return maxDepth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return maxDepth;
}

// Well-formed UTF-8 (io/utf8.hpp) from the first byte to the last.
bool validUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const auto* const end = p + s.size();
  while (p < end) {
    const utf8::Sequence q = utf8::scan(p, end);
    if (!q.wellFormed) return false;
    p += q.length;
  }
  return true;
}

}  // namespace

std::string encodeBase64Url(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() * 4 + 2) / 3);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                            (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                            static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
  } else if (rest == 2) {
    const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                            (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
  }
  return out;
}

bool decodeBase64Url(const std::string& text, std::string& bytes, std::string& message) {
  bytes.clear();
  if (text.size() % 4 == 1) {
    message = "the link is truncated (" + std::to_string(text.size()) +
              " base64url characters cannot encode whole bytes)";
    return false;
  }
  bytes.reserve(text.size() * 3 / 4);
  std::uint32_t acc = 0;
  int bits = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int v = valueOf(c);
    if (v < 0) {
      message = "the link has a character that is not base64url, " + printable(c) + " at position " +
                std::to_string(i + 1) + (c == '=' ? " (padding '=' is not used)" : "");
      return false;
    }
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((acc >> bits) & 0xff);
      acc &= (1u << bits) - 1u;
    }
  }
  if (acc != 0) {
    message = "the link is damaged: its last character carries bits that belong to no byte";
    return false;
  }
  return true;
}

std::string encodePermalink(const Scenario& s) {
  return std::string(kPermalinkPrefix) + encodeBase64Url(serialiseScenarioCompact(s));
}

PermalinkDecode decodePermalink(const std::string& fragment) {
  PermalinkDecode out;
  if (fragment.empty() || fragment == "#") {
    out.empty = true;
    return out;
  }
  if (fragment.size() > kMaxFragmentBytes) {
    out.message = "the link is too long: " + std::to_string(fragment.size()) + " characters > " +
                  std::to_string(kMaxFragmentBytes) + " (64 KB)";
    return out;
  }
  const std::string body = fragment[0] == '#' ? fragment.substr(1) : fragment;
  // "#v2=" (written since the run snapshot) and "#v1=" (older links) carry the same encoding;
  // the scenario's own "version" says what it holds.
  std::string prefix;
  for (const char* p : {kPermalinkPrefix, kPermalinkPrefixV1})
    if (body.compare(0, std::strlen(p) - 1, p + 1) == 0) prefix = p + 1;
  if (prefix.empty()) {
    if (body.size() > 1 && body[0] == 'v' && body.find('=') != std::string::npos &&
        body.find('=') < 8)
      out.message = "the link is of version '" + body.substr(1, body.find('=') - 1) +
                    "', this Five-Bar Lab reads versions 1 and 2 ('#v1=…', '#v2=…')";
    else
      out.message = "not a Five-Bar Lab link (it must start with '#v2=' or '#v1=')";
    return out;
  }
  std::string json, why;
  if (!decodeBase64Url(body.substr(prefix.size()), json, why)) {
    out.message = why;
    return out;
  }
  if (json.empty()) {
    out.message = "the link is empty after '#" + prefix + "'";
    return out;
  }
  if (!validUtf8(json)) {
    out.message = "the link's data is not UTF-8 text";
    return out;
  }
  if (jsonDepth(json, kMaxPermalinkDepth) > kMaxPermalinkDepth) {
    out.message = "the link's data is nested deeper than " + std::to_string(kMaxPermalinkDepth) + " levels";
    return out;
  }
  const ScenarioParse p = parseScenario(json);
  if (!p.ok) {
    out.message = "the link's scenario is invalid: " + p.message;
    return out;
  }
  out.ok = true;
  out.scenario = p.scenario;
  return out;
}

}  // namespace fivebar
