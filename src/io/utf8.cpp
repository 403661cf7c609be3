// UTF-8 sequences (utf8.hpp): a lead byte's length and the range of its first continuation
// byte (RFC 3629's table), then the continuations one by one.
#include "io/utf8.hpp"

namespace fivebar::utf8 {

Sequence scan(const unsigned char* p, const unsigned char* end) {
  const unsigned char c = p[0];
  if (c < 0x80) return {1, true};
  std::size_t n = 0;                      // continuation bytes
  unsigned char lo = 0x80, hi = 0xBF;     // the first one's range
  if (c >= 0xC2 && c <= 0xDF) n = 1;
  else if (c == 0xE0) { n = 2; lo = 0xA0; }
  else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) n = 2;
  else if (c == 0xED) { n = 2; hi = 0x9F; }  // not a surrogate
  else if (c == 0xF0) { n = 3; lo = 0x90; }
  else if (c >= 0xF1 && c <= 0xF3) n = 3;
  else if (c == 0xF4) { n = 3; hi = 0x8F; }  // not above U+10FFFF
  else return {1, false};                     // 80–C1 (a continuation, overlong), F5–FF
  for (std::size_t i = 1; i <= n; ++i) {
    const bool first = i == 1;
    if (p + i >= end || p[i] < (first ? lo : 0x80) || p[i] > (first ? hi : 0xBF)) return {i, false};
  }
  return {n + 1, true};
}

void append(std::string& s, std::uint32_t cp) {
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace fivebar::utf8
