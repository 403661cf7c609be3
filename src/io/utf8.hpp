// UTF-8 as RFC 3629 defines it (no overlong forms, no surrogates, nothing above U+10FFFF):
// the one place that says what a well-formed sequence is, for the JSON reader (which refuses
// anything else) and the writer (which replaces it, so that what it writes reads back).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fivebar::utf8 {

// The sequence at p (p < end): its length and whether it is well-formed. An ill-formed one's
// length is its maximal subpart (Unicode §3.9: the longest prefix of a well-formed sequence,
// at least 1 byte), which is what one U+FFFD replaces.
struct Sequence {
  std::size_t length;
  bool wellFormed;
};
Sequence scan(const unsigned char* p, const unsigned char* end);

void append(std::string& s, std::uint32_t codePoint);  // its UTF-8 bytes

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

}  // namespace fivebar::utf8
