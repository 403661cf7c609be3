// fivebar_imgui_sscanf (src/ui/imgui_sscanf.cpp, Dear ImGui's sscanf in the web build) against
// the C library's sscanf: the same count and the same values for every format ImGui 1.86
// scans (its .ini lines, the table settings, a slider's typed value, a colour's hex code, the GL
// backend's version strings),
// on good, partial, empty and malformed inputs. Left out: a bare "0x", and a 0x prefix cut by
// a field width: there the C libraries themselves differ (glibc reads "0x" as a hex float's
// start; musl, which this replaces, as a 0), and ImGui never scans such text for a value.
#include "ui/imgui_sscanf.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

const std::vector<std::string> kInputs = {
    "", " ", "0", "7", "-12", "+5", "  42  ", "3.25", "-0.5e-3", "1e400", "nan", "inf", "0x1F",
    "abc", "12abc", "1,2", "-3,  4", "Pos=60,-20", "Pos=60", "Size=300,200", "Collapsed=1", "Collapsed=x",
    "0x0000ABCD,4", "0x00000010,x", "RefScale=13.5", "Column 3 Width=120", "UserID=0x0000BEEF Visible=1",
    "Weight=0.25", "Order=2", "Sort=1^", "Sort=0v", "FF8000", "ff8000cc", "12345678", "ZZ", "9999999999",
    "-2147483648", "4294967295", "3.0 Mesa", "#version 300 es", "#version", "OpenGL ES 3.0"};

template <class T, class... Rest>
void compareOne(const char* format, const std::string& in) {
  T a[4] = {}, b[4] = {};
  const int n = fivebar_imgui_sscanf(in.c_str(), format, &a[0], &a[1], &a[2], &a[3]);
  const int m = std::sscanf(in.c_str(), format, &b[0], &b[1], &b[2], &b[3]);  // NOLINT(cert-err34-c)
  INFO("format \"" << format << "\" input \"" << in << "\"");
  REQUIRE(n == m);
  for (int i = 0; i < (n > 0 ? n : 0); ++i) {
    if (b[i] != b[i]) REQUIRE(a[i] != a[i]);  // NaN
    else REQUIRE(a[i] == b[i]);
  }
}

}  // namespace

TEST_CASE("imgui sscanf: ImGui's integer and hex formats give the C library's results") {
  for (const auto& in : kInputs) {
    for (const char* f : {"%d", "%i", "Pos=%i,%i", "Size=%i,%i", "Collapsed=%d", "%d,%d", "Order=%d", "%d.%d", "#version %d"})
      compareOne<int>(f, in);
    for (const char* f : {"%u", "%X"}) compareOne<unsigned>(f, in);
    if (in.rfind("0x", 0) != 0)
      for (const char* f : {"%02X%02X%02X", "%02X%02X%02X%02X"}) compareOne<unsigned>(f, in);
    compareOne<long long>("%lld", in);
    compareOne<unsigned long long>("%llu", in);
  }
}

TEST_CASE("imgui sscanf: float and double formats give strtod's values") {
  for (const auto& in : kInputs) {
    compareOne<float>("%f", in);
    compareOne<float>("RefScale=%f", in);
    compareOne<float>("Weight=%f", in);
    compareOne<double>("%lf", in);
  }
}

TEST_CASE("imgui sscanf: %n and %c, as the table settings use them") {
  int id = 0, cols = 0, n = 0, r = -1;
  char c = 0;
  CHECK(fivebar_imgui_sscanf("0x0000ABCD,4", "0x%08X,%d", reinterpret_cast<unsigned*>(&id), &cols) == 2);
  CHECK(id == 0xABCD);
  CHECK(cols == 4);
  CHECK(fivebar_imgui_sscanf("Column 3 Width=1", "Column %d%n", &n, &r) == 1);
  CHECK(n == 3);
  CHECK(r == 8);
  CHECK(fivebar_imgui_sscanf("Sort=1^ x", "Sort=%d%c%n", &n, &c, &r) == 2);
  CHECK(n == 1);
  CHECK(c == '^');
  CHECK(r == 7);
  CHECK(fivebar_imgui_sscanf("", "%d", &n) == EOF);
  CHECK(fivebar_imgui_sscanf("x", "%d", &n) == 0);
}
