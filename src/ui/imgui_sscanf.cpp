// The sscanf Dear ImGui calls in the web build (cmake/FivebarApps.cmake renames its calls to
// fivebar_imgui_sscanf; native builds keep the C library's, and test it against this one).
// Why: musl's scanf machinery is 4.6 KB of wasm for a handful of formats (issue 12: wasm + js
// within 450 KB gzip). What ImGui 1.86 scans, and so all this reads: literal text, white space,
// %d %i %u %x %X (with a width, an l/ll/h/hh length) into int, long long or their unsigned
// kinds, %f %lf via strtod, %c and %n. Other conversions stop the scan. The return value
// follows sscanf: the number of items stored, or EOF when the input ends before the first one.
#include "ui/imgui_sscanf.hpp"

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace {

// Reads an integer of at most `width` characters (0: no limit) in `base` (0: C's prefixes).
bool scanInteger(const char*& s, int width, int base, unsigned long long& out, bool& negative) {
  const char* p = s;
  const char* end = width > 0 ? s + width : nullptr;
  const auto room = [&] { return end == nullptr || p < end; };
  negative = false;
  if (room() && (*p == '+' || *p == '-')) negative = *p++ == '-';
  if (base == 0) {
    base = 10;
    if (room() && *p == '0') base = 8;  // its 0 is then a digit
  }
  const bool hexPrefix = room() && *p == '0' && (end == nullptr || p + 1 < end) && (p[1] == 'x' || p[1] == 'X');
  if ((base == 8 || base == 16) && hexPrefix && std::isxdigit(static_cast<unsigned char>(p[2]))) {
    base = 16;
    p += 2;
  }
  unsigned long long v = 0;
  const char* digits = p;
  for (; room() && *p; ++p) {
    const int c = static_cast<unsigned char>(*p);
    const int d = std::isdigit(c) ? c - '0' : std::isxdigit(c) ? (std::tolower(c) - 'a' + 10) : 99;
    if (d >= base) break;
    v = v * static_cast<unsigned>(base) + static_cast<unsigned>(d);
  }
  if (p == digits) return false;
  out = v;
  s = p;
  return true;
}

int scan(const char* s, const char* f, va_list ap) {
  const char* const start = s;
  int stored = 0;
  const auto fail = [&] { return stored == 0 && *s == '\0' ? EOF : stored; };
  while (*f) {
    if (std::isspace(static_cast<unsigned char>(*f))) {
      while (std::isspace(static_cast<unsigned char>(*s))) ++s;
      ++f;
      continue;
    }
    if (*f != '%' || f[1] == '%') {
      if (*f == '%') ++f;
      if (*s != *f) return fail();
      ++s, ++f;
      continue;
    }
    ++f;
    int width = 0;
    while (std::isdigit(static_cast<unsigned char>(*f))) width = width * 10 + (*f++ - '0');
    int longs = 0, shorts = 0;
    for (; *f == 'l' || *f == 'h'; ++f) (*f == 'l' ? longs : shorts)++;
    const char conv = *f++;
    if (conv == 'n') { *va_arg(ap, int*) = static_cast<int>(s - start); continue; }
    if (conv == 'c') {
      if (*s == '\0') return fail();
      *va_arg(ap, char*) = *s++;
      ++stored;
      continue;
    }
    while (std::isspace(static_cast<unsigned char>(*s))) ++s;
    if (conv == 'f' || conv == 'e' || conv == 'g') {
      char* end = nullptr;
      const double v = std::strtod(s, &end);
      if (end == s) return fail();
      s = end;
      if (longs > 0) *va_arg(ap, double*) = v;
      else *va_arg(ap, float*) = static_cast<float>(v);
      ++stored;
      continue;
    }
    const int base = conv == 'd' || conv == 'u' ? 10 : conv == 'i' ? 0 : conv == 'x' || conv == 'X' ? 16 : -1;
    unsigned long long v = 0;
    bool negative = false;
    if (base < 0 || !scanInteger(s, width, base, v, negative)) return fail();
    const unsigned long long value = negative ? 0ull - v : v;
    if (longs >= 2) *va_arg(ap, unsigned long long*) = value;
    else if (longs == 1) *va_arg(ap, unsigned long*) = static_cast<unsigned long>(value);
    else if (shorts >= 2) *va_arg(ap, unsigned char*) = static_cast<unsigned char>(value);
    else if (shorts == 1) *va_arg(ap, unsigned short*) = static_cast<unsigned short>(value);
    else *va_arg(ap, unsigned*) = static_cast<unsigned>(value);
    ++stored;
  }
  return stored;
}

}  // namespace

extern "C" int fivebar_imgui_sscanf(const char* s, const char* format, ...) {
  va_list ap;
  va_start(ap, format);
  const int n = scan(s, format, ap);
  va_end(ap);
  return n;
}
