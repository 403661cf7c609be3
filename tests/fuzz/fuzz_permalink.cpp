// libFuzzer target: the URL-fragment (permalink) decoder, src/io/permalink.hpp.
// First byte even: the rest is a fragment as typed in the address bar (exercises the prefix
// and base64url layers). Odd: the rest is the JSON payload, wrapped as "#v1=" + base64url, so
// the fuzzer reaches the scenario layer behind it. Invariants: no crash; a refusal has a
// message (or is the empty fragment); an accepted fragment's scenario re-encodes to a fragment
// that decodes to an equal scenario and re-encodes to the same text; base64url decoding is
// canonical (encode(decode(t)) == t).
#include "io/permalink.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n%s\n", what, detail.substr(0, 2000).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool payload = (data[0] & 1) != 0;
  const std::string fragment = payload ? std::string(fivebar::kPermalinkPrefix) + fivebar::encodeBase64Url(rest) : rest;

  if (!payload) {  // the base64url layer alone on arbitrary text
    std::string bytes, message;
    if (fivebar::decodeBase64Url(rest, bytes, message)) {
      if (fivebar::encodeBase64Url(bytes) != rest) fail("base64url decoding is not canonical", rest);
    } else if (message.empty()) {
      fail("base64url refusal without a message", rest);
    }
  }

  const fivebar::PermalinkDecode d = fivebar::decodePermalink(fragment);
  if (!d.ok) {
    if (!d.empty && d.message.empty()) fail("refused without a message", fragment);
    return 0;
  }
  if (d.empty) fail("ok and empty at once", fragment);
  const std::string again = fivebar::encodePermalink(d.scenario);
  const fivebar::PermalinkDecode back = fivebar::decodePermalink(again);
  if (!back.ok) fail("its own permalink is refused", back.message + "\n" + again);
  if (back.scenario != d.scenario) fail("round trip changed the scenario", again);
  if (fivebar::encodePermalink(back.scenario) != again) fail("encoding is not a fixed point", again);
  return 0;
}
