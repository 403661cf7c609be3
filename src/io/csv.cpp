// CSV rows of Outputs (see csv.hpp): 17 columns, shortest exact decimal per number.
#include "io/csv.hpp"

#include <cstdio>
#include <cstdlib>

namespace fivebar {

const char* const kCsvHeader =
    "t,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,"
    "constraint_error";

namespace {
int formatNumber(char* buf, std::size_t size, double v) {
  int n = 0;
  for (int prec = 15; prec <= 17; ++prec) {
    n = std::snprintf(buf, size, "%.*g", prec, v);
    if (prec == 17 || std::strtod(buf, nullptr) == v) break;
  }
  return n;
}
}  // namespace

std::string formatCsvNumber(double v) {
  char buf[40];
  formatNumber(buf, sizeof buf, v);
  return buf;
}

void appendCsvRow(std::string& out, const Outputs& o) {
  const double v[17] = {o.t,          o.theta.x(),  o.theta.y(),     o.setpoint.x(), o.setpoint.y(),
                        o.omega.x(),  o.omega.y(),  o.pose.p.x(),    o.pose.p.y(),   o.tau.x(),
                        o.tau.y(),    o.force.x(),  o.force.y(),     o.detA,         o.detB,
                        o.energy,     o.constraintError};
  char buf[40];
  for (int i = 0; i < 17; ++i) {
    if (i) out.push_back(',');
    const int n = formatNumber(buf, sizeof buf, v[i]);
    out.append(buf, static_cast<std::size_t>(n > 0 ? n : 0));
  }
  out.push_back('\n');
}

}  // namespace fivebar
