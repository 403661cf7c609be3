// CSV rows of Outputs (see csv.hpp): 18 columns, shortest exact decimal per number.
//   digits: the shortest decimal that reads back to the same double — std::to_chars
//           (Ryu-style, exact, one pass) where the standard library has it for double
//           (libstdc++ ≥ 11); otherwise (emscripten's libc++ 14) the first of %.0e … %.16e
//           that reads back, which is the same digit string (the correctly rounded one)
//   layout: as printf's %g: plain for decimal exponents −5 < e < 15, else d.ddde±XX
// so native and web write the same text, and the CSV is exact and deterministic.
#include "io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace fivebar {

const char* const kCsvHeader =
    "t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,"
    "constraint_error,control_limited";

namespace {

constexpr int kPlainMinExp = -5;  // exclusive
constexpr int kPlainMaxExp = 15;  // exclusive

// Shortest round-trip scientific text of a finite nonzero v into buf ("-1.25e-07" style).
int shortestScientific(char* buf, std::size_t size, double v) {
#if defined(__cpp_lib_to_chars)
  const std::to_chars_result r = std::to_chars(buf, buf + size, v, std::chars_format::scientific);
  return static_cast<int>(r.ptr - buf);
#else
  int n = 0;
  for (int prec = 0; prec <= 16; ++prec) {
    n = std::snprintf(buf, size, "%.*e", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return n;
#endif
}

// Writes v at p (room for 32 chars), returns the end.
char* writeNumber(char* p, double v) {
  if (!std::isfinite(v)) {
    const char* t = std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    const std::size_t n = std::strlen(t);
    std::memcpy(p, t, n);
    return p + n;
  }
  if (v == 0.0) {
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  char sci[40];
  const int n = shortestScientific(sci, sizeof sci - 1, v);
  sci[n] = '\0';  // to_chars does not terminate
  // parse  [-]d[.ddd]e±XX
  int i = 0;
  const bool neg = sci[0] == '-';
  if (neg) ++i;
  char digits[24];
  int nd = 0;
  for (; i < n && sci[i] != 'e'; ++i)
    if (sci[i] != '.') digits[nd++] = sci[i];
  // e±XX: two or three digits (atoi would cost a strtol call per number)
  int exp = 0;
  const bool negExp = sci[i + 1] == '-';
  for (int j = i + 2; j < n; ++j) exp = 10 * exp + (sci[j] - '0');
  if (negExp) exp = -exp;
  while (nd > 1 && digits[nd - 1] == '0') --nd;  // (to_chars never pads; %.Ne may)
  if (neg) *p++ = '-';
  if (exp > kPlainMinExp && exp < kPlainMaxExp) {
    if (exp < 0) {  // 0.000ddd
      *p++ = '0';
      *p++ = '.';
      for (int k = -1; k > exp; --k) *p++ = '0';
      std::memcpy(p, digits, static_cast<std::size_t>(nd));
      return p + nd;
    }
    // ddd[.ddd] or ddd000
    for (int k = 0; k <= exp; ++k) *p++ = k < nd ? digits[k] : '0';
    if (nd > exp + 1) {
      *p++ = '.';
      std::memcpy(p, digits + exp + 1, static_cast<std::size_t>(nd - exp - 1));
      p += nd - exp - 1;
    }
    return p;
  }
  *p++ = digits[0];
  if (nd > 1) {
    *p++ = '.';
    std::memcpy(p, digits + 1, static_cast<std::size_t>(nd - 1));
    p += nd - 1;
  }
  *p++ = 'e';
  *p++ = exp < 0 ? '-' : '+';
  const int a = exp < 0 ? -exp : exp;
  if (a >= 100) *p++ = static_cast<char>('0' + a / 100);
  *p++ = static_cast<char>('0' + (a / 10) % 10);
  *p++ = static_cast<char>('0' + a % 10);
  return p;
}

}  // namespace

std::string formatCsvNumber(double v) {
  char buf[40];
  return std::string(buf, writeNumber(buf, v));
}

int controlLimitedCode(const ControlStatus& c) { return (c.saturated ? 1 : 0) + (c.regularised ? 2 : 0); }

namespace {

// Appends v's text at p from the column's cache (formatting it only when v changed bitwise).
char* writeCell(CsvCell& c, char* p, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (c.len == 0 || bits != c.bits) {
    c.bits = bits;
    c.len = static_cast<int>(writeNumber(c.text, v) - c.text);
  }
  std::memcpy(p, c.text, static_cast<std::size_t>(c.len));
  return p + c.len;
}

}  // namespace

void CsvRowWriter::append(std::string& out, const Outputs& o) {
  const double v[kColumns] = {o.t,          o.theta.x(),  o.theta.y(),     o.setpoint.x(), o.setpoint.y(),
                              o.omega.x(),  o.omega.y(),  o.pose.p.x(),    o.pose.p.y(),   o.tau.x(),
                              o.tau.y(),    o.force.x(),  o.force.y(),     o.detA,         o.detB,
                              o.energy,     o.constraintError};
  char buf[kColumns * 33 + 8];
  char* p = buf;
  for (int i = 0; i < kColumns; ++i) {
    p = writeCell(cells_[i], p, v[i]);
    *p++ = ',';
  }
  *p++ = static_cast<char>('0' + controlLimitedCode(o.control));
  *p++ = '\n';
  out.append(buf, static_cast<std::size_t>(p - buf));
}

const char* const kRrrCsvHeader =
    "t,theta1,theta2,theta3,theta1_d,theta2_d,theta3_d,omega1,omega2,omega3,x,y,phi,tau1,tau2,tau3,fx,fy,mz,"
    "detA,detB,energy,constraint_error";

void RrrCsvRowWriter::append(std::string& out, const rrr::Outputs& o) {
  const double v[kColumns] = {o.t,        o.theta[0],    o.theta[1],    o.theta[2],    o.setpoint[0], o.setpoint[1],
                              o.setpoint[2], o.omega[0], o.omega[1],    o.omega[2],    o.pose[0],     o.pose[1],
                              o.pose[2],  o.tau[0],      o.tau[1],      o.tau[2],      o.wrench[0],   o.wrench[1],
                              o.wrench[2], o.detA,       o.detB,        o.energy,      o.constraintError};
  char buf[kColumns * 33 + 8];
  char* p = buf;
  for (int i = 0; i < kColumns; ++i) {
    p = writeCell(cells_[i], p, v[i]);
    *p++ = i + 1 < kColumns ? ',' : '\n';
  }
  out.append(buf, static_cast<std::size_t>(p - buf));
}

void appendCsvRow(std::string& out, const Outputs& o) { CsvRowWriter().append(out, o); }

}  // namespace fivebar
